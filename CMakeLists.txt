cmake_minimum_required(VERSION 3.22)
project(intervote VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Behaviour-based action selection by voting over continuous alternatives")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(INTERVOTE_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(INTERVOTE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(INTERVOTE_BUILD_CLI "Build the intervote program (needs io, sim and experiment)" ON)
option(INTERVOTE_BUILD_IO "Build intervote::io (scenario and ballot files, JSON; needs nlohmann_json)" ON)
option(INTERVOTE_BUILD_SIM "Build intervote::sim (the paper's grid-world experiment; needs io)" ON)
option(INTERVOTE_BUILD_EXPERIMENT "Build intervote::experiment (sweeps into SQLite; needs sim)" ON)
option(INTERVOTE_WERROR "Treat warnings as errors" OFF)
option(INTERVOTE_WITH_CGAL "Build intervote::cgal (exact polygon restrictions, needs CGAL)" ON)
option(INTERVOTE_WITH_LINEAR "Build intervote::linear (linear restrictions, polytope regions; needs Eigen and CGAL)" ON)
option(INTERVOTE_WITH_NLOPT "Build intervote::nlopt (nonlinear restrictions, needs NLopt; its tests muparser)" ON)
option(INTERVOTE_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
# MPI for `intervote experiment --mpi` only: the program links it, no library does. On by
# default when an MPI is found (Debian: libopenmpi-dev).
if(INTERVOTE_BUILD_CLI AND (NOT DEFINED INTERVOTE_WITH_MPI OR INTERVOTE_WITH_MPI))
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no deprecated C++ bindings
  find_package(MPI COMPONENTS CXX QUIET)
endif()
option(INTERVOTE_WITH_MPI "Build `intervote experiment --mpi` (needs MPI)" ${MPI_CXX_FOUND})
if(INTERVOTE_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "INTERVOTE_WITH_MPI needs an MPI for C++ (Debian: libopenmpi-dev "
                      "openmpi-bin), or -DINTERVOTE_WITH_MPI=OFF")
endif()

# The Python module (python/), on by default when pybind11 and a Python with its headers are
# found (Debian: pybind11-dev python3-dev). The system's /usr/bin/python3 by default, not a pyenv
# or virtualenv python3 first on PATH: its packages (python3-numpy, ...) are what scripts/setup
# installs. -DPython3_EXECUTABLE=... builds for another.
if(NOT DEFINED INTERVOTE_WITH_PYTHON OR INTERVOTE_WITH_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the intervote module")
  endif()
  find_package(Python3 3.8 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
endif()
set(_intervote_python_found OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(_intervote_python_found ON)
endif()
# On by default only where the experiment is built too: the module runs experiments.
set(_intervote_python_default OFF)
if(_intervote_python_found AND INTERVOTE_BUILD_EXPERIMENT)
  set(_intervote_python_default ON)
endif()
option(INTERVOTE_WITH_PYTHON "Build the Python module intervote (needs pybind11 and Python's headers)"
       ${_intervote_python_default})
if(INTERVOTE_WITH_PYTHON AND NOT _intervote_python_found)
  message(FATAL_ERROR "INTERVOTE_WITH_PYTHON needs pybind11 and a Python 3 with its headers "
                      "(Debian: pybind11-dev python3-dev), or -DINTERVOTE_WITH_PYTHON=OFF")
endif()

if(INTERVOTE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "INTERVOTE_BUILD_FUZZERS needs clang (libFuzzer), but the C++ compiler is "
                        "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}); use the asan preset or "
                        "-DCMAKE_CXX_COMPILER=clang++-14")
  endif()
endif()

# What each part needs. A core-only build (everything below off) finds neither nlohmann_json
# nor SQLite; turning on a part whose dependency is off is an error here, not a missing target
# later.
function(intervote_requires option)
  if(${option})
    foreach(needed ${ARGN})
      if(NOT ${needed})
        message(FATAL_ERROR "${option} needs ${needed}: turn ${needed} on, or ${option} off "
                            "(-D${option}=OFF)")
      endif()
    endforeach()
  endif()
endfunction()
intervote_requires(INTERVOTE_WITH_CGAL INTERVOTE_BUILD_IO)
intervote_requires(INTERVOTE_WITH_NLOPT INTERVOTE_BUILD_IO)
intervote_requires(INTERVOTE_WITH_LINEAR INTERVOTE_BUILD_IO)
intervote_requires(INTERVOTE_WITH_CGAL INTERVOTE_WITH_LINEAR)  # polygons as convex parts
intervote_requires(INTERVOTE_BUILD_SIM INTERVOTE_BUILD_IO)
intervote_requires(INTERVOTE_BUILD_EXPERIMENT INTERVOTE_BUILD_SIM)
# The program's experiment, merge, export and growth commands are the experiment library's.
intervote_requires(INTERVOTE_BUILD_CLI INTERVOTE_BUILD_IO INTERVOTE_BUILD_SIM
                   INTERVOTE_BUILD_EXPERIMENT)
# The suites and programs read scenario files; each suite's parts follow what is built.
intervote_requires(INTERVOTE_BUILD_TESTS INTERVOTE_BUILD_IO)
intervote_requires(INTERVOTE_BUILD_BENCHMARKS INTERVOTE_BUILD_IO)
intervote_requires(INTERVOTE_BUILD_FUZZERS INTERVOTE_BUILD_IO)
intervote_requires(INTERVOTE_WITH_MPI INTERVOTE_BUILD_CLI)
intervote_requires(INTERVOTE_WITH_PYTHON INTERVOTE_BUILD_IO INTERVOTE_BUILD_SIM
                   INTERVOTE_BUILD_EXPERIMENT)

include(GNUInstallDirs)

find_package(Boost 1.74 REQUIRED)  # headers only: Container (inline boxes)

# Warnings for the project's own targets only.
add_library(intervote_warnings INTERFACE)
target_compile_options(intervote_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${INTERVOTE_WERROR}>:-Werror>)

# Each library owns its headers (include/ for the core, <library>/include for the others);
# arrows point down only: cli, python -> experiment -> sim -> solvers -> io -> core.
add_subdirectory(src)
if(INTERVOTE_BUILD_IO)
  add_subdirectory(io)
endif()
if(INTERVOTE_WITH_LINEAR)
  add_subdirectory(solvers/linear)
endif()
if(INTERVOTE_WITH_CGAL)
  add_subdirectory(solvers/cgal)
endif()
if(INTERVOTE_WITH_NLOPT)
  add_subdirectory(solvers/nlopt)
endif()
add_subdirectory(builtins)  # the registry of every kind the build has (needs io)
if(INTERVOTE_BUILD_IO)
  add_subdirectory(draw)  # pictures of decisions and replay pages (needs io)
endif()
if(INTERVOTE_BUILD_SIM)
  add_subdirectory(sim)
endif()
if(INTERVOTE_BUILD_EXPERIMENT)
  add_subdirectory(experiment)
endif()
if(INTERVOTE_BUILD_CLI)
  add_subdirectory(src/cli)
endif()
if(INTERVOTE_WITH_PYTHON)
  add_subdirectory(python)
endif()

if(INTERVOTE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(INTERVOTE_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
  # Coverage for libFuzzer in the libraries the targets fuzz, so their branches guide it (the
  # fuzz executables get it from -fsanitize=fuzzer). Not in the tests and the CLI: it would
  # only slow their build, by about an eighth.
  foreach(library intervote_core intervote_cgal intervote_nlopt)
    if(TARGET ${library})
      target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
endif()
if(INTERVOTE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# The API reference (Doxygen): the `docs` target.
include(cmake/docs.cmake)

# The package: find_package(intervote CONFIG [COMPONENTS ...]), a component per library.
include(cmake/package.cmake)
