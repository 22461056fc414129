find_package(CLI11 2.1 REQUIRED)

add_executable(intervote main.cpp input.cpp reader.cpp decide.cpp vote.cpp experiment.cpp growth.cpp
                         heap_meter.cpp)
target_link_libraries(intervote PRIVATE intervote::core intervote::io intervote::sim intervote::experiment
                      CLI11::CLI11 intervote_warnings)
# The program knows the restriction kinds of every solver this build has.
if(TARGET intervote_cgal)
  target_link_libraries(intervote PRIVATE intervote::cgal)
  target_compile_definitions(intervote PRIVATE INTERVOTE_HAVE_CGAL)
endif()
if(TARGET intervote_nlopt)
  target_link_libraries(intervote PRIVATE intervote::nlopt)
  target_compile_definitions(intervote PRIVATE INTERVOTE_HAVE_NLOPT)
endif()
install(TARGETS intervote EXPORT intervoteTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
