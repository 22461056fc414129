# Tests of intervote::cgal (polygon restrictions and regions).
function(intervote_cgal_test name)
  intervote_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE intervote::cgal)
endfunction()

intervote_cgal_test(test_cgal_cases polygon_cases_test.cpp)
intervote_cgal_test(test_cgal_cross_path cross_path_test.cpp)
intervote_cgal_test(test_cgal_booleans boolean_property_test.cpp)
intervote_cgal_test(test_cgal_scenario scenario_test.cpp)
intervote_cgal_test(test_cgal_seam polygon_seam_test.cpp)
# The cases also use the exact types (intervote/cgal/exact.hpp).
target_link_libraries(test_cgal_cases PRIVATE intervote::cgal_exact)
intervote_cgal_test(test_cgal_shape polygon_shape_test.cpp)
