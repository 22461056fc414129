#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "intervote/io/registry.hpp"
#include "intervote/pipeline/options.hpp"
#include "intervote/vote/ballot.hpp"

namespace intervote {

// Explicit ballots over named alternatives, with no geometry (`intervote vote`).
struct BallotFile {
  std::vector<std::string> alternatives;
  std::vector<Ballot> ballots;
  VoteOptions vote;
};

// Reads {"alternatives": [...], "ballots": [[...], ...], "vote": {...}}; a nested list in a
// ballot is a group of tied alternatives. Every ballot ranks every alternative exactly once.
// The rule comes from `registry`.
BallotFile read_ballot_file(const nlohmann::json& j, const Registry& registry = core_registry());
// Scores and winner: {"scores": {"A": 6, ...}, "winner": "B"}.
nlohmann::ordered_json count_ballot_file(const BallotFile& f);

}  // namespace intervote
