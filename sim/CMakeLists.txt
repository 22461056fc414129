# intervote::sim — the paper's experiment (§4): the grid world, the behaviours, the methods as
# data, and one episode at a time.
add_library(intervote_sim
  src/behaviors.cpp
  src/cell_polygon.cpp
  src/config.cpp
  src/episode.cpp
  src/exact_restriction.cpp
  src/grid.cpp
  src/method.cpp
  src/placement.cpp
  src/polygon_restriction.cpp
  src/smoothness.cpp
  src/world.cpp
)
add_library(intervote::sim ALIAS intervote_sim)
set_target_properties(intervote_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME intervote_sim
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(intervote_sim PUBLIC cxx_std_20)
# Public: methods are read with the scenario reader (sim/method.hpp).
target_link_libraries(intervote_sim PUBLIC intervote::core intervote::io
                      PRIVATE $<BUILD_INTERFACE:intervote_warnings>)
# The exact AvoidObstacle restriction is a nonlinear restriction of intervote::nlopt; without
# it the exact methods report that they cannot run.
if(TARGET intervote_nlopt)
  target_link_libraries(intervote_sim PRIVATE intervote::nlopt)
  target_compile_definitions(intervote_sim PRIVATE INTERVOTE_SIM_HAVE_NLOPT)
endif()
# The polygon one is a polygon restriction of intervote::cgal (through the linear solver).
if(TARGET intervote_cgal)
  target_link_libraries(intervote_sim PRIVATE intervote::cgal)
  target_compile_definitions(intervote_sim PRIVATE INTERVOTE_SIM_HAVE_CGAL)
endif()

install(TARGETS intervote_sim EXPORT intervote_simTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/intervote/sim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/intervote)
