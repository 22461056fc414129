#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "intervote/arbiter/arbiter.hpp"
#include "intervote/error.hpp"

namespace intervote {

namespace detail {
// `slots` as a count, or InputError on "slots" outside [least, 1e6].
inline std::size_t check_slots(std::int64_t slots, std::int64_t least) {
  if (slots < least || slots > 1000000)
    throw InputError("slots", "must be in [" + std::to_string(least) + ", 1e6]");
  return static_cast<std::size_t>(slots);
}
}  // namespace detail

// Subsumption-style arbitration by a fixed order of behaviours (Brooks 1986): behaviours whose
// name starts with an entry of `order` come first, in that order (the others after, in input
// order). Starting from the actions every restriction admits, each behaviour in turn narrows the
// set to its wish where that leaves something (a higher behaviour decides the components it
// cares about, a lower one only refines what is left); the action is the median of what remains.
// The order names the caller's behaviours (the simulator's: avoidance over goal over speed);
// empty, the default: input order. Throws InputError on "order" for an empty entry.
class PriorityArbiter final : public Arbiter {
 public:
  explicit PriorityArbiter(std::vector<std::string> order = {}) : order_(std::move(order)) {
    for (const std::string& prefix : order_)
      if (prefix.empty()) throw InputError("order", "entries must not be empty");
  }
  std::string_view name() const override { return "priority"; }
  Parameters parameters() const override { return {{"order", order_}}; }
  std::optional<Point> decide(const std::shared_ptr<const Domain>& domain,
                              const std::vector<Behavior>& behaviors,
                              const std::optional<Point>& current) const override;

 private:
  std::vector<std::string> order_;
};

// Command fusion as in potential fields (Arkin 1989): the average of the behaviours' wished
// points, per component over the behaviours that care about it (a vector sum on a circle), then
// the admitted action nearest it.
class FusionArbiter final : public Arbiter {
 public:
  std::string_view name() const override { return "fusion"; }
  std::optional<Point> decide(const std::shared_ptr<const Domain>& domain,
                              const std::vector<Behavior>& behaviors,
                              const std::optional<Point>& current) const override;
};

// Context steering (Fray, Game AI Pro 2, 2015): `slots` directions on the first circular
// component (the first component without one), an interest map (each wish adds the cosine of its
// angle to a slot, when positive) and a danger map (a slot is dangerous when the action at the
// fused values of the other components, along it, is forbidden). Slots above the lowest danger
// are masked; the most interesting of the others wins, refined by a parabola through its
// neighbours; the admitted action nearest the result is taken.
class ContextSteeringArbiter final : public Arbiter {
 public:
  // Throws InputError on "slots" unless it is in [3, 1e6].
  static constexpr std::int64_t kDefaultSlots = 32;
  explicit ContextSteeringArbiter(std::int64_t slots = kDefaultSlots)
      : slots_(detail::check_slots(slots, 3)) {}
  std::string_view name() const override { return "context-steering"; }
  Parameters parameters() const override { return {{"slots", static_cast<std::int64_t>(slots_)}}; }
  std::optional<Point> decide(const std::shared_ptr<const Domain>& domain,
                              const std::vector<Behavior>& behaviors,
                              const std::optional<Point>& current) const override;

 private:
  std::size_t slots_;
};

// DAMN (Rosenblatt 1997): each component is cut into `slots` arcs; every behaviour votes for the
// arcs near its wish (1 at the wish, falling linearly to 0 at `spread` arcs away), and a
// restriction votes -1 for the arcs where the action (the other components at the fused values)
// is forbidden; the arbiter sums the votes and takes each component's best arc, then the
// admitted action nearest that point.
class DamnArbiter final : public Arbiter {
 public:
  // Throws InputError on "slots" unless it is in [2, 1e6], on "spread" unless it is a positive
  // finite number.
  static constexpr std::int64_t kDefaultSlots = 32;
  static constexpr double kDefaultSpread = 4;
  explicit DamnArbiter(std::int64_t slots = kDefaultSlots, double spread = kDefaultSpread)
      : slots_(detail::check_slots(slots, 2)), spread_(spread) {
    if (!(spread > 0) || !std::isfinite(spread))
      throw InputError("spread", "must be a positive number");
  }
  std::string_view name() const override { return "damn"; }
  Parameters parameters() const override {
    return {{"slots", static_cast<std::int64_t>(slots_)}, {"spread", spread_}};
  }
  std::optional<Point> decide(const std::shared_ptr<const Domain>& domain,
                              const std::vector<Behavior>& behaviors,
                              const std::optional<Point>& current) const override;

 private:
  std::size_t slots_;
  double spread_;
};

namespace detail {
// The wish of behaviour b on component i: the midpoint of its first proposal there, or nothing
// (no proposal, or indifference).
std::optional<double> wish(const Domain& d, const Behavior& b, std::size_t i);
// Per component, the mean of the wishes (on a circle, the direction of the sum of unit vectors);
// the current value, else the component's middle, where nobody wishes anything.
Point fused_wish(const Domain& d, const std::vector<Behavior>& behaviors,
                 const std::optional<Point>& current);
}  // namespace detail

}  // namespace intervote
