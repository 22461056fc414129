# The Python module `intervote` (docs/python.md): the package intervote/ (its Python files and
# the compiled _intervote beside them) in ${build}/python, so that
# PYTHONPATH=build/release/python python3 -c 'import intervote' works without installing.
# Three translation units: the module, its errors, decide() and experiment() (module.cpp), the
# objects the behaviours are made of (behaviors.cpp), the selector and its decision
# (decisions.cpp). NO_EXTRAS: no LTO, so the module builds as the libraries do.
pybind11_add_module(intervote_python MODULE NO_EXTRAS src/module.cpp src/behaviors.cpp
                    src/decisions.cpp)
set_target_properties(intervote_python PROPERTIES OUTPUT_NAME _intervote
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/intervote)
target_link_libraries(intervote_python PRIVATE intervote::core intervote::io intervote::builtins
                      intervote::sim intervote::experiment intervote::draw intervote_warnings)

set(INTERVOTE_PYTHON_FILES intervote/__init__.py intervote/results.py)
foreach(file ${INTERVOTE_PYTHON_FILES})
  configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/${file} COPYONLY)
endforeach()

# Where `cmake --install` puts the package, relative to the install prefix: the end of the
# Python's own platlib from its lib directory on (Debian: lib/python3.11/dist-packages, which
# that Python reads under /usr/local and /usr), so that a --prefix install has it in the same
# place below its prefix.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                        "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE _intervote_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX MATCH "lib[^/]*/python[^/]*/(site|dist)-packages$" _intervote_site
       "${_intervote_platlib}")
if(NOT _intervote_site)
  set(_intervote_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(INTERVOTE_PYTHON_INSTALL_DIR ${_intervote_site} CACHE STRING
    "Where cmake --install puts the Python package intervote (relative: to the install prefix)")
# Component python: `cmake --install build --component python` installs the package alone.
install(TARGETS intervote_python LIBRARY DESTINATION ${INTERVOTE_PYTHON_INSTALL_DIR}/intervote
        COMPONENT python)
install(FILES ${INTERVOTE_PYTHON_FILES} DESTINATION ${INTERVOTE_PYTHON_INSTALL_DIR}/intervote
        COMPONENT python)
