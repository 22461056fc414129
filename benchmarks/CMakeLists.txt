find_package(benchmark REQUIRED)

# One ActionSelector::decide on the paper's agenda, per method (docs/benchmarks.md).
add_executable(intervote_bench decision_benchmark.cpp)
target_link_libraries(intervote_bench PRIVATE intervote::core benchmark::benchmark
                      benchmark::benchmark_main intervote_warnings)
