# intervote::draw — pictures of decisions (SVG) and replay pages of runs (HTML), as text written
# by our own code: no drawing library. Python's intervote.draw and `intervote decide --svg` /
# `intervote replay` call it.
add_library(intervote_draw
  src/decision_svg.cpp
  src/plane_shapes.cpp
  src/plane_view.cpp
  src/replay_page.cpp
)
add_library(intervote::draw ALIAS intervote_draw)
set_target_properties(intervote_draw PROPERTIES EXPORT_NAME draw OUTPUT_NAME intervote_draw
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_draw PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(intervote_draw PUBLIC cxx_std_20)
target_link_libraries(intervote_draw PUBLIC intervote::io intervote::core
                      PRIVATE $<BUILD_INTERFACE:intervote_warnings>)
# This library writes text by concatenating strings throughout; GCC 12 warns falsely on that at
# -O3 (-Wrestrict on a literal + std::string, a false positive of GCC 12).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(intervote_draw PRIVATE -Wno-restrict)
endif()

install(TARGETS intervote_draw EXPORT intervote_drawTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/intervote/draw DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/intervote)
