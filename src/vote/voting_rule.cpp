#include "intervote/vote/voting_rule.hpp"

#include "intervote/detail/small_vector.hpp"

#include "intervote/error.hpp"

namespace intervote {

std::vector<double> VotingRule::scores(const Profile& p) const {
  // Every ballot ranks every alternative exactly once.
  boost::container::small_vector<std::size_t, 64> seen(p.alternatives, 0);
  for (std::size_t b = 0; b < p.ballots.size(); ++b) {
    // Built only on failure: this runs on every decision.
    auto field = [b] { return "ballots[" + std::to_string(b) + "]"; };
    std::size_t counted = 0;
    for (std::size_t a : p.ballots[b].ranked()) {
      if (a >= p.alternatives)
        throw InputError(field(), "ranks alternative " + std::to_string(a) + " of " +
                                      std::to_string(p.alternatives));
      if (seen[a] == b + 1)
        throw InputError(field(), "ranks alternative " + std::to_string(a) + " twice");
      seen[a] = b + 1;
      ++counted;
    }
    if (counted != p.alternatives)
      throw InputError(field(), "ranks " + std::to_string(counted) + " alternatives, not " +
                                    std::to_string(p.alternatives));
  }
  if (needs_measures() && p.measures == nullptr)
    throw InputError("vote.rule", std::string(name()) +
                                      " needs the behaviours' measures (a decision), not explicit "
                                      "ballots");
  if (p.measures != nullptr && p.measures->size() != p.ballots.size())
    throw Error("VotingRule::scores: one row of measures per ballot");
  return tally(p);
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
