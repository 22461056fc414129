# The CLI contract, through the real binary.
intervote_test(test_cli cli_test.cpp jsonl_test.cpp messages_test.cpp repeat_test.cpp)
target_compile_definitions(test_cli PRIVATE
  INTERVOTE_BIN="$<TARGET_FILE:intervote>"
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
