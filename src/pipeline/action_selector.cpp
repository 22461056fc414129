#include "intervote/pipeline/action_selector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../geometry/format.hpp"
#include "intervote/arbiter/arbiter.hpp"
#include "intervote/error.hpp"
#include "intervote/pipeline/decision_stages.hpp"
#include "intervote/pipeline/propose.hpp"
#include "intervote/random.hpp"
#include "intervote/select/fallback.hpp"

namespace intervote {

ActionSelector::ActionSelector(Domain domain, Options options)
    : ActionSelector(std::make_shared<const Domain>(std::move(domain)), std::move(options)) {}

ActionSelector::ActionSelector(std::shared_ptr<const Domain> domain, Options options)
    : domain_(std::move(domain)),
      options_(std::move(options)),
      rule_(options_.vote.rule),
      selector_(options_.select.method),
      arbiter_(options_.baseline) {
  if (!domain_ || domain_->size() == 0) throw InputError("domain", "needs at least one component");
  if (!rule_) throw InputError("vote.rule", "is null");
  if (!selector_) throw InputError("select.method", "is null");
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
        throw InputError("current." + d[i].name, "must be a finite value inside the domain [" +
                                                     format_number(d[i].min) + ", " +
                                                     format_number(d[i].max) + "]");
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
  Workspace ws;
  return decide(behaviors, current, seed, ws);
}

Decision ActionSelector::decide(const std::vector<Behavior>& behaviors,
                                const std::optional<Point>& current, std::uint64_t seed,
                                Workspace& ws) const {
  const Domain& d = *domain_;
  check_input(d, behaviors, current);
  Rng rng(seed);
  Decision out;
  if (arbiter_) {  // a baseline: no agenda, no vote
    out.action = arbiter_->decide(domain_, behaviors, current);
    return out;
  }

  if (ws.busy_)
    throw Error(
        "ActionSelector::decide: the workspace is in use by another decision (give each "
        "decision in progress its own)");
  ws.busy_ = true;
  struct Release {  // on every exit: no region held past the decision, huge buffers given back
    Workspace& ws;
    ~Release() {
      ws.release();
      ws.busy_ = false;
    }
  } release{ws};
  Proposals& proposed = ws.proposed;
  // 1. propose
  const std::size_t cap = options_.agenda_cap;
  propose_into(d, behaviors, options_.alternatives, options_.indifference, current, cap, proposed,
               ws.proposal_buffers);
  if (proposed.candidates.size() > cap)
    throw LimitError("agenda cap of " + std::to_string(cap) + " exceeded: " +
                     std::to_string(proposed.candidates.size()) + " alternatives proposed");
  // 2. restrict
  restrict_candidates(domain_, proposed.candidates, behaviors, cap, ws.restricted, out.vetoes);
  // 3. summarise
  out.agenda =
      summarise(domain_, options_, proposed, ws.restricted, behaviors, current, ws.summary);
  for (const AgendaItem& item : out.agenda)
    out.undecided += item.region->undecided();
  // 4. elicit
  elicit(d, options_.preference, proposed, out.agenda, out.measures, out.ballots);
  // 5. aggregate
  CloneVote vote = aggregate(*rule_, options_.vote, out.agenda, behaviors.size(), out.ballots,
                             out.measures, ws.group_of, rng);
  out.scores = std::move(vote.scores);
  out.winner = vote.winner;
  if (!out.winner) {  // empty agenda: a locked decision, or the fallback's point
    if (options_.fallback) {
      out.action = fallback_point(domain_, behaviors, current);
      out.fallback = out.action.has_value();
    }
    return out;
  }
  // 6. select
  const Selection selection{
      *selector_, *rule_,  options_.vote.tiebreak, proposed,
      behaviors,  current, options_.preference,    options_.median_whole_circle};
  out.action = select_action(selection, out.agenda, out.scores, *out.winner, rng);
  return out;
}

}  // namespace intervote
