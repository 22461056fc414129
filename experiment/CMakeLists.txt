# intervote::experiment — the experiment's plan, seeds, SQLite store, runner, merge and export.
# It stores the simulator's runs (sim::RunResult) and steps, so it links intervote::sim.
find_package(SQLite3 REQUIRED)

add_library(intervote_experiment
  src/csv_export.cpp
  src/growth.cpp
  src/growth_report.cpp
  src/merge.cpp
  src/plan.cpp
  src/progress.cpp
  src/runner.cpp
  src/seed.cpp
  src/setup.cpp
  src/sqlite.cpp
  src/step_row.cpp
  src/store.cpp
  src/summary.cpp
  src/sweep.cpp
)
add_library(intervote::experiment ALIAS intervote_experiment)
set_target_properties(intervote_experiment PROPERTIES EXPORT_NAME experiment
                      OUTPUT_NAME intervote_experiment POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_experiment PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(intervote_experiment PUBLIC cxx_std_20)
# The setup reads the configuration's methods with every kind of the build (intervote::builtins).
target_link_libraries(intervote_experiment PUBLIC intervote::core intervote::sim
                      PRIVATE intervote::builtins SQLite::SQLite3
                              $<BUILD_INTERFACE:intervote_warnings>)

install(TARGETS intervote_experiment EXPORT intervote_experimentTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/intervote/experiment DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/intervote)
