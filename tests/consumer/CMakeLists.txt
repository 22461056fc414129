# A project of its own that uses an installed intervote, as a user's would (run_consumer.cmake
# drives it). INTERVOTE_COMPONENTS: the components the installation holds (by commas); each is asked for
# alone in a directory of its own (component/), with the optional packages it does not need
# disabled. Then the package as a whole: no COMPONENTS gives every component, and unknown or
# unbuilt components, or a missing dependency, fail with a message naming them.
cmake_minimum_required(VERSION 3.22)
project(intervote_consumer LANGUAGES CXX)

set(INTERVOTE_COMPONENTS "" CACHE STRING "The components of the installed intervote, by commas")
string(REPLACE "," ";" INTERVOTE_COMPONENTS "${INTERVOTE_COMPONENTS}")
if(NOT INTERVOTE_COMPONENTS)
  message(FATAL_ERROR "INTERVOTE_COMPONENTS is empty")
endif()
foreach(component ${INTERVOTE_COMPONENTS})
  set(INTERVOTE_COMPONENT ${component})
  add_subdirectory(component component-${component})
endforeach()
# No COMPONENTS: everything this installation holds (a directory of its own again).
add_subdirectory(all)

# find_package(intervote ...) in a variable scope of its own, without REQUIRED: sets found and
# message in the caller.
function(try_find found message)
  find_package(intervote CONFIG QUIET ${ARGN})
  set(${found} ${intervote_FOUND} PARENT_SCOPE)
  set(${message} "${intervote_NOT_FOUND_MESSAGE}" PARENT_SCOPE)
endfunction()
function(expect_failure pattern)
  try_find(found message ${ARGN})
  string(REPLACE ";" " " call "find_package(intervote ${ARGN})")
  if(found OR NOT message MATCHES "${pattern}")
    message(FATAL_ERROR "${call}: expected a failure matching '${pattern}', got found='${found}', "
                        "message '${message}'")
  endif()
  message(STATUS "${call} fails as expected: ${message}")
endfunction()
expect_failure("unknown component 'nosuch'" COMPONENTS core nosuch)
if(NOT io IN_LIST INTERVOTE_COMPONENTS)
  expect_failure("component 'io' was not built" COMPONENTS io)
endif()
if(cgal IN_LIST INTERVOTE_COMPONENTS)
  set(CMAKE_DISABLE_FIND_PACKAGE_CGAL ON)
  expect_failure("dependency CGAL could not be found" COMPONENTS cgal)
  unset(CMAKE_DISABLE_FIND_PACKAGE_CGAL)
endif()
# An optional component that is not there is only not found.
try_find(found message COMPONENTS core OPTIONAL_COMPONENTS nosuch)
if(NOT found)
  message(FATAL_ERROR "an unknown optional component failed the package: ${message}")
endif()
