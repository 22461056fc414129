#include "intervote/pipeline/decision_stages.hpp"

#include <algorithm>
#include <limits>
#include <span>
#include <string>

#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/region/connected.hpp"
#include "intervote/detail/small_vector.hpp"
#include "intervote/error.hpp"
#include "intervote/vote/measure.hpp"
#include "intervote/select/point_selector.hpp"
#include "intervote/restriction/restriction.hpp"
#include "intervote/vote/tie_break.hpp"
#include "intervote/vote/voting_rule.hpp"

namespace intervote {

namespace {

// Whether every restriction is a box: then candidates stay lists of boxes (the box path).
bool boxes_only(const std::vector<Behavior>& behaviors) {
  for (const Behavior& b : behaviors)
    for (const RestrictionPtr& r : b.restrictions)
      if (!dynamic_cast<const BoxRestriction*>(r.get())) return false;
  return true;
}

[[noreturn]] void cells_over_cap(std::size_t cap, std::size_t held, std::size_t b, std::size_t r) {
  throw LimitError("agenda cap of " + std::to_string(cap) + " exceeded: " + std::to_string(held) +
                   " cells after behaviors[" + std::to_string(b) + "].restrict[" +
                   std::to_string(r) + "]");
}

[[noreturn]] void entries_over_cap(std::size_t cap) {
  throw LimitError("agenda cap of " + std::to_string(cap) + " exceeded: more than " +
                   std::to_string(cap) + " agenda alternatives");
}

}  // namespace

void restrict_candidates(const std::shared_ptr<const Domain>& domain,
                         const std::vector<Candidate>& candidates,
                         const std::vector<Behavior>& behaviors, std::size_t cap, Restricted& out,
                         std::vector<Veto>& vetoes) {
  const Domain& d = *domain;
  std::size_t restrictions = 0;
  for (const Behavior& b : behaviors)
    restrictions += b.restrictions.size();
  vetoes.clear();
  vetoes.reserve(restrictions);
  out.size = candidates.size();
  out.box_path = boxes_only(behaviors);
  out.regions.clear();
  if (out.box_path) {
    if (out.boxes.size() < out.size) out.boxes.resize(out.size);
    for (std::size_t j = 0; j < out.size; ++j) {
      out.boxes[j].clear();
      out.boxes[j].push_back(candidates[j].box);
    }
  } else {
    out.regions.reserve(out.size);
    for (const Candidate& c : candidates)
      out.regions.push_back(std::make_shared<BoxRegion>(domain, c.box));
  }
  for (std::size_t b = 0; b < behaviors.size(); ++b) {
    for (std::size_t r = 0; r < behaviors[b].restrictions.size(); ++r) {
      const Restriction& restriction = *behaviors[b].restrictions[r];
      Veto veto{b, r, 0};
      std::size_t held = 0;
      if (out.box_path) {
        // What BoxRegion::keep / forbid do, on the lists.
        const auto& box = static_cast<const BoxRestriction&>(restriction);
        const bool keep = box.mode() == BoxRestriction::Mode::keep;
        for (std::size_t j = 0; j < out.size; ++j) {
          BoxList& list = out.boxes[j];
          if (list.empty()) continue;
          if (keep ? keep_boxes(d, as_span(list), box.box(), out.spare)
                   : forbid_boxes(d, as_span(list), box.box(), out.spare)) {
            list.assign(out.spare.begin(), out.spare.end());
            if (list.empty()) ++veto.removed;
          }
          held += list.size();
        }
      } else {
        for (RegionPtr& region : out.regions) {
          if (region->empty()) continue;
          region = restriction.apply(region);
          if (region->empty()) ++veto.removed;
          held += region->size();
        }
      }
      if (held > cap) cells_over_cap(cap, held, b, r);
      vetoes.push_back(veto);
    }
  }
  if (out.box_path)
    for (std::size_t j = 0; j < out.size; ++j)
      sort_canonical(out.boxes[j]);
}

namespace {

// Per-thread buffers of the box path's summary, kept from decision to decision.
struct SummaryScratch {
  boost::container::small_vector<std::size_t, 16> label;
  BoxList group;
  Point median;
};

// The agenda entry for the boxes of one part of candidate c (a region made once, as the result
// needs it): the part itself, or with `before` median its median point (the hull's midpoint,
// repaired into the part: median_point on the region this part would be).
void add_box_entry(const std::shared_ptr<const Domain>& domain, const Options& o,
                   const Candidate& c, std::span<const Box> part, SummaryScratch& s,
                   std::vector<AgendaItem>& agenda) {
  const Domain& d = *domain;
  RegionPtr region;
  if (o.before == BeforeVote::median) {
    const Box h = hull(d, part);
    s.median.resize(d.size());
    for (std::size_t i = 0; i < d.size(); ++i)
      s.median[i] = midpoint(d[i], h[i]);
    std::size_t at = part.size();  // a box holding the midpoint, else the nearest box
    for (std::size_t k = 0; k < part.size() && at == part.size(); ++k)
      if (contains(d, part[k], s.median)) at = k;
    Box point(d.size());
    if (at < part.size()) {
      for (std::size_t i = 0; i < d.size(); ++i)
        point[i] = {s.median[i], s.median[i]};
    } else {
      double best_d = 0;
      for (std::size_t k = 0; k < part.size(); ++k) {
        const double dist = normalized_distance(d, part[k], s.median);
        if (k == 0 || dist < best_d) {
          at = k;
          best_d = dist;
        }
      }
      for (std::size_t i = 0; i < d.size(); ++i) {
        const double v = nearest(d[i], part[at][i], s.median[i]);
        point[i] = {v, v};
      }
    }
    region = std::make_shared<BoxRegion>(domain, std::move(point));
  } else {
    region = std::make_shared<BoxRegion>(domain, part);
  }
  Box h = region->hull();
  agenda.push_back({c.behavior, c.proposal, 0, std::move(region), std::move(h)});
  if (agenda.size() > o.agenda_cap) entries_over_cap(o.agenda_cap);
}

// The box path's summary of one candidate's boxes (canonical order) under the split policy.
void summarise_boxes(const std::shared_ptr<const Domain>& domain, const Options& o,
                     const Proposals& proposed, const Candidate& c, const BoxList& boxes,
                     SummaryScratch& s, std::vector<AgendaItem>& agenda) {
  const Domain& d = *domain;
  switch (o.split) {
    case SplitPolicy::whole:
      add_box_entry(domain, o, c, as_span(boxes), s, agenda);
      return;
    case SplitPolicy::boxes:
      for (const Box& b : boxes)
        add_box_entry(domain, o, c, std::span<const Box>(&b, 1), s, agenda);
      return;
    case SplitPolicy::pieces:
    case SplitPolicy::best_piece:
      break;
  }
  const std::size_t groups = label_connected(
      boxes.size(), [&](std::size_t i, std::size_t j) { return intersects(d, boxes[i], boxes[j]); },
      s.label);
  auto gather = [&](std::size_t g) {
    s.group.clear();
    for (std::size_t i = 0; i < boxes.size(); ++i)
      if (s.label[i] == g) s.group.push_back(boxes[i]);
  };
  if (groups == 1) {
    add_box_entry(domain, o, c, as_span(boxes), s, agenda);
    return;
  }
  if (o.split == SplitPolicy::pieces) {
    for (std::size_t g = 0; g < groups; ++g) {
      gather(g);
      add_box_entry(domain, o, c, as_span(s.group), s, agenda);
    }
    return;
  }
  // best-piece: the pieces in canonical order of their hulls (as Region::pieces gives them),
  // then the first whose measure is below the best so far and not tied with it.
  boost::container::small_vector<std::pair<Box, std::size_t>, 8> hulls;
  for (std::size_t g = 0; g < groups; ++g) {
    gather(g);
    hulls.emplace_back(hull(d, as_span(s.group)), g);
  }
  std::sort(hulls.begin(), hulls.end(), [](const auto& x, const auto& y) {
    if (canonical_less(x.first, y.first)) return true;
    if (canonical_less(y.first, x.first)) return false;
    return x.second < y.second;
  });
  std::size_t best = 0;
  double best_m = 0;
  for (std::size_t k = 0; k < hulls.size(); ++k) {
    const double m =
        preference_measure(d, o.preference, proposed.preferred[c.behavior], hulls[k].first);
    if (k == 0 || (m < best_m && !tie(m, best_m))) {
      best = k;
      best_m = m;
    }
  }
  gather(hulls[best].second);
  add_box_entry(domain, o, c, as_span(s.group), s, agenda);
}

}  // namespace

std::vector<AgendaItem> summarise(const std::shared_ptr<const Domain>& domain, const Options& o,
                                  const Proposals& proposed, const Restricted& restricted,
                                  const std::vector<Behavior>& behaviors) {
  const Domain& d = *domain;
  const std::size_t cap = o.agenda_cap;
  std::vector<AgendaItem> agenda;
  std::size_t most = 0;  // pieces and cells are at most the boxes (cells) of each candidate
  for (std::size_t j = 0; j < restricted.size; ++j) {
    const std::size_t cells =
        restricted.box_path ? restricted.boxes[j].size() : restricted.regions[j]->size();
    const bool single = o.split == SplitPolicy::whole || o.split == SplitPolicy::best_piece;
    most += single ? (cells > 0) : cells;
  }
  agenda.reserve(std::min(most, cap + 1));
  if (restricted.box_path) {
    thread_local SummaryScratch scratch;
    for (std::size_t j = 0; j < restricted.size; ++j)
      if (!restricted.boxes[j].empty())
        summarise_boxes(domain, o, proposed, proposed.candidates[j], restricted.boxes[j], scratch,
                        agenda);
  }
  for (std::size_t j = 0; j < restricted.regions.size(); ++j) {
    const RegionPtr& region = restricted.regions[j];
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
      if (agenda.size() > cap) entries_over_cap(cap);
    }
  }
  // Canonical order: proposing behaviour, then hull lower bounds (DESIGN §3.3), then proposal,
  // then the order of entry (held in `piece` meanwhile): a total order, so std::sort is stable
  // here and needs no buffer.
  for (std::size_t i = 0; i < agenda.size(); ++i)
    agenda[i].piece = i;
  std::sort(agenda.begin(), agenda.end(), [](const AgendaItem& a, const AgendaItem& b) {
    if (a.behavior != b.behavior) return a.behavior < b.behavior;
    if (canonical_less(a.hull, b.hull)) return true;
    if (canonical_less(b.hull, a.hull)) return false;
    if (a.proposal != b.proposal) return a.proposal < b.proposal;
    return a.piece < b.piece;
  });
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
                    const std::vector<std::vector<double>>& measures, Rng& rng) {
  // Proposals, for the clone policy: the pieces of one (behaviour, proposal) form one group.
  // (Pieces of one proposal need not be adjacent: the agenda orders a behaviour's pieces by hull.)
  const std::size_t n = agenda.size();
  thread_local std::vector<std::size_t> group_of;  // kept from decision to decision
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
