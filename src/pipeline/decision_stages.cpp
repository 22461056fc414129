#include "intervote/pipeline/decision_stages.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <span>
#include <string>

#include "intervote/detail/small_vector.hpp"

#include "intervote/error.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/region/connected.hpp"
#include "intervote/region/median.hpp"
#include "intervote/restriction/restriction.hpp"
#include "intervote/select/point_selector.hpp"
#include "intervote/vote/measure.hpp"
#include "intervote/vote/tie_break.hpp"
#include "intervote/vote/voting_rule.hpp"

namespace intervote {

namespace {

[[noreturn]] void cells_over_cap(std::size_t cap, std::size_t held, std::size_t b, std::size_t r) {
  throw LimitError("agenda cap of " + std::to_string(cap) + " exceeded: " + std::to_string(held) +
                   " cells after behaviors[" + std::to_string(b) + "].restrict[" +
                   std::to_string(r) + "]");
}

[[noreturn]] void entries_over_cap(std::size_t cap) {
  throw LimitError("agenda cap of " + std::to_string(cap) + " exceeded: more than " +
                   std::to_string(cap) + " agenda alternatives");
}

// cl(c ∩ F) for one candidate: while c is a union of boxes and the restriction has a box form,
// the box algebra cuts the list in place (what BoxRegion::keep and forbid compute); otherwise
// the restriction applies itself to c's region, made from the boxes the first time.
void restrict_one(const std::shared_ptr<const Domain>& domain, const Restriction& r,
                  RestrictedCandidate& c, BoxList& spare) {
  if (!c.region) {
    if (const BoxForm* form = r.as_box()) {
      const std::span<const Box> boxes = as_span(c.boxes);
      const bool changed = form->mode == RestrictionMode::keep
                               ? keep_boxes(*domain, boxes, form->box, spare)
                               : forbid_boxes(*domain, boxes, form->box, spare);
      if (changed) c.boxes.assign(spare.begin(), spare.end());
      return;
    }
    c.region = std::make_shared<BoxRegion>(domain, c.boxes);
  }
  c.region = r.apply(c.region);
}

}  // namespace

void restrict_candidates(const std::shared_ptr<const Domain>& domain,
                         const std::vector<Candidate>& candidates,
                         const std::vector<Behavior>& behaviors, std::size_t cap, Restricted& out,
                         std::vector<Veto>& vetoes) {
  std::size_t restrictions = 0;
  for (const Behavior& b : behaviors)
    restrictions += b.restrictions.size();
  vetoes.clear();
  vetoes.reserve(restrictions);
  out.size = candidates.size();
  if (out.candidates.size() < out.size) out.candidates.resize(out.size);
  for (std::size_t j = 0; j < out.size; ++j) {
    RestrictedCandidate& c = out.candidates[j];
    c.region.reset();
    c.boxes.clear();
    c.boxes.push_back(candidates[j].box);
  }
  for (std::size_t b = 0; b < behaviors.size(); ++b) {
    for (std::size_t r = 0; r < behaviors[b].restrictions.size(); ++r) {
      const Restriction& restriction = *behaviors[b].restrictions[r];
      Veto veto{b, r, 0};
      std::size_t held = 0;
      for (std::size_t j = 0; j < out.size; ++j) {
        RestrictedCandidate& c = out.candidates[j];
        if (c.empty()) continue;
        restrict_one(domain, restriction, c, out.spare);
        if (c.empty()) ++veto.removed;
        held += c.cells();
      }
      if (held > cap) cells_over_cap(cap, held, b, r);
      vetoes.push_back(veto);
    }
  }
  for (std::size_t j = 0; j < out.size; ++j)
    if (!out.candidates[j].region) sort_canonical(out.candidates[j].boxes);
}

namespace {

// The parts of candidate c under the split policy, into s.parts: a region's pieces, cells or the
// region itself; for a candidate still made of boxes, the same as runs of its boxes (connected
// groups in order of their first box), without building a region.
void split_parts(const Domain& d, SplitPolicy split, const RestrictedCandidate& c,
                 SummaryBuffers& s) {
  s.parts.clear();
  if (c.region) {
    if (split == SplitPolicy::whole) {
      s.parts.push_back({c.region, {}});
      return;
    }
    const RegionList parts = split == SplitPolicy::boxes ? c.region->cells() : c.region->pieces();
    for (const RegionPtr& p : parts)
      s.parts.push_back({p, {}});
    return;
  }
  const std::span<const Box> all = as_span(c.boxes);
  if (split == SplitPolicy::boxes) {
    for (std::size_t k = 0; k < all.size(); ++k)
      s.parts.push_back({nullptr, all.subspan(k, 1)});
    return;
  }
  const std::size_t groups =
      split == SplitPolicy::whole
          ? 1
          : label_connected(
                d, all, [](std::size_t, std::size_t) { return true; }, s.label, s.sweep);
  if (groups == 1) {
    s.parts.push_back({nullptr, all});
    return;
  }
  // The boxes group by group, each group in box order: a counting sort on the labels (one pass
  // per group would be quadratic when every box is its own piece).
  s.starts.assign(groups + 1, 0);
  for (std::size_t i = 0; i < all.size(); ++i)
    ++s.starts[s.label[i] + 1];
  for (std::size_t g = 0; g < groups; ++g)
    s.starts[g + 1] += s.starts[g];
  s.grouped.resize(all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    s.grouped[s.starts[s.label[i]]++] = all[i];
  // Each start has moved on to the next group's: back by one group.
  for (std::size_t g = groups; g > 0; --g)
    s.starts[g] = s.starts[g - 1];
  s.starts[0] = 0;
  for (std::size_t g = 0; g < groups; ++g)
    s.parts.push_back({nullptr, std::span<const Box>(s.grouped.data() + s.starts[g],
                                                     s.starts[g + 1] - s.starts[g])});
}

Box part_hull(const Domain& d, const Part& p) {
  return p.region ? p.region->hull() : hull(d, p.boxes);
}

// best-piece: the parts in canonical order of their hulls (as Region::pieces gives them), then
// the first whose measure is below the best so far and not tied with it.
std::size_t best_part(const Domain& d, const PreferenceOptions& pref,
                      const std::vector<Alternative>& preferred, SummaryBuffers& s) {
  s.hulls.clear();
  s.order.clear();
  for (std::size_t k = 0; k < s.parts.size(); ++k) {
    s.hulls.push_back(part_hull(d, s.parts[k]));
    s.order.push_back(k);
  }
  std::sort(s.order.begin(), s.order.end(), [&](std::size_t x, std::size_t y) {
    if (canonical_less(s.hulls[x], s.hulls[y])) return true;
    if (canonical_less(s.hulls[y], s.hulls[x])) return false;
    return x < y;
  });
  std::size_t best = s.order.front();
  double best_m = 0;
  for (std::size_t k = 0; k < s.order.size(); ++k) {
    const double m = preference_measure(d, pref, preferred, s.hulls[s.order[k]]);
    if (k == 0 || (m < best_m && !tie(m, best_m))) {
      best = s.order[k];
      best_m = m;
    }
  }
  return best;
}

// The agenda entry for one part of candidate c: the part itself, or with `before` median its
// median point. A part with no point found (an undecided paved piece) stays as it is, counted in
// Decision::undecided; it has no median to stand for it.
void add_entry(const std::shared_ptr<const Domain>& domain, const Options& o, const Candidate& c,
               const Part& part, const Point* whole_circle, SummaryBuffers& s) {
  const Domain& d = *domain;
  RegionPtr region;
  if (o.before == BeforeVote::median) {
    bool found = false;
    if (part.region) {
      if (std::optional<Point> m = median_point(*part.region, part.region->hull(), whole_circle)) {
        s.point = std::move(*m);
        found = true;
      }
    } else {
      found = median_point(d, part.boxes, hull(d, part.boxes), s.point, whole_circle);
    }
    if (found) {
      Box point(d.size());
      for (std::size_t i = 0; i < d.size(); ++i)
        point[i] = {s.point[i], s.point[i]};
      region = std::make_shared<BoxRegion>(domain, std::move(point));
    }
  }
  if (!region) region = part.region ? part.region : std::make_shared<BoxRegion>(domain, part.boxes);
  Box h = region->hull();
  s.entries.push_back({c.behavior, c.proposal, 0, std::move(region), std::move(h)});
  if (s.entries.size() > o.agenda_cap) entries_over_cap(o.agenda_cap);
}

}  // namespace

std::vector<AgendaItem> summarise(const std::shared_ptr<const Domain>& domain, const Options& o,
                                  const Proposals& proposed, const Restricted& restricted,
                                  const std::vector<Behavior>& behaviors,
                                  const std::optional<Point>& current, SummaryBuffers& s) {
  const Domain& d = *domain;
  s.entries.clear();
  const Point* whole_circle =
      o.median_whole_circle == WholeCircleMedian::current && current ? &*current : nullptr;
  for (std::size_t j = 0; j < restricted.size; ++j) {
    const RestrictedCandidate& rc = restricted.candidates[j];
    if (rc.empty()) continue;
    const Candidate& c = proposed.candidates[j];
    split_parts(d, o.split, rc, s);
    if (o.split == SplitPolicy::best_piece && s.parts.size() > 1) {
      const std::size_t best = best_part(d, o.preference, proposed.preferred[c.behavior], s);
      add_entry(domain, o, c, s.parts[best], whole_circle, s);
    } else {
      for (const Part& part : s.parts)
        add_entry(domain, o, c, part, whole_circle, s);
    }
    s.parts.clear();
  }
  // Canonical order: proposing behaviour, then hull lower bounds (docs/design.md §3.3), then
  // proposal, then the order of entry: a total order, so an unstable sort of the entries'
  // indices gives it without a buffer.
  const std::size_t n = s.entries.size();
  s.order.resize(n);
  std::iota(s.order.begin(), s.order.end(), std::size_t{0});
  std::sort(s.order.begin(), s.order.end(), [&](std::size_t x, std::size_t y) {
    const AgendaItem& a = s.entries[x];
    const AgendaItem& b = s.entries[y];
    if (a.behavior != b.behavior) return a.behavior < b.behavior;
    if (canonical_less(a.hull, b.hull)) return true;
    if (canonical_less(b.hull, a.hull)) return false;
    if (a.proposal != b.proposal) return a.proposal < b.proposal;
    return x < y;
  });
  std::vector<AgendaItem> agenda;
  agenda.reserve(n);
  for (std::size_t i : s.order)
    agenda.push_back(std::move(s.entries[i]));
  s.entries.clear();
  // Pieces so far per (behaviour, proposal), flat: first[b] is behaviour b's first proposal.
  boost::container::small_vector<std::size_t, 64> first(behaviors.size() + 1, 0);
  for (std::size_t b = 0; b < behaviors.size(); ++b)
    first[b + 1] = first[b] + behaviors[b].proposals.size();
  boost::container::small_vector<std::size_t, 64> so_far(first.back(), 0);
  for (AgendaItem& item : agenda)
    item.piece = so_far[first[item.behavior] + item.proposal]++;
  return agenda;
}

void elicit(const Domain& d, const PreferenceOptions& pref, const Proposals& proposed,
            const std::vector<AgendaItem>& agenda, std::vector<std::vector<double>>& measures,
            std::vector<Ballot>& ballots) {
  const std::size_t n = agenda.size();
  const std::size_t behaviors = proposed.preferred.size();
  if (n > 0 && behaviors > kMaxMeasures / n)  // before the measures and ballots are made
    throw LimitError("measure cap of " + std::to_string(kMaxMeasures) +
                     " exceeded: " + std::to_string(behaviors) + " behaviors x " +
                     std::to_string(n) + " agenda alternatives");
  measures.clear();
  measures.reserve(behaviors);
  for (std::size_t b = 0; b < behaviors; ++b)
    measures.emplace_back(n, 0.0);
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
                    const std::vector<std::vector<double>>& measures,
                    std::vector<std::size_t>& group_of, Rng& rng) {
  // Proposals, for the clone policy: the pieces of one (behaviour, proposal) form one group.
  // (Pieces of one proposal need not be adjacent: the agenda orders a behaviour's pieces by hull.)
  const std::size_t n = agenda.size();
  group_of.resize(n);
  // Group ids per (behaviour, proposal), flat: first[b] is behaviour b's first proposal.
  boost::container::small_vector<std::size_t, 64> first(behaviors + 1, 0);
  for (const AgendaItem& item : agenda)
    first[item.behavior + 1] = std::max(first[item.behavior + 1], item.proposal + 1);
  for (std::size_t b = 0; b < behaviors; ++b)
    first[b + 1] += first[b];
  boost::container::small_vector<std::size_t, 64> id(first.back(), n);
  std::size_t groups = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t& g = id[first[agenda[i].behavior] + agenda[i].proposal];
    if (g == n) g = groups++;
    group_of[i] = g;
  }
  return vote_with_clones(rule, vote.clones, ballots, measures, group_of, vote.tiebreak, rng);
}

std::optional<Point> select_action(const Selection& s, const std::vector<AgendaItem>& agenda,
                                   const std::vector<double>& scores, std::size_t& winner,
                                   Rng& rng) {
  const std::size_t first = winner;
  std::vector<double> left;  // the scores still in the running, made on the first retry
  const bool lower_wins = s.rule.lower_wins();
  const double out_of_running = lower_wins ? std::numeric_limits<double>::infinity()
                                           : -std::numeric_limits<double>::infinity();
  for (std::size_t tried = 1;; ++tried) {
    const AgendaItem& w = agenda[winner];
    const SelectionContext ctx{*w.region, w.hull,       w.behavior,  s.proposed.preferred,
                               s.current, s.preference, s.behaviors, s.median_whole_circle};
    if (std::optional<Point> action = s.selector.select(ctx, rng)) return action;
    if (w.region->undecided() == 0 || tried == agenda.size()) break;
    if (left.empty()) left = scores;
    left[winner] = out_of_running;
    const std::optional<std::size_t> next = pick_winner(left, lower_wins, s.tiebreak, rng);
    if (!next) break;
    winner = *next;
  }
  winner = first;
  return std::nullopt;
}

}  // namespace intervote
