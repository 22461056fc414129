find_package(benchmark REQUIRED)

# One ActionSelector::decide on the paper's agenda, per method (docs/benchmarks.md).
add_executable(intervote_bench decision_benchmark.cpp)
target_link_libraries(intervote_bench PRIVATE intervote::core intervote::io benchmark::benchmark
                      benchmark::benchmark_main intervote_warnings)

# One polygon restriction (CGAL) against one box restriction, and a decision with each
# (docs/benchmarks.md).
if(TARGET intervote_cgal)
  add_executable(intervote_bench_cgal polygon_benchmark.cpp)
  target_link_libraries(intervote_bench_cgal PRIVATE intervote::core intervote::io intervote::cgal
                        benchmark::benchmark benchmark::benchmark_main intervote_warnings)
  # Decision time over 2 … 256 behaviours, box and polygon restrictions.
  add_executable(intervote_bench_scaling scaling_benchmark.cpp)
  target_link_libraries(intervote_bench_scaling PRIVATE intervote::core intervote::io intervote::cgal
                        intervote::linear
                        benchmark::benchmark benchmark::benchmark_main intervote_warnings)
endif()

# Every restriction kind (box, polygon, nonlinear, polygonised nonlinear) on the same forbidden
# sets: building one, applying one to one alternative, and a paper-sized decision with each
# (docs/benchmarks.md).
if(TARGET intervote_cgal AND TARGET intervote_nlopt)
  add_executable(intervote_bench_solvers solver_benchmark.cpp)
  target_link_libraries(intervote_bench_solvers PRIVATE intervote::core intervote::io intervote::cgal
                        intervote::nlopt benchmark::benchmark benchmark::benchmark_main
                        intervote_warnings)
endif()

# Linear restrictions (intervote::linear) against their box and polygon twins (docs/benchmarks.md).
if(TARGET intervote_cgal AND TARGET intervote_linear)
  add_executable(intervote_bench_linear linear_benchmark.cpp)
  target_link_libraries(intervote_bench_linear PRIVATE intervote::core intervote::io intervote::cgal
                        intervote::linear benchmark::benchmark benchmark::benchmark_main
                        intervote_warnings)
endif()

# The recorded paper workload (benchmarks/data/paper-workload.json): its recorder, and the
# benchmark that replays it per method, per stage, against the measure matrix
# (docs/benchmarks.md).
if(TARGET intervote_sim AND TARGET intervote_experiment)
  find_package(CLI11 2.1 REQUIRED)
  add_executable(intervote_record_workload record_workload.cpp)
  target_link_libraries(intervote_record_workload PRIVATE intervote::core intervote::io intervote_sim
                        intervote_experiment CLI11::CLI11 intervote_warnings)
  # Every paper method on the same recorded situations (docs/results.md, fixed workload).
  add_executable(intervote_fixed_workload fixed_workload.cpp)
  target_link_libraries(intervote_fixed_workload PRIVATE intervote::core intervote_sim
                        intervote_experiment CLI11::CLI11 intervote_warnings)
endif()

add_executable(intervote_bench_workload workload_benchmark.cpp)
target_link_libraries(intervote_bench_workload PRIVATE intervote::core intervote::io benchmark::benchmark
                      intervote_warnings)
target_compile_definitions(intervote_bench_workload PRIVATE
  INTERVOTE_WORKLOAD_FILE="${CMAKE_CURRENT_SOURCE_DIR}/data/paper-workload.json")

# The recorded workload replays bit for bit (every decide/* benchmark checks it first, and
# reports an error otherwise) and the tables come out of the JSON: a quick run of each.
if(INTERVOTE_BUILD_TESTS)
  set(smoke ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  add_test(NAME bench_workload_replays_and_tabulates
           COMMAND sh -c "mkdir -p '${smoke}' && '$<TARGET_FILE:intervote_bench_workload>' \
--benchmark_min_time=0.001 --benchmark_out='${smoke}/workload.json' \
--benchmark_out_format=json >/dev/null && /usr/bin/python3 \
'${CMAKE_CURRENT_SOURCE_DIR}/benchmark_tables.py' '${smoke}' | grep -q 'decision ÷ matrix'")
endif()
