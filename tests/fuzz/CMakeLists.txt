# libFuzzer targets (INTERVOTE_BUILD_FUZZERS, clang; see README.md). Each is also a ctest entry
# that replays its seed corpus once (-runs=0), so the findings kept there stay fixed.
set(INTERVOTE_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# CGAL's own downcasts are not findings (see the file); scripts/fuzz sets the same.
set(INTERVOTE_FUZZ_ENVIRONMENT "UBSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/cmake/ubsan.supp")

function(intervote_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE intervote::core intervote_warnings ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME ${name}_corpus COMMAND ${name} -runs=0 ${INTERVOTE_FUZZ_CORPUS}/${name})
  set_tests_properties(${name}_corpus PROPERTIES ENVIRONMENT "${INTERVOTE_FUZZ_ENVIRONMENT}")
endfunction()

intervote_fuzzer(fuzz_box_algebra)
if(TARGET intervote_nlopt)
  intervote_fuzzer(fuzz_expression intervote::nlopt)
endif()
if(TARGET intervote_cgal)
  intervote_fuzzer(fuzz_polygon intervote::cgal)
endif()

# The scenario reader of the CLI, with the kinds of every solver this build has.
add_executable(fuzz_decide fuzz_decide.cpp ${PROJECT_SOURCE_DIR}/src/cli/reader.cpp)
target_include_directories(fuzz_decide PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(fuzz_decide PRIVATE intervote::core intervote_warnings)
if(TARGET intervote_cgal)
  target_link_libraries(fuzz_decide PRIVATE intervote::cgal)
  target_compile_definitions(fuzz_decide PRIVATE INTERVOTE_HAVE_CGAL)
endif()
if(TARGET intervote_nlopt)
  target_link_libraries(fuzz_decide PRIVATE intervote::nlopt)
  target_compile_definitions(fuzz_decide PRIVATE INTERVOTE_HAVE_NLOPT)
endif()
target_compile_options(fuzz_decide PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_decide PRIVATE -fsanitize=fuzzer)
add_test(NAME fuzz_decide_corpus COMMAND fuzz_decide -runs=0 ${INTERVOTE_FUZZ_CORPUS}/fuzz_decide)
set_tests_properties(fuzz_decide_corpus PROPERTIES ENVIRONMENT "${INTERVOTE_FUZZ_ENVIRONMENT}")
