# Tests of intervote::nlopt. The expression test also links muparser itself, as the reference.
find_package(muparser 2.3 CONFIG REQUIRED)

function(intervote_nlopt_test name)
  intervote_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE intervote::nlopt)
endfunction()

intervote_nlopt_test(test_nlopt_expression expression_test.cpp)
target_link_libraries(test_nlopt_expression PRIVATE muparser::muparser)
intervote_nlopt_test(test_nlopt_enclosure enclosure_test.cpp)
intervote_nlopt_test(test_nlopt_predicate predicate_restriction_test.cpp)
intervote_nlopt_test(test_nlopt_witness witness_test.cpp)
intervote_nlopt_test(test_nlopt_hull hull_test.cpp)
intervote_nlopt_test(test_nlopt_polygonise polygonise_test.cpp)
intervote_nlopt_test(test_nlopt_scenario scenario_test.cpp)
intervote_nlopt_test(test_nlopt_figures figures_test.cpp)
intervote_nlopt_test(test_nlopt_paving paving_test.cpp)
intervote_nlopt_test(test_nlopt_cross_path cross_path_test.cpp)
