# libFuzzer targets (INTERVOTE_BUILD_FUZZERS, clang; see README.md). Each is also a ctest entry
# that replays its seed corpus once (-runs=0), so the findings kept there stay fixed.
set(INTERVOTE_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(intervote_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE intervote::core intervote::io intervote_warnings ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME ${name}_corpus COMMAND ${name} -runs=0 ${INTERVOTE_FUZZ_CORPUS}/${name})
endfunction()

intervote_fuzzer(fuzz_box_algebra)
if(TARGET intervote_nlopt)
  intervote_fuzzer(fuzz_expression intervote::nlopt)
  # The contractors and separators against point evaluation: the library's internal headers.
  intervote_fuzzer(fuzz_contractor intervote::nlopt Boost::headers)
  target_include_directories(fuzz_contractor PRIVATE ${PROJECT_SOURCE_DIR}/solvers/nlopt/src)
endif()
if(TARGET intervote_cgal)
  intervote_fuzzer(fuzz_polygon intervote::cgal)
endif()

if(TARGET intervote_linear)
  # The polytope algebra's two exact routes: the library's internal headers.
  intervote_fuzzer(fuzz_linear intervote::linear)
  target_include_directories(fuzz_linear PRIVATE ${PROJECT_SOURCE_DIR}/solvers/linear/src)
endif()

# Scenarios read as the CLI reads them: every kind of every solver this build has.
intervote_fuzzer(fuzz_decide intervote::builtins)
