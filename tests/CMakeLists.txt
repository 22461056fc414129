find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per unit: intervote_test(NAME source.cpp ...).
function(intervote_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE intervote::core intervote::io GTest::gtest GTest::gtest_main
                        intervote_warnings)
  # The test programs themselves at -O1: a third of their build time was the optimiser on
  # GoogleTest's macros. The libraries under test keep the build type's flags.
  if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
    target_compile_options(${name} PRIVATE -O1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(sim)
add_subdirectory(experiment)
if(TARGET intervote_cgal)
  add_subdirectory(cgal)
endif()
if(TARGET intervote_nlopt)
  add_subdirectory(nlopt)
endif()
# The umbrella header includes every public header of the core (the consumer compiles it).
add_test(NAME umbrella_header
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
                 -P ${PROJECT_SOURCE_DIR}/tests/umbrella_header.cmake)
