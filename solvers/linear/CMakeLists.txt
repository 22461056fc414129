# intervote::linear — linear restrictions in any dimension and regions as unions of convex
# polytopes (Eigen for the facets, CGAL's exact linear programs on Gmpzf).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)

add_library(intervote_linear
  src/exact_lp.cpp
  src/linear_restriction.cpp
  src/polygon2.cpp
  src/polytope.cpp
  src/polytope_region.cpp
  src/polytope_region_shape.cpp
  src/polytope_support.cpp
  src/scenario.cpp
)
add_library(intervote::linear ALIAS intervote_linear)
set_target_properties(intervote_linear PROPERTIES EXPORT_NAME linear OUTPUT_NAME intervote_linear
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_linear PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# CGAL stays inside the library's sources: the headers expose Eigen and the core only. CGAL is
# headers here, so an installed intervote::linear needs its numbers' libraries (GMP), not the
# CGAL package: a consumer of the linear component finds Eigen alone.
target_link_libraries(intervote_linear PUBLIC intervote::core intervote::io Eigen3::Eigen
                      PRIVATE $<BUILD_INTERFACE:CGAL::CGAL> gmpxx gmp
                              $<BUILD_INTERFACE:intervote_warnings>)

install(TARGETS intervote_linear EXPORT intervote_linearTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/intervote/linear DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/intervote)
