# intervote::sim — the paper's experiment (§4): the grid world, the behaviours, the methods as
# data, and one episode at a time.
add_library(intervote_sim
  behaviors.cpp
  config.cpp
  episode.cpp
  exact_restriction.cpp
  grid.cpp
  method.cpp
  smoothness.cpp
  world.cpp
)
add_library(intervote::sim ALIAS intervote_sim)
set_target_properties(intervote_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME intervote_sim
                      POSITION_INDEPENDENT_CODE ON)
target_compile_features(intervote_sim PUBLIC cxx_std_20)
target_link_libraries(intervote_sim PUBLIC intervote::core
                      PRIVATE $<BUILD_INTERFACE:intervote_warnings>)
# The exact AvoidObstacle restriction is a nonlinear restriction of intervote::nlopt; without
# it the exact methods report that they cannot run.
if(TARGET intervote_nlopt)
  target_link_libraries(intervote_sim PRIVATE intervote::nlopt)
  target_compile_definitions(intervote_sim PRIVATE INTERVOTE_SIM_HAVE_NLOPT)
endif()

install(TARGETS intervote_sim EXPORT intervoteTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
