configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/intervote/version.hpp @ONLY)

add_library(intervote_core
  arbiter/context_steering.cpp
  arbiter/damn.cpp
  arbiter/fusion.cpp
  arbiter/priority.cpp
  arbiter/wish.cpp
  geometry/box.cpp
  geometry/domain.cpp
  geometry/interval.cpp
  pipeline/action_selector.cpp
  pipeline/alternative.cpp
  pipeline/decision_stages.cpp
  pipeline/options.cpp
  pipeline/propose.cpp
  pipeline/workspace.cpp
  parameters.cpp
  random.cpp
  thread_clock.cpp
  region/box_region.cpp
  region/connected.cpp
  region/median.cpp
  region/paved_region.cpp
  region/region_shape.cpp
  restriction/box_restriction.cpp
  restriction/distances.cpp
  restriction/feasible.cpp
  select/chebyshev.cpp
  select/closest_current.cpp
  select/fallback.cpp
  select/median.cpp
  select/normal_current.cpp
  select/proposer.cpp
  select/uniform.cpp
  vote/approval_voting.cpp
  vote/baldwin.cpp
  vote/ballot.cpp
  vote/clones.cpp
  vote/copeland.cpp
  vote/elimination.cpp
  vote/inverse_borda.cpp
  vote/kemeny.cpp
  vote/measure.cpp
  vote/nanson.cpp
  vote/pairwise.cpp
  vote/plurality.cpp
  vote/range_voting.cpp
  vote/schulze.cpp
  vote/tie_break.cpp
  vote/voting_rule.cpp
)
add_library(intervote::core ALIAS intervote_core)
set_target_properties(intervote_core PROPERTIES EXPORT_NAME core OUTPUT_NAME intervote
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(intervote_core PUBLIC cxx_std_20)
target_link_libraries(intervote_core PUBLIC Boost::headers
                      PRIVATE $<BUILD_INTERFACE:intervote_warnings>)

install(TARGETS intervote_core EXPORT intervote_coreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
