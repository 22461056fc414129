#include "intervote/voting_rule.hpp"

#include "intervote/error.hpp"
#include "intervote/inverse_borda.hpp"

namespace intervote {

std::unique_ptr<VotingRule> make_voting_rule(std::string_view name, Ties ties,
                                             const std::string& field) {
  if (name == "inverse-borda") return std::make_unique<InverseBorda>(ties);
  throw InputError(field, "unknown voting rule '" + std::string(name) + "' (inverse-borda)");
}

Ties parse_ties(std::string_view s, const std::string& field) {
  if (s == "average") return Ties::average;
  if (s == "min") return Ties::min;
  if (s == "dense") return Ties::dense;
  throw InputError(field, "unknown tie policy '" + std::string(s) + "' (average, min, dense)");
}

std::string_view to_string(Ties t) {
  switch (t) {
    case Ties::average:
      return "average";
    case Ties::min:
      return "min";
    case Ties::dense:
      return "dense";
  }
  return "?";
}

}  // namespace intervote
