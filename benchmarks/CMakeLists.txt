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

# Every restriction kind (box, polygon, nonlinear, polygonised nonlinear) on the same forbidden
# sets: building one, applying one to one alternative, and a paper-sized decision with each
# (docs/benchmarks.md).
if(TARGET intervote_cgal AND TARGET intervote_nlopt)
  add_executable(intervote_bench_solvers solver_benchmark.cpp)
  target_link_libraries(intervote_bench_solvers PRIVATE intervote::core intervote::cgal
                        intervote::nlopt benchmark::benchmark benchmark::benchmark_main
                        intervote_warnings)
endif()
