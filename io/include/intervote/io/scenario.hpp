#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "intervote/io/registry.hpp"
#include "intervote/pipeline/behavior.hpp"
#include "intervote/pipeline/decision.hpp"
#include "intervote/pipeline/options.hpp"

namespace intervote {

// A decision problem as read from a scenario file (docs/scenario-format.md).
struct Scenario {
  std::shared_ptr<const Domain> domain;
  std::optional<Point> current;
  std::vector<Behavior> behaviors;
  Options options;
};

// Reads scenario JSON. Voting rules, point selectors, baselines and restriction kinds are looked
// up by name in a registry: the core's by default; a program that knows every solver of its
// build passes builtin_registry() (intervote/builtins.hpp), a user one with kinds of their own.
class ScenarioReader {
 public:
  ScenarioReader();  // core_registry()
  explicit ScenarioReader(Registry registry);
  const Registry& registry() const { return *registry_; }

  // Throws InputError naming the offending field.
  Scenario read(const nlohmann::json& j) const;
  Scenario parse(std::string_view text) const;
  // The option keys of a scenario (alternatives, indifference, before, split, fallback,
  // agenda_cap, preference, vote, select) found in j, over `base`; other keys are the caller's.
  // Errors name `field.key` (`key` when field is empty). The rule, point selector and baseline
  // are built from the registry (read_object: a name, or only parameters over base's object).
  Options read_options(const nlohmann::json& j, const std::string& field, Options base) const;
  // One restriction, {"keep"|"forbid": {KIND: spec}} (and "soft", which the caller reads), its
  // kind from the registry. Throws InputError naming `field` or a key below it.
  RestrictionPtr read_restriction(const std::shared_ptr<const Domain>& d, const nlohmann::json& j,
                                  const std::string& field) const;

 private:
  std::shared_ptr<const Registry> registry_;
};

// Reads {"rule", the rules' parameters ("ties", "approval", ...), "tiebreak", "seed", "clones"}
// over `base` (the keys not given keep its values), the rule from `registry`.
VoteOptions read_vote_options(const nlohmann::json& j, const std::string& field, VoteOptions base,
                              const Registry& registry = core_registry());

// The decision as the CLI prints it: agenda, ballots, scores, winner, action, vetoes.
nlohmann::ordered_json to_json(const Scenario& s, const Decision& d);
// A number as JSON: integral values print as integers ("6", not "6.0").
nlohmann::ordered_json json_number(double v);

}  // namespace intervote
