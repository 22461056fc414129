# Tests of intervote::linear (linear restrictions, polytope regions).
function(intervote_linear_test name)
  intervote_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE intervote::linear)
endfunction()

intervote_linear_test(test_linear_cases polytope_cases_test.cpp)
intervote_linear_test(test_linear_cross_path cross_path_test.cpp)
target_link_libraries(test_linear_cross_path PRIVATE intervote::builtins)
intervote_linear_test(test_linear_property property_test.cpp)
intervote_linear_test(test_linear_growth growth_test.cpp)
target_link_libraries(test_linear_growth PRIVATE intervote::experiment)
intervote_linear_test(test_linear_shape polytope_shape_test.cpp)
