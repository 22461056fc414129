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

# The installed package: `cmake --install --component python` into a prefix of its own, then
# imported from there (and not from the build tree) and deciding. (An absolute install
# directory is not below the prefix: not tested.)
if(IS_ABSOLUTE ${INTERVOTE_PYTHON_INSTALL_DIR})
  return()
endif()
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install)
add_test(NAME python_install
         COMMAND sh -c "rm -rf '${prefix}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --component python --prefix '${prefix}' >/dev/null && cd / && PYTHONPATH='${prefix}/${INTERVOTE_PYTHON_INSTALL_DIR}' '${Python3_EXECUTABLE}' -c \"import intervote, pathlib; assert intervote.__file__.startswith('${prefix}/'), intervote.__file__; print(intervote.decide(pathlib.Path('${PROJECT_SOURCE_DIR}/docs/examples/decide-basic.json'))['action'])\"")
set_tests_properties(python_install PROPERTIES PASS_REGULAR_EXPRESSION "'speed': 1, 'heading': 30")
