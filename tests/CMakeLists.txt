find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per unit: intervote_test(NAME source.cpp ...).
function(intervote_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE intervote::core intervote::io GTest::gtest GTest::gtest_main
                        intervote_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  # The test programs themselves at -O1: a third of their build time was the optimiser on
  # GoogleTest's macros. The libraries under test keep the build type's flags.
  if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
    target_compile_options(${name} PRIVATE -O1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# The interpreter scripts/setup provides matplotlib and jsonschema for: the plot and schema tests.
set(INTERVOTE_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with matplotlib and jsonschema, for the plot and schema tests")

add_subdirectory(unit)
# Each suite follows what the build has (INTERVOTE_BUILD_SIM, _EXPERIMENT, _CLI).
if(TARGET intervote)
  add_subdirectory(cli)
  add_subdirectory(draw)
endif()
if(TARGET intervote_sim)
  add_subdirectory(sim)
endif()
if(TARGET intervote_experiment)
  add_subdirectory(experiment)
endif()
if(TARGET intervote_cgal)
  add_subdirectory(cgal)
endif()
if(TARGET intervote_linear)
  add_subdirectory(linear)
endif()
if(TARGET intervote_python)
  add_subdirectory(python)
endif()
if(TARGET intervote_nlopt)
  add_subdirectory(nlopt)
endif()

# find_package(intervote) from an installed tree, in a project of its own (tests/consumer): this
# build installed, each of its components asked for alone with the packages it does not need
# disabled; then, in uninstrumented builds, a core-only configure of the project installed (no
# nlohmann_json, no SQLite in its package files). See tests/consumer/run_consumer.cmake.
set(INTERVOTE_TEST_COMPONENTS core)
foreach(component io linear cgal nlopt builtins draw sim experiment)
  if(TARGET intervote_${component})
    string(APPEND INTERVOTE_TEST_COMPONENTS ",${component}")
  endif()
endforeach()
if(TARGET intervote)
  string(APPEND INTERVOTE_TEST_COMPONENTS ",cli")
endif()
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCOMPONENTS=${INTERVOTE_TEST_COMPONENTS} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                 -DPROJECT_DIR=${PROJECT_SOURCE_DIR}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/tests/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${PROJECT_SOURCE_DIR}/tests/consumer/run_consumer.cmake)
# The umbrella header includes every public header of the core (the consumer compiles it).
add_test(NAME umbrella_header
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
                 -P ${PROJECT_SOURCE_DIR}/tests/umbrella_header.cmake)
