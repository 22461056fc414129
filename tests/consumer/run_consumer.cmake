# The package_consumer test (tests/CMakeLists.txt):
#   1. installs the build tree into a scratch prefix, then configures the consumer project
#      against it: each component the build has (COMPONENTS, comma-separated) asked for alone
#      with the optional packages it does not need disabled, then the package without
#      COMPONENTS and its failures (CMakeLists.txt); builds the consumers and runs them;
#   2. configures the project with the core alone (no io, solvers, sim, experiment, program,
#      tests or benchmarks) into a scratch build, checks that the configure looked for neither
#      nlohmann_json nor SQLite, builds and installs it, checks that the installed package files
#      name neither, and builds and runs the core's consumer against it.
# The consumers and the core-only build are unoptimised: they check packaging, not speed (the
# core-only build about 25 s on two cores).
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
  message(STATUS "${out}")
endfunction()
set(launcher)
if(CXX_COMPILER_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER})
endif()

# 1. This build, installed.
# The consumer programs of a build of the consumer project, each run.
function(run_consumers build)
  file(GLOB programs ${build}/component-*/consumer_*)
  if(NOT programs)
    message(FATAL_ERROR "no consumer program in ${build}")
  endif()
  foreach(program ${programs})
    run(${program})
  endforeach()
endfunction()

set(prefix ${WORK_DIR}/prefix)
string(REPLACE "," ";" components "${COMPONENTS}")
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(c ${components})
  if(NOT EXISTS ${prefix}/${LIBDIR}/cmake/intervote/intervote-${c}-targets.cmake)
    message(FATAL_ERROR "the install has no targets file of its own for component ${c}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    ${launcher} -DINTERVOTE_COMPONENTS=${COMPONENTS}
    # The same instrumentation as the library (the asan preset).
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_consumers(${WORK_DIR}/build)

# 2. The core alone. Its build is plain whatever this build's instrumentation, so it runs once,
# in the uninstrumented suites (release, debug), not again under the sanitizers.
if(CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "the core-only package check runs in the uninstrumented builds")
  return()
endif()
set(core_build ${WORK_DIR}/core-build)
set(core_prefix ${WORK_DIR}/core-prefix)
# A unity build (a dozen sources a translation unit) compiles the core in a third of the time;
# should sources ever clash in one unit, the build below is retried source by source.
run(${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${core_build} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher}
    -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=12
    -DINTERVOTE_BUILD_IO=OFF -DINTERVOTE_WITH_CGAL=OFF -DINTERVOTE_WITH_LINEAR=OFF
    -DINTERVOTE_WITH_NLOPT=OFF
    -DINTERVOTE_BUILD_SIM=OFF -DINTERVOTE_BUILD_EXPERIMENT=OFF -DINTERVOTE_BUILD_CLI=OFF
    -DINTERVOTE_BUILD_TESTS=OFF -DINTERVOTE_BUILD_BENCHMARKS=OFF -DINTERVOTE_BUILD_FUZZERS=OFF)
file(STRINGS ${core_build}/CMakeCache.txt looked_for REGEX "^(nlohmann_json|SQLite3)_")
if(looked_for)
  message(FATAL_ERROR "the core-only configure looked for nlohmann_json or SQLite:\n${looked_for}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${core_build} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(STATUS "the core's unity build failed, building source by source:\n${out}")
  run(${CMAKE_COMMAND} -DCMAKE_UNITY_BUILD=OFF ${core_build})
  run(${CMAKE_COMMAND} --build ${core_build})
endif()
run(${CMAKE_COMMAND} --install ${core_build} --prefix ${core_prefix})
file(GLOB_RECURSE package_files ${core_prefix}/*/cmake/intervote/*.cmake)
if(NOT package_files)
  message(FATAL_ERROR "the core-only install has no package files under ${core_prefix}")
endif()
foreach(f ${package_files})
  file(STRINGS ${f} lines REGEX "nlohmann|SQLite")
  if(lines)
    message(FATAL_ERROR "${f} of the core-only install names nlohmann_json or SQLite:\n${lines}")
  endif()
endforeach()
foreach(dir io sim experiment cgal nlopt)
  if(EXISTS ${core_prefix}/include/intervote/${dir})
    message(FATAL_ERROR "the core-only install has include/intervote/${dir}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/core-consumer -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${core_prefix} -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    ${launcher} -DINTERVOTE_COMPONENTS=core)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/core-consumer)
run_consumers(${WORK_DIR}/core-consumer)
