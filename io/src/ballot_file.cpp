#include "intervote/io/ballot_file.hpp"

#include <map>

#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/random.hpp"

namespace intervote {

using json_in::element;
using json_in::member;
using nlohmann::json;

BallotFile read_ballot_file(const json& j, const Registry& registry) {
  json_in::expect_object(j, "", {"alternatives", "ballots", "vote"});
  BallotFile f;
  if (!j.contains("alternatives")) throw InputError("alternatives", "is required");
  if (!j.contains("ballots")) throw InputError("ballots", "is required");
  const json& alts = j["alternatives"];
  json_in::expect_array(alts, "alternatives");
  std::map<std::string, std::size_t, std::less<>> index;
  for (std::size_t i = 0; i < alts.size(); ++i) {
    std::string name = json_in::string(alts[i], element("alternatives", i));
    if (!index.emplace(name, i).second)
      throw InputError(element("alternatives", i), "duplicate alternative '" + name + "'");
    f.alternatives.push_back(std::move(name));
  }
  const json& bs = j["ballots"];
  json_in::expect_array(bs, "ballots");
  for (std::size_t b = 0; b < bs.size(); ++b) {
    const std::string bf = element("ballots", b);
    json_in::expect_array(bs[b], bf);
    Ballot ballot;
    std::vector<bool> seen(f.alternatives.size(), false);
    auto take = [&](const json& name_j, const std::string& field) {
      const std::string name = json_in::string(name_j, field);
      const auto it = index.find(name);
      if (it == index.end()) throw InputError(field, "unknown alternative '" + name + "'");
      if (seen[it->second]) throw InputError(field, "'" + name + "' ranked twice");
      seen[it->second] = true;
      return it->second;
    };
    for (std::size_t g = 0; g < bs[b].size(); ++g) {
      const json& entry = bs[b][g];
      const std::string gf = element(bf, g);
      std::vector<std::size_t> group;
      if (entry.is_array()) {
        if (entry.empty()) throw InputError(gf, "an empty group of tied alternatives");
        for (std::size_t k = 0; k < entry.size(); ++k)
          group.push_back(take(entry[k], element(gf, k)));
      } else {
        group.push_back(take(entry, gf));
      }
      ballot.add_group(group);
    }
    for (std::size_t a = 0; a < seen.size(); ++a)
      if (!seen[a]) throw InputError(bf, "does not rank '" + f.alternatives[a] + "'");
    f.ballots.push_back(std::move(ballot));
  }
  if (j.contains("vote")) f.vote = read_vote_options(j["vote"], "vote", f.vote, registry);
  return f;
}

nlohmann::ordered_json count_ballot_file(const BallotFile& f) {
  if (!f.vote.rule) throw InputError("vote.rule", "is null");
  const VotingRule& rule = *f.vote.rule;
  const std::vector<double> scores = rule.scores(f.ballots, f.alternatives.size());
  Rng rng(f.vote.seed);
  const auto winner = pick_winner(scores, rule.lower_wins(), f.vote.tiebreak, rng);
  nlohmann::ordered_json out;
  nlohmann::ordered_json s = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < scores.size(); ++i)
    s[f.alternatives[i]] = json_number(scores[i]);
  out["scores"] = std::move(s);
  out["winner"] = winner ? nlohmann::ordered_json(f.alternatives[*winner]) : nullptr;
  return out;
}

}  // namespace intervote
