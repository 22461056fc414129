# intervote::experiment — the experiment's plan, seeds, SQLite store, runner, merge and export.
# It knows runs only as sim::RunResult and the episode as a callable, not the simulator itself.
find_package(SQLite3 REQUIRED)

add_library(intervote_experiment
  csv_export.cpp
  growth.cpp
  growth_report.cpp
  merge.cpp
  plan.cpp
  progress.cpp
  runner.cpp
  seed.cpp
  sqlite.cpp
  step_row.cpp
  store.cpp
  summary.cpp
)
add_library(intervote::experiment ALIAS intervote_experiment)
set_target_properties(intervote_experiment PROPERTIES EXPORT_NAME experiment
                      OUTPUT_NAME intervote_experiment POSITION_INDEPENDENT_CODE ON)
target_link_libraries(intervote_experiment PUBLIC intervote::core
                      PRIVATE SQLite::SQLite3 $<BUILD_INTERFACE:intervote_warnings>)

install(TARGETS intervote_experiment EXPORT intervoteTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
