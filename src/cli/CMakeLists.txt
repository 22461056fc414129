find_package(CLI11 2.1 REQUIRED)
find_package(SQLite3 REQUIRED)  # replay reads a run by its id (replay_source.cpp)

add_executable(intervote main.cpp input.cpp decide.cpp vote.cpp experiment.cpp exit_status.cpp
                         growth.cpp heap_meter.cpp help.cpp jsonl.cpp options.cpp replay.cpp
                         replay_source.cpp repeat.cpp)
# The program knows every kind of every solver this build has through intervote::builtins.
target_link_libraries(intervote PRIVATE intervote::core intervote::io intervote::builtins
                      intervote::draw intervote::sim intervote::experiment CLI11::CLI11 SQLite::SQLite3
                      intervote_warnings)
# `experiment --mpi`: MPI stays the program's, PRIVATE, out of every library and the package.
if(INTERVOTE_WITH_MPI)
  target_sources(intervote PRIVATE mpi_sweep.cpp)
  target_link_libraries(intervote PRIVATE MPI::MPI_CXX)
  target_compile_definitions(intervote PRIVATE INTERVOTE_WITH_MPI=1)
else()
  target_compile_definitions(intervote PRIVATE INTERVOTE_WITH_MPI=0)
endif()
install(TARGETS intervote EXPORT intervote_cliTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
