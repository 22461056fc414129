# intervote::builtins — one registry of every kind this build has: the core's and each solver
# library's. The translation unit is generated (cmake/builtins.cpp.in) from the solver targets
# that exist, so no source names a solver behind #ifdef.
if(NOT TARGET intervote_io)
  return()
endif()
set(INTERVOTE_BUILTIN_INCLUDES "")
set(INTERVOTE_BUILTIN_CALLS "")
set(INTERVOTE_BUILTIN_LIBRARIES "")
foreach(solver cgal linear nlopt)
  if(TARGET intervote_${solver})
    string(APPEND INTERVOTE_BUILTIN_INCLUDES "#include \"intervote/${solver}/scenario.hpp\"\n")
    string(APPEND INTERVOTE_BUILTIN_CALLS "  ${solver}::register_kinds(registry);\n")
    list(APPEND INTERVOTE_BUILTIN_LIBRARIES intervote::${solver})
  endif()
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/builtins.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/builtins.cpp @ONLY)

add_library(intervote_builtins ${CMAKE_CURRENT_BINARY_DIR}/builtins.cpp)
add_library(intervote::builtins ALIAS intervote_builtins)
set_target_properties(intervote_builtins PROPERTIES EXPORT_NAME builtins
                      OUTPUT_NAME intervote_builtins POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_builtins PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(intervote_builtins PUBLIC cxx_std_20)
target_link_libraries(intervote_builtins PUBLIC intervote::io
                      PRIVATE ${INTERVOTE_BUILTIN_LIBRARIES} $<BUILD_INTERFACE:intervote_warnings>)

install(TARGETS intervote_builtins EXPORT intervote_builtinsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/intervote/builtins.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/intervote)
