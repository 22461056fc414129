#include "intervote/vote/clones.hpp"

#include <algorithm>
#include <numeric>

#include "intervote/error.hpp"
#include "intervote/random.hpp"

namespace intervote {

Clones parse_clones(std::string_view s, const std::string& field) {
  if (s == "count") return Clones::count;
  if (s == "best") return Clones::best;
  if (s == "share") return Clones::share;
  throw InputError(field, "unknown clone policy '" + std::string(s) + "' (count, best, share)");
}

std::string_view to_string(Clones c) {
  switch (c) {
    case Clones::count:
      return "count";
    case Clones::best:
      return "best";
    case Clones::share:
      return "share";
  }
  return "?";
}

namespace {

// A ballot over groups: each group stands at `key` (the best, or the mean, of its pieces'
// places); equal keys tie.
Ballot group_ballot(const Ballot& b, const std::vector<std::size_t>& group_of, std::size_t groups,
                    Clones clones) {
  std::vector<double> key(groups, 0.0), count(groups, 0.0);
  std::vector<bool> seen(groups, false);
  for (std::size_t place = 0; place < b.groups(); ++place)
    for (std::size_t i : b.group(place)) {
      const std::size_t g = group_of[i];
      const double p = static_cast<double>(place);
      key[g] = clones == Clones::best ? (seen[g] ? std::min(key[g], p) : p) : key[g] + p;
      count[g] += 1;
      seen[g] = true;
    }
  if (clones == Clones::share)
    for (std::size_t g = 0; g < groups; ++g)
      key[g] /= count[g];
  std::vector<std::size_t> order(groups);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return key[x] < key[y]; });
  Ballot out;
  out.add_ranked(order, [&](std::size_t x, std::size_t y) { return key[x] == key[y]; });
  return out;
}

}  // namespace

CloneVote vote_with_clones(const VotingRule& rule, Clones clones,
                           const std::vector<Ballot>& ballots,
                           const std::vector<std::vector<double>>& measures,
                           const std::vector<std::size_t>& group_of, TieBreak tb, Rng& rng) {
  const std::size_t n = group_of.size();
  CloneVote out;
  if (clones == Clones::count) {
    out.scores = rule.scores(Profile{ballots, n, &measures});
    out.winner = pick_winner(out.scores, rule.lower_wins(), tb, rng);
    return out;
  }
  const std::size_t groups = n == 0 ? 0 : *std::max_element(group_of.begin(), group_of.end()) + 1;
  // 1. The proposals, each one candidate.
  std::vector<Ballot> gb;
  std::vector<std::vector<double>> gm;
  for (std::size_t b = 0; b < ballots.size(); ++b) {
    gb.push_back(group_ballot(ballots[b], group_of, groups, clones));
    std::vector<double> m(groups, 0.0), k(groups, 0.0);
    std::vector<bool> seen(groups, false);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t g = group_of[i];
      const double v = measures[b][i];
      m[g] = clones == Clones::best ? (seen[g] ? std::min(m[g], v) : v) : m[g] + v;
      k[g] += 1;
      seen[g] = true;
    }
    if (clones == Clones::share)
      for (std::size_t g = 0; g < groups; ++g)
        m[g] /= k[g];
    gm.push_back(std::move(m));
  }
  const std::vector<double> group_scores = rule.scores(Profile{gb, groups, &gm});
  out.scores.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    out.scores[i] = group_scores[group_of[i]];
  const std::optional<std::size_t> g = pick_winner(group_scores, rule.lower_wins(), tb, rng);
  if (!g) return out;
  // 2. The piece of the winning proposal: the same rule on the ballots restricted to it.
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < n; ++i)
    if (group_of[i] == *g) members.push_back(i);
  if (members.size() == 1) {
    out.winner = members.front();
    return out;
  }
  std::vector<std::size_t> local(n, n);
  for (std::size_t k = 0; k < members.size(); ++k)
    local[members[k]] = k;
  std::vector<Ballot> rb;
  std::vector<std::vector<double>> rm;
  for (std::size_t b = 0; b < ballots.size(); ++b) {
    Ballot r;
    for (std::size_t place = 0; place < ballots[b].groups(); ++place) {
      bool tied = false;  // with the last kept alternative, in this group
      for (std::size_t i : ballots[b].group(place))
        if (local[i] < n) {
          r.add(local[i], tied);
          tied = true;
        }
    }
    rb.push_back(std::move(r));
    std::vector<double> m;
    m.reserve(members.size());
    for (std::size_t i : members)
      m.push_back(measures[b][i]);
    rm.push_back(std::move(m));
  }
  const std::vector<double> piece_scores = rule.scores(Profile{rb, members.size(), &rm});
  const std::optional<std::size_t> p = pick_winner(piece_scores, rule.lower_wins(), tb, rng);
  if (p) out.winner = members[*p];
  return out;
}

}  // namespace intervote
