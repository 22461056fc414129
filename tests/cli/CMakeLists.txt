# The CLI contract, through the real binary.
intervote_test(test_cli cli_test.cpp)
target_compile_definitions(test_cli PRIVATE
  INTERVOTE_BIN="$<TARGET_FILE:intervote>"
  INTERVOTE_EXAMPLES="${PROJECT_SOURCE_DIR}/docs/examples")
add_dependencies(test_cli intervote)

# find_package(intervote) from an installed tree, in a project of its own.
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/tests/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${PROJECT_SOURCE_DIR}/tests/consumer/run_consumer.cmake)
