#include "intervote/action_selector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "intervote/arbiter.hpp"
#include "intervote/box_region.hpp"
#include "intervote/error.hpp"
#include "intervote/fallback.hpp"
#include "intervote/propose.hpp"
#include "intervote/random.hpp"

namespace intervote {

ActionSelector::ActionSelector(Domain domain, Options options)
    : ActionSelector(std::make_shared<const Domain>(std::move(domain)), std::move(options)) {}

ActionSelector::ActionSelector(std::shared_ptr<const Domain> domain, Options options)
    : domain_(std::move(domain)),
      options_(std::move(options)),
      rule_(make_voting_rule(options_.vote.rule, options_.vote.ties, options_.vote.approval)),
      selector_(options_.select.custom ? options_.select.custom
                                       : make_point_selector(options_.select)) {
  if (!domain_ || domain_->size() == 0) throw InputError("domain", "needs at least one component");
  if (!options_.baseline.empty()) arbiter_ = make_arbiter(options_.baseline);
  if (options_.agenda_cap == 0) throw InputError("agenda_cap", "must be at least 1");
}

Decision ActionSelector::decide(const std::vector<Behavior>& behaviors,
                                const std::optional<Point>& current) const {
  return decide(behaviors, current, options_.vote.seed);
}

namespace {

void check_input(const Domain& d, const std::vector<Behavior>& behaviors,
                 const std::optional<Point>& current) {
  if (current) {
    if (current->size() != d.size())
      throw InputError("current", "has " + std::to_string(current->size()) +
                                      " values, the domain " + std::to_string(d.size()));
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double x = (*current)[i];
      if (!std::isfinite(x) || x < d[i].min || x > d[i].max)
        throw InputError("current." + d[i].name, "must be a finite value inside the domain");
    }
  }
  // Field names are built only on failure: this runs on every decision.
  auto field = [](std::size_t b, const char* part, std::size_t k) {
    return "behaviors[" + std::to_string(b) + "]." + part + "[" + std::to_string(k) + "]";
  };
  for (std::size_t b = 0; b < behaviors.size(); ++b) {
    for (std::size_t k = 0; k < behaviors[b].proposals.size(); ++k) {
      const Alternative& a = behaviors[b].proposals[k];
      if (!valid_box(d, a.box, /*within_domain=*/true))
        check_box(d, a.box, /*within_domain=*/true, field(b, "propose", k));  // throws
      if (a.indifferent.size() != d.size())
        throw InputError(field(b, "propose", k), "needs one indifference flag per component");
    }
    for (std::size_t r = 0; r < behaviors[b].restrictions.size(); ++r)
      if (!behaviors[b].restrictions[r]) throw InputError(field(b, "restrict", r), "is null");
  }
}

}  // namespace

Decision ActionSelector::decide(const std::vector<Behavior>& behaviors,
                                const std::optional<Point>& current, std::uint64_t seed) const {
  const Domain& d = *domain_;
  check_input(d, behaviors, current);
  Rng rng(seed);
  Decision out;
  if (arbiter_) {  // a baseline: no agenda, no vote
    out.action = arbiter_->decide(domain_, behaviors, current);
    return out;
  }

  // 1. propose
  const std::size_t cap = options_.agenda_cap;
  Proposals proposed =
      propose(d, behaviors, options_.alternatives, options_.indifference, current, cap);
  if (proposed.candidates.size() > cap)
    throw LimitError("agenda cap of " + std::to_string(cap) + " exceeded: " +
                     std::to_string(proposed.candidates.size()) + " alternatives proposed");

  // 2. restrict: every behaviour's restrictions, in order, on every alternative
  std::vector<RegionPtr> regions;
  regions.reserve(proposed.candidates.size());
  std::size_t restrictions = 0;
  for (const Behavior& b : behaviors)
    restrictions += b.restrictions.size();
  out.vetoes.reserve(restrictions);
  for (const Candidate& c : proposed.candidates)
    regions.push_back(std::make_shared<BoxRegion>(domain_, c.box));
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
      out.vetoes.push_back(veto);
    }
  }

  // 3. summarise: regions become agenda entries under the split policy
  const PreferenceOptions& pref = options_.preference;
  for (std::size_t j = 0; j < regions.size(); ++j) {
    const RegionPtr& region = regions[j];
    if (region->empty()) continue;
    const Candidate& c = proposed.candidates[j];
    RegionList parts;
    switch (options_.split) {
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
              preference_measure(d, pref, proposed.preferred[c.behavior], parts[k]->hull());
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
      if (options_.before == BeforeVote::median)
        if (const std::optional<Point> m = median_point(*part)) {
          Box point(d.size());
          for (std::size_t i = 0; i < d.size(); ++i)
            point[i] = {(*m)[i], (*m)[i]};
          part = std::make_shared<BoxRegion>(domain_, std::move(point));
        }
      out.agenda.push_back({c.behavior, c.proposal, 0, part, part->hull()});
      if (out.agenda.size() > cap)
        throw LimitError("agenda cap of " + std::to_string(cap) + " exceeded: more than " +
                         std::to_string(cap) + " agenda alternatives");
    }
  }
  // Canonical order: proposing behaviour, then hull lower bounds (DESIGN §3.3).
  std::stable_sort(out.agenda.begin(), out.agenda.end(),
                   [](const AgendaItem& a, const AgendaItem& b) {
                     if (a.behavior != b.behavior) return a.behavior < b.behavior;
                     if (canonical_less(a.hull, b.hull)) return true;
                     if (canonical_less(b.hull, a.hull)) return false;
                     return a.proposal < b.proposal;
                   });
  std::vector<std::vector<std::size_t>> pieces_so_far(behaviors.size());
  for (std::size_t b = 0; b < behaviors.size(); ++b)
    pieces_so_far[b].assign(behaviors[b].proposals.size(), 0);
  for (AgendaItem& item : out.agenda)
    item.piece = pieces_so_far[item.behavior][item.proposal]++;

  for (const AgendaItem& item : out.agenda)
    out.undecided += item.region->undecided();

  // 4. elicit: every behaviour ranks the agenda by its measure
  const std::size_t n = out.agenda.size();
  if (n > 0 && behaviors.size() > kMaxMeasures / n)
    throw LimitError("measure cap of " + std::to_string(kMaxMeasures) +
                     " exceeded: " + std::to_string(behaviors.size()) + " behaviors x " +
                     std::to_string(n) + " agenda alternatives");
  out.measures.assign(behaviors.size(), std::vector<double>(n, 0.0));
  out.ballots.reserve(behaviors.size());
  for (std::size_t b = 0; b < behaviors.size(); ++b) {
    for (std::size_t i = 0; i < n; ++i)
      out.measures[b][i] = preference_measure(d, pref, proposed.preferred[b], out.agenda[i].hull);
    out.ballots.push_back(rank_by_measure(out.measures[b]));
  }

  // 5. aggregate
  // Proposals, for the clone policy: the pieces of one (behaviour, proposal) form one group.
  // (Pieces of one proposal need not be adjacent: the agenda orders a behaviour's pieces by hull.)
  std::vector<std::size_t> group_of(n);
  std::vector<std::vector<std::size_t>> group_id(behaviors.size());
  std::size_t groups = 0;
  for (std::size_t i = 0; i < n; ++i) {
    auto& ids = group_id[out.agenda[i].behavior];
    const std::size_t k = out.agenda[i].proposal;
    if (ids.size() <= k) ids.resize(k + 1, n);
    if (ids[k] == n) ids[k] = groups++;
    group_of[i] = ids[k];
  }
  CloneVote vote = vote_with_clones(*rule_, options_.vote.clones, out.ballots, out.measures,
                                    group_of, options_.vote.tiebreak, rng);
  out.scores = std::move(vote.scores);
  out.winner = vote.winner;
  if (!out.winner) {  // empty agenda: a locked decision, or the fallback's point
    if (options_.fallback) {
      out.action = fallback_point(domain_, behaviors, current);
      out.fallback = out.action.has_value();
    }
    return out;
  }

  // 6. select a point inside the exact winning region. An undecided winner (a paved piece in
  // which no point was found: perhaps empty) where the selector finds no point either yields to
  // the next best score, by the same tie-break, until a point is found.
  const std::optional<std::size_t> first = out.winner;
  std::vector<double> left = out.scores;
  const double out_of_running = rule_->lower_wins() ? std::numeric_limits<double>::infinity()
                                                    : -std::numeric_limits<double>::infinity();
  for (std::size_t tried = 1;; ++tried) {
    const AgendaItem& w = out.agenda[*out.winner];
    const SelectionContext ctx{*w.region, w.hull, w.behavior, proposed.preferred,
                               current,   pref,   behaviors};
    out.action = selector_->select(ctx, rng);
    if (out.action || w.region->undecided() == 0 || tried == n) break;
    left[*out.winner] = out_of_running;
    out.winner = pick_winner(left, rule_->lower_wins(), options_.vote.tiebreak, rng);
  }
  if (!out.action) out.winner = first;
  return out;
}

}  // namespace intervote
