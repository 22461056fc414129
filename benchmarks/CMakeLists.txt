find_package(benchmark REQUIRED)

# One ActionSelector::decide on the paper's agenda, per method (docs/benchmarks.md).
add_executable(intervote_bench decision_benchmark.cpp)
target_link_libraries(intervote_bench PRIVATE intervote::core benchmark::benchmark
                      benchmark::benchmark_main intervote_warnings)

# One polygon restriction (CGAL) against one box restriction, and a decision with each
# (docs/benchmarks.md).
if(TARGET intervote_cgal)
  add_executable(intervote_bench_cgal polygon_benchmark.cpp)
  target_link_libraries(intervote_bench_cgal PRIVATE intervote::core intervote::cgal
                        benchmark::benchmark benchmark::benchmark_main intervote_warnings)
endif()
