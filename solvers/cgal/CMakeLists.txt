# intervote::cgal — exact polygon restrictions and regions (CGAL Polygon_set_2 on Epeck).
find_package(CGAL REQUIRED)

add_library(intervote_cgal
  src/convex_parts.cpp
  src/plane.cpp
  src/plane_set.cpp
  src/polygon_region.cpp
  src/polygon_region_algebra.cpp
  src/polygon_region_pieces.cpp
  src/polygon_region_points.cpp
  src/polygon_region_shape.cpp
  src/polygon_restriction.cpp
  src/region_support.cpp
  src/scenario.cpp
  src/thin.cpp
)
add_library(intervote::cgal ALIAS intervote_cgal)
set_target_properties(intervote_cgal PROPERTIES EXPORT_NAME cgal OUTPUT_NAME intervote_cgal
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_cgal PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# CGAL is private: the public headers only declare the exact types. intervote::cgal_exact adds
# what a translation unit including intervote/cgal/exact.hpp needs: CGAL's compile options,
# which must match the library's (kernel.hpp, under exact.hpp, stops without them).
target_link_libraries(intervote_cgal PUBLIC intervote::core intervote::io intervote::linear
                      PRIVATE CGAL::CGAL $<BUILD_INTERFACE:intervote_warnings>)
target_compile_definitions(intervote_cgal PRIVATE INTERVOTE_CGAL_EXACT)
add_library(intervote_cgal_exact INTERFACE)
add_library(intervote::cgal_exact ALIAS intervote_cgal_exact)
set_target_properties(intervote_cgal_exact PROPERTIES EXPORT_NAME cgal_exact)
target_link_libraries(intervote_cgal_exact INTERFACE intervote::cgal CGAL::CGAL)
target_compile_definitions(intervote_cgal_exact INTERFACE INTERVOTE_CGAL_EXACT)

# Regions are shared across threads for reading: CGAL's lazy exact numbers are thread-safe only
# with CGAL_HAS_THREADS (Boost's threading support); fail at build time rather than race.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_INCLUDES ${CGAL_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})
check_cxx_source_compiles([=[
#include <CGAL/config.h>
#ifndef CGAL_HAS_THREADS
#error CGAL_HAS_THREADS is not defined
#endif
int main() { return 0; }
]=] INTERVOTE_CGAL_HAS_THREADS)
unset(CMAKE_REQUIRED_INCLUDES)
if(NOT INTERVOTE_CGAL_HAS_THREADS)
  message(FATAL_ERROR "intervote::cgal needs CGAL built with thread support (CGAL_HAS_THREADS)")
endif()

install(TARGETS intervote_cgal intervote_cgal_exact EXPORT intervote_cgalTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/intervote/cgal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/intervote)
