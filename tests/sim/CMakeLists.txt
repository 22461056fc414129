# Tests of intervote::sim: the grid world, the behaviours, the methods as data, the episode.
function(intervote_sim_test name)
  intervote_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE intervote::sim)
endfunction()

intervote_sim_test(test_sim_world world_test.cpp)
intervote_sim_test(test_sim_config config_test.cpp)
intervote_sim_test(test_sim_behaviors behaviors_test.cpp)
intervote_sim_test(test_sim_episode episode_test.cpp)
intervote_sim_test(test_sim_variants variants_test.cpp)
if(TARGET intervote_nlopt)
  # The exact restriction, checked against plain geometry (and classified boxes).
  intervote_sim_test(test_sim_exact exact_restriction_test.cpp)
  # Methods with the solver's point selector (consensus), benchmarks/configs/selectors.json.
  intervote_sim_test(test_sim_selectors selectors_test.cpp)
  target_link_libraries(test_sim_selectors PRIVATE intervote::nlopt)
  target_compile_definitions(test_sim_selectors PRIVATE
    INTERVOTE_SELECTORS_CONFIG="${PROJECT_SOURCE_DIR}/benchmarks/configs/selectors.json")
endif()
if(TARGET intervote_cgal)
  # The polygon restriction, checked against plain geometry.
  intervote_sim_test(test_sim_polygon polygon_restriction_test.cpp)
endif()
