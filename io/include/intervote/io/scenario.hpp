#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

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

// Reads scenario JSON. Restriction kinds are looked up by their key ("box" in the core); a
// solver library adds its kinds ("polygon", "where") with add_restriction_kind.
class ScenarioReader {
 public:
  // Builds the restriction a `{"keep"|"forbid": {KEY: spec}}` entry describes.
  using RestrictionParser = std::function<RestrictionPtr(
      const std::shared_ptr<const Domain>& domain, const nlohmann::json& spec, bool keep,
      const std::string& field)>;

  // Builds a point selector named in "select.method" that the core does not know.
  using SelectorFactory = std::function<std::shared_ptr<const PointSelector>(
      const SelectOptions& options, const std::string& field)>;

  ScenarioReader();
  void add_restriction_kind(std::string key, RestrictionParser parser);
  void add_point_selector(std::string method, SelectorFactory factory);

  // Throws InputError naming the offending field.
  Scenario read(const nlohmann::json& j) const;
  Scenario parse(std::string_view text) const;
  // The option keys of a scenario (alternatives, indifference, before, split, fallback,
  // agenda_cap, preference, vote, select) found in j, over `base`; other keys are the caller's.
  // Errors name `field.key` (`key` when field is empty). A select.method registered with
  // add_point_selector is built here.
  Options read_options(const nlohmann::json& j, const std::string& field, Options base) const;

 private:
  RestrictionPtr read_restriction(const std::shared_ptr<const Domain>& d, const nlohmann::json& j,
                                  const std::string& field) const;
  std::map<std::string, RestrictionParser, std::less<>> kinds_;
  std::map<std::string, SelectorFactory, std::less<>> selectors_;
};

// Reads {"rule", "ties", "tiebreak", "seed"} over `base` (the keys not given keep its values).
VoteOptions read_vote_options(const nlohmann::json& j, const std::string& field, VoteOptions base);

// The decision as the CLI prints it: agenda, ballots, scores, winner, action, vetoes.
nlohmann::ordered_json to_json(const Scenario& s, const Decision& d);
// A number as JSON: integral values print as integers ("6", not "6.0").
nlohmann::ordered_json json_number(double v);

}  // namespace intervote
