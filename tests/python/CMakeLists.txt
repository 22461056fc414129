# The Python module's tests (pytest, Debian's python3-pytest), with the Python it was built for:
# the module from the build tree; the `intervote` program and the examples to compare with (the
# tests that need the program are skipped in a build without it). No cache or bytecode written
# into the source tree.
set(program "")
if(TARGET intervote)
  set(program $<TARGET_FILE:intervote>)
endif()
add_test(NAME python_bindings
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_bindings PROPERTIES ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;INTERVOTE_PROGRAM=${program};INTERVOTE_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
