# intervote::experiment: seeds, plan, SQLite store, runner, merge, export, and the plot script.
find_package(SQLite3 REQUIRED)

function(experiment_test name)
  intervote_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE intervote::experiment SQLite::SQLite3)
endfunction()

experiment_test(test_experiment_seed_plan seed_plan_test.cpp)
experiment_test(test_experiment_store store_test.cpp)
experiment_test(test_experiment_runner runner_test.cpp)
experiment_test(test_experiment_crash crash_test.cpp)
experiment_test(test_experiment_merge_export merge_export_test.cpp)

# The plot script, run by the interpreter scripts/setup provides matplotlib for.
set(INTERVOTE_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with matplotlib, for the plot test")
experiment_test(test_experiment_plot plot_test.cpp)
target_compile_definitions(test_experiment_plot PRIVATE
  INTERVOTE_PYTHON="${INTERVOTE_PYTHON}"
  INTERVOTE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/benchmarks/plot_experiment.py")
