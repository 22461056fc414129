# intervote::experiment: seeds, plan, SQLite store, runner, merge, export, and the plot scripts.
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

# The plot script, run by INTERVOTE_PYTHON (tests/CMakeLists.txt).
experiment_test(test_experiment_plot plot_test.cpp)
target_compile_definitions(test_experiment_plot PRIVATE
  INTERVOTE_PYTHON="${INTERVOTE_PYTHON}"
  INTERVOTE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/benchmarks/plot_experiment.py"
  INTERVOTE_SELECTORS_SCRIPT="${PROJECT_SOURCE_DIR}/benchmarks/plot_selectors.py")

# The runner and the store through the real simulator: jobs, shards, resume.
experiment_test(test_experiment_sim_runner sim_runner_test.cpp)
target_link_libraries(test_experiment_sim_runner PRIVATE intervote::sim)

# A small experiment end to end through the binary, the SQLite file, CSV export and the plot
# script (what scripts/run does, on a few runs).
if(TARGET intervote)
  add_test(NAME experiment_end_to_end
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end.sh $<TARGET_FILE:intervote>
                   ${INTERVOTE_PYTHON} ${PROJECT_SOURCE_DIR}/benchmarks/plot_experiment.py)
  set_tests_properties(experiment_end_to_end PROPERTIES TIMEOUT 120)
endif()

# `mpirun -n 2 intervote experiment --mpi` gives the rows of --jobs 1, resumes, fails cleanly.
if(TARGET intervote AND INTERVOTE_WITH_MPI)
  add_test(NAME experiment_mpi_sweep
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep.sh $<TARGET_FILE:intervote>
                   ${MPIEXEC_EXECUTABLE} ${INTERVOTE_PYTHON})
  set_tests_properties(experiment_mpi_sweep PROPERTIES TIMEOUT 300)
endif()

# The growth sweep (intervote growth's library part) on hand-counted cases.
experiment_test(test_experiment_growth growth_test.cpp)
experiment_test(test_experiment_growth_plot growth_plot_test.cpp)
target_compile_definitions(test_experiment_growth_plot PRIVATE
  INTERVOTE_PYTHON="${INTERVOTE_PYTHON}"
  INTERVOTE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/benchmarks/plot_growth.py")

# The paired statistics by hand, findings.py and plot_workload.py on a small sweep (pytest).
if(TARGET intervote)
  add_test(NAME experiment_findings
           COMMAND ${INTERVOTE_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_findings.py)
  set_tests_properties(experiment_findings PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONDONTWRITEBYTECODE=1;INTERVOTE_PROGRAM=$<TARGET_FILE:intervote>;INTERVOTE_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endif()
