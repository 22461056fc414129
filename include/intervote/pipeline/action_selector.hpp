#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "intervote/pipeline/behavior.hpp"
#include "intervote/pipeline/decision.hpp"
#include "intervote/pipeline/options.hpp"
#include "intervote/pipeline/workspace.hpp"

namespace intervote {

class Arbiter;

// Algorithm 1 of the paper, made general: propose, restrict, summarise, elicit, aggregate,
// select. Holds no state between decisions; `decide` is const and safe to call from several
// threads at once (each with its own Workspace, or none).
class ActionSelector {
 public:
  // The rule, point selector and baseline are the options' objects (Options::vote.rule,
  // select.method, baseline). Throws InputError for an empty domain, a null rule or point
  // selector, or an agenda cap of 0.
  explicit ActionSelector(Domain domain, Options options = {});
  ActionSelector(std::shared_ptr<const Domain> domain, Options options);

  // One decision; the generator is seeded with options().vote.seed.
  Decision decide(const std::vector<Behavior>& behaviors,
                  const std::optional<Point>& current = std::nullopt) const;
  // One decision with an explicit seed (e.g. one per simulation step).
  Decision decide(const std::vector<Behavior>& behaviors, const std::optional<Point>& current,
                  std::uint64_t seed) const;
  // The same, keeping the phases' buffers in `workspace` (workspace.hpp) from one decision to
  // the next: what a loop of decisions on one thread should use. Throws Error when the
  // workspace is already in use by a decision in progress.
  Decision decide(const std::vector<Behavior>& behaviors, const std::optional<Point>& current,
                  std::uint64_t seed, Workspace& workspace) const;

  const Domain& domain() const { return *domain_; }
  const std::shared_ptr<const Domain>& domain_ptr() const { return domain_; }
  const Options& options() const { return options_; }

 private:
  std::shared_ptr<const Domain> domain_;
  Options options_;
  std::shared_ptr<const VotingRule> rule_;
  std::shared_ptr<const PointSelector> selector_;
  std::shared_ptr<const Arbiter> arbiter_;  // set for a baseline method
};

}  // namespace intervote
