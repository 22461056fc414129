#include "intervote/decision_stages.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "intervote/box_region.hpp"
#include "intervote/error.hpp"
#include "intervote/measure.hpp"
#include "intervote/point_selector.hpp"
#include "intervote/restriction.hpp"
#include "intervote/tie_break.hpp"
#include "intervote/voting_rule.hpp"

namespace intervote {

void restrict_candidates(const std::shared_ptr<const Domain>& domain,
                         const std::vector<Candidate>& candidates,
                         const std::vector<Behavior>& behaviors, std::size_t cap,
                         std::vector<RegionPtr>& regions, std::vector<Veto>& vetoes) {
  regions.clear();
  regions.reserve(candidates.size());
  std::size_t restrictions = 0;
  for (const Behavior& b : behaviors)
    restrictions += b.restrictions.size();
  vetoes.clear();
  vetoes.reserve(restrictions);
  for (const Candidate& c : candidates)
    regions.push_back(std::make_shared<BoxRegion>(domain, c.box));
  for (std::size_t b = 0; b < behaviors.size(); ++b) {
    for (std::size_t r = 0; r < behaviors[b].restrictions.size(); ++r) {
      const Restriction& restriction = *behaviors[b].restrictions[r];
      Veto veto{b, r, 0};
      std::size_t held = 0;
      for (RegionPtr& region : regions) {
        if (region->empty()) continue;
        region = restriction.apply(region);
        if (region->empty()) ++veto.removed;
        held += region->size();
      }
      if (held > cap)
        throw LimitError("agenda cap of " + std::to_string(cap) +
                         " exceeded: " + std::to_string(held) + " cells after behaviors[" +
                         std::to_string(b) + "].restrict[" + std::to_string(r) + "]");
      vetoes.push_back(veto);
    }
  }
}

std::vector<AgendaItem> summarise(const std::shared_ptr<const Domain>& domain, const Options& o,
                                  const Proposals& proposed, const std::vector<RegionPtr>& regions,
                                  const std::vector<Behavior>& behaviors) {
  const Domain& d = *domain;
  const std::size_t cap = o.agenda_cap;
  std::vector<AgendaItem> agenda;
  for (std::size_t j = 0; j < regions.size(); ++j) {
    const RegionPtr& region = regions[j];
    if (region->empty()) continue;
    const Candidate& c = proposed.candidates[j];
    RegionList parts;
    switch (o.split) {
      case SplitPolicy::pieces:
        parts = region->pieces();
        break;
      case SplitPolicy::boxes:
        parts = region->cells();
        break;
      case SplitPolicy::whole:
        parts = {region};
        break;
      case SplitPolicy::best_piece: {
        parts = region->pieces();
        std::size_t best = 0;
        double best_m = 0;
        for (std::size_t k = 0; k < parts.size(); ++k) {
          const double m =
              preference_measure(d, o.preference, proposed.preferred[c.behavior], parts[k]->hull());
          if (k == 0 || (m < best_m && !tie(m, best_m))) {
            best = k;
            best_m = m;
          }
        }
        parts = {parts[best]};
        break;
      }
    }
    for (RegionPtr& part : parts) {
      // A piece with no point found (an undecided paved piece) stays as it is, counted in
      // Decision::undecided; it has no median to stand for it.
      if (o.before == BeforeVote::median)
        if (const std::optional<Point> m = median_point(*part)) {
          Box point(d.size());
          for (std::size_t i = 0; i < d.size(); ++i)
            point[i] = {(*m)[i], (*m)[i]};
          part = std::make_shared<BoxRegion>(domain, std::move(point));
        }
      agenda.push_back({c.behavior, c.proposal, 0, part, part->hull()});
      if (agenda.size() > cap)
        throw LimitError("agenda cap of " + std::to_string(cap) + " exceeded: more than " +
                         std::to_string(cap) + " agenda alternatives");
    }
  }
  // Canonical order: proposing behaviour, then hull lower bounds (DESIGN §3.3).
  std::stable_sort(agenda.begin(), agenda.end(), [](const AgendaItem& a, const AgendaItem& b) {
    if (a.behavior != b.behavior) return a.behavior < b.behavior;
    if (canonical_less(a.hull, b.hull)) return true;
    if (canonical_less(b.hull, a.hull)) return false;
    return a.proposal < b.proposal;
  });
  std::vector<std::vector<std::size_t>> pieces_so_far(behaviors.size());
  for (std::size_t b = 0; b < behaviors.size(); ++b)
    pieces_so_far[b].assign(behaviors[b].proposals.size(), 0);
  for (AgendaItem& item : agenda)
    item.piece = pieces_so_far[item.behavior][item.proposal]++;
  return agenda;
}

void elicit(const Domain& d, const PreferenceOptions& pref, const Proposals& proposed,
            const std::vector<AgendaItem>& agenda, std::vector<std::vector<double>>& measures,
            std::vector<Ballot>& ballots) {
  const std::size_t n = agenda.size();
  const std::size_t behaviors = proposed.preferred.size();
  measures.assign(behaviors, std::vector<double>(n, 0.0));
  ballots.clear();
  ballots.reserve(behaviors);
  for (std::size_t b = 0; b < behaviors; ++b) {
    for (std::size_t i = 0; i < n; ++i)
      measures[b][i] = preference_measure(d, pref, proposed.preferred[b], agenda[i].hull);
    ballots.push_back(rank_by_measure(measures[b]));
  }
}

CloneVote aggregate(const VotingRule& rule, const VoteOptions& vote,
                    const std::vector<AgendaItem>& agenda, std::size_t behaviors,
                    const std::vector<Ballot>& ballots,
                    const std::vector<std::vector<double>>& measures, Rng& rng) {
  // Proposals, for the clone policy: the pieces of one (behaviour, proposal) form one group.
  // (Pieces of one proposal need not be adjacent: the agenda orders a behaviour's pieces by hull.)
  const std::size_t n = agenda.size();
  std::vector<std::size_t> group_of(n);
  std::vector<std::vector<std::size_t>> group_id(behaviors);
  std::size_t groups = 0;
  for (std::size_t i = 0; i < n; ++i) {
    auto& ids = group_id[agenda[i].behavior];
    const std::size_t k = agenda[i].proposal;
    if (ids.size() <= k) ids.resize(k + 1, n);
    if (ids[k] == n) ids[k] = groups++;
    group_of[i] = ids[k];
  }
  return vote_with_clones(rule, vote.clones, ballots, measures, group_of, vote.tiebreak, rng);
}

std::optional<Point> select_action(const PointSelector& selector, const VotingRule& rule,
                                   TieBreak tiebreak, const Proposals& proposed,
                                   const std::vector<Behavior>& behaviors,
                                   const std::optional<Point>& current,
                                   const PreferenceOptions& pref,
                                   const std::vector<AgendaItem>& agenda,
                                   const std::vector<double>& scores, std::size_t& winner,
                                   Rng& rng) {
  const std::size_t first = winner;
  std::vector<double> left;  // the scores still in the running, made on the first retry
  const double out_of_running = rule.lower_wins() ? std::numeric_limits<double>::infinity()
                                                  : -std::numeric_limits<double>::infinity();
  for (std::size_t tried = 1;; ++tried) {
    const AgendaItem& w = agenda[winner];
    const SelectionContext ctx{*w.region, w.hull, w.behavior, proposed.preferred,
                               current,   pref,   behaviors};
    if (std::optional<Point> action = selector.select(ctx, rng)) return action;
    if (w.region->undecided() == 0 || tried == agenda.size()) break;
    if (left.empty()) left = scores;
    left[winner] = out_of_running;
    const std::optional<std::size_t> next = pick_winner(left, rule.lower_wins(), tiebreak, rng);
    if (!next) break;
    winner = *next;
  }
  winner = first;
  return std::nullopt;
}

}  // namespace intervote
