#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "intervote/pipeline/behavior.hpp"
#include "intervote/pipeline/decision.hpp"
#include "intervote/pipeline/options.hpp"

namespace intervote {

class Arbiter;

// Algorithm 1 of the paper, made general: propose, restrict, summarise, elicit, aggregate,
// select. Holds no state between decisions; `decide` is const and safe to call from several
// threads at once.
class ActionSelector {
 public:
  // Throws InputError for an unknown rule or point selector.
  explicit ActionSelector(Domain domain, Options options = {});
  ActionSelector(std::shared_ptr<const Domain> domain, Options options);

  // One decision; the generator is seeded with options().vote.seed.
  Decision decide(const std::vector<Behavior>& behaviors,
                  const std::optional<Point>& current = std::nullopt) const;
  // One decision with an explicit seed (e.g. one per simulation step).
  Decision decide(const std::vector<Behavior>& behaviors, const std::optional<Point>& current,
                  std::uint64_t seed) const;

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
