#include "intervote/vote/voting_rule.hpp"

#include <cmath>

#include "intervote/detail/small_vector.hpp"

#include "intervote/vote/approval_voting.hpp"
#include "intervote/vote/baldwin.hpp"
#include "intervote/vote/copeland.hpp"
#include "intervote/error.hpp"
#include "intervote/vote/inverse_borda.hpp"
#include "intervote/vote/kemeny.hpp"
#include "intervote/vote/nanson.hpp"
#include "intervote/vote/plurality.hpp"
#include "intervote/vote/range_voting.hpp"
#include "intervote/vote/schulze.hpp"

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

std::vector<std::string_view> voting_rule_names() {
  return {"inverse-borda", "plurality", "approval", "range", "copeland",
          "schulze",       "kemeny",    "baldwin",  "nanson"};
}

std::unique_ptr<VotingRule> make_voting_rule(std::string_view name, Ties ties, double approval,
                                             const std::string& field) {
  if (name == "inverse-borda") return std::make_unique<InverseBorda>(ties);
  if (name == "plurality") return std::make_unique<Plurality>();
  if (name == "approval") {
    if (!(approval >= 0) || !std::isfinite(approval))
      throw InputError("vote.approval", "must be a finite number >= 0");
    return std::make_unique<ApprovalVoting>(approval);
  }
  if (name == "range") return std::make_unique<RangeVoting>();
  if (name == "copeland") return std::make_unique<Copeland>();
  if (name == "schulze") return std::make_unique<Schulze>();
  if (name == "kemeny") return std::make_unique<Kemeny>();
  if (name == "baldwin") return std::make_unique<Baldwin>(ties);
  if (name == "nanson") return std::make_unique<Nanson>(ties);
  std::string known;
  for (std::string_view n : voting_rule_names())
    known += (known.empty() ? "" : ", ") + std::string(n);
  throw InputError(field, "unknown voting rule '" + std::string(name) + "' (" + known + ")");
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
