# The CLI contract, through the real binary.
intervote_test(test_cli cli_test.cpp jsonl_test.cpp messages_test.cpp repeat_test.cpp
               sweep_test.cpp)
target_compile_definitions(test_cli PRIVATE
  INTERVOTE_BIN="$<TARGET_FILE:intervote>"
  INTERVOTE_TEST_MPI=$<BOOL:${INTERVOTE_WITH_MPI}>
  INTERVOTE_EXAMPLES="${PROJECT_SOURCE_DIR}/docs/examples")
add_dependencies(test_cli intervote)
if(TARGET intervote_nlopt)
  target_compile_definitions(test_cli PRIVATE INTERVOTE_TEST_NLOPT)  # consensus is offered
endif()

# The package_consumer test (find_package from an installed tree) is in tests/CMakeLists.txt.
if(TARGET intervote_cgal)
  target_compile_definitions(test_cli PRIVATE INTERVOTE_TEST_HAVE_CGAL)
endif()
if(TARGET intervote_nlopt)
  target_compile_definitions(test_cli PRIVATE INTERVOTE_TEST_HAVE_NLOPT)
endif()

# Hostile input through the binary under address-space and CPU bounds (docs/robustness.md).
# Determinism of decide and of the experiment's rows, through the binary too.
intervote_test(test_cli_robustness robustness_test.cpp determinism_test.cpp)
target_compile_definitions(test_cli_robustness PRIVATE
  INTERVOTE_BIN="$<TARGET_FILE:intervote>"
  INTERVOTE_EXAMPLES="${PROJECT_SOURCE_DIR}/docs/examples")
if(TARGET intervote_cgal)
  target_compile_definitions(test_cli_robustness PRIVATE INTERVOTE_TEST_CGAL)
endif()
if(TARGET intervote_nlopt)
  target_compile_definitions(test_cli_robustness PRIVATE INTERVOTE_TEST_NLOPT)
endif()
add_dependencies(test_cli_robustness intervote)

# The JSON Schemas of docs/ against the program: the examples validate, the registry's names and
# each object's keys are the schema's, and cases the schema accepts or refuses the program does
# too (schema_cases.json). Cases needing a solver the build lacks are left out.
set(schema_without "")
if(NOT TARGET intervote_cgal)
  list(APPEND schema_without cgal)
endif()
if(NOT TARGET intervote_linear)
  list(APPEND schema_without linear)
endif()
if(NOT TARGET intervote_nlopt)
  list(APPEND schema_without nlopt)
endif()
string(REPLACE ";" "," schema_without "${schema_without}")
add_test(NAME schema_drift
         COMMAND ${INTERVOTE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema_drift.py
                 $<TARGET_FILE:intervote> ${PROJECT_SOURCE_DIR}/docs
                 ${CMAKE_CURRENT_SOURCE_DIR}/schema_cases.json --without "${schema_without}")
set_tests_properties(schema_drift PROPERTIES TIMEOUT 60)
