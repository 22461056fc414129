configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/intervote/version.hpp @ONLY)

add_library(intervote_core
  action_selector.cpp
  decision_stages.cpp
  arbiters/context_steering.cpp
  arbiters/damn.cpp
  arbiters/fusion.cpp
  arbiters/make_arbiter.cpp
  arbiters/priority.cpp
  alternative.cpp
  ballot.cpp
  ballot_file.cpp
  box.cpp
  box_region.cpp
  box_restriction.cpp
  clones.cpp
  connected.cpp
  domain.cpp
  fallback.cpp
  feasible.cpp
  interval.cpp
  inverse_borda.cpp
  json_input.cpp
  measure.cpp
  options.cpp
  paved_region.cpp
  propose.cpp
  random.cpp
  restriction.cpp
  scenario.cpp
  tie_break.cpp
  voting_rule.cpp
  rules/approval_voting.cpp
  rules/baldwin.cpp
  rules/copeland.cpp
  rules/elimination.cpp
  rules/kemeny.cpp
  rules/nanson.cpp
  rules/pairwise.cpp
  rules/plurality.cpp
  rules/range_voting.cpp
  rules/schulze.cpp
  selectors/chebyshev.cpp
  selectors/closest_current.cpp
  selectors/make_point_selector.cpp
  selectors/median.cpp
  selectors/normal_current.cpp
  selectors/proposer.cpp
  selectors/uniform.cpp
)
add_library(intervote::core ALIAS intervote_core)
set_target_properties(intervote_core PROPERTIES EXPORT_NAME core OUTPUT_NAME intervote
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(intervote_core PUBLIC cxx_std_20)
target_link_libraries(intervote_core PUBLIC nlohmann_json::nlohmann_json Boost::headers
                      PRIVATE $<BUILD_INTERFACE:intervote_warnings>)

install(TARGETS intervote_core EXPORT intervoteTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
