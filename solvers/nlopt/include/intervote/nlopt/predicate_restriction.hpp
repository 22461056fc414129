#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "intervote/nlopt/enclosure.hpp"
#include "intervote/nlopt/expression.hpp"
#include "intervote/restriction/inequality.hpp"
#include "intervote/restriction/restriction.hpp"
#include "intervote/restriction/separator.hpp"

namespace intervote::nlopt {

namespace detail {
struct Tree;
}

// A nonlinear restriction: keep the set where a predicate holds, or forbid it. The predicate is
// a function g of the action with the set {x : g(x) <= 0}; it comes from an Expression
// (a predicate string, read in g <= 0 form) or from C++.
//
// Feasible set. keep: cl(F) = {g <= 0}; forbid: R = {g <= 0}, cl(F) = {g >= 0}. A point where
// g is undefined (NaN, or a callable that threw) is admitted by neither mode: the predicate's
// domain of definition bounds what it allows. g() below folds the mode in, so in both modes a
// point is admitted exactly when g(x) <= 0.
//
// Classification (classify) is certified by interval evaluation: inside only when the upper
// bound of g over the box is <= 0 and g is defined on the whole box; outside when its lower
// bound is > 0 (or g is undefined on the whole box); boundary otherwise. tan over a heading
// range holding a pole is [-inf, inf]: such a box is boundary until bisection separates the
// pole. Certification is with respect to the exact real value of g; admits() rounds to double,
// so the two can disagree only within rounding of the boundary g = 0.
//
// C++ callables. from_callable(domain, g, mode) takes any g such that
//   g(std::span<const double> x)     returns g(x) (convertible to double; NaN where undefined)
//   g(std::span<const Enclosure> x)  returns an Enclosure of g over the box x
// e.g. a generic lambda `[](auto x) { return x[0] * x[0] + x[1] * x[1] - 1; }` (a disc).
// x holds one entry per domain component in domain order: at points circular components are
// wrapped onto [min, max); over boxes an arc through the seam is split into its two ranges, so
// each entry is a plain range of representatives. The contract:
//   - the Enclosure result holds g's value at every point of the box where g is defined, and is
//     maybe_undefined() if g may be undefined somewhere (true whenever the body uses only the
//     operations of enclosure.hpp: one generic body gives both);
//   - g is deterministic and safe to call from several threads at once (no mutable state);
//   - an exception is caught, never propagated: at a point it makes the point undefined (not
//     admitted), over a box it makes the box boundary; failures() counts them.
// `reads` names the components g depends on (default: all), used to split arcs and by
// polygonise.
//
// Separation. A restriction from a predicate string is also a separator (separator.hpp): over a
// box, forward-backward contractors over the predicate's expression tree (HC4Revise, IBEX's
// CtcFwdBwd) give what may hold the set and what may hold its complement, a disjunction's
// branches kept apart. A paving then cuts off what they prove with the box algebra and bisects
// only the rest: a predicate whose atoms bound single components is paved exactly as the box
// path cuts, and a boundary cell shrinks onto the boundary instead of being split blindly. A
// point where the predicate may be undefined (sqrt of a negative, a pole of tan) is never proved
// admitted. A callable has no tree: its pavings classify whole cells.
//
// Thread safety: every member is const and re-entrant; one restriction may be used from any
// number of threads.
class PredicateRestriction final : public Restriction, public Inequality, public Separator {
  // Only the factories construct (apply() needs the restriction owned by a shared_ptr).
  class Passkey {
    Passkey() = default;
    friend class PredicateRestriction;
  };

 public:
  enum class Mode { keep, forbid };
  using PointFunction = std::function<double(std::span<const double>)>;
  using BoxFunction = std::function<Enclosure(std::span<const Enclosure>)>;

  // From a predicate string (see Expression). Throws InputError on `field` when it does not
  // compile or is not a predicate.
  static std::shared_ptr<PredicateRestriction> from_expression(
      std::shared_ptr<const Domain> domain, std::string_view predicate, Mode mode,
      const std::string& field = "restriction");
  static std::shared_ptr<PredicateRestriction> from_expression(
      std::shared_ptr<const Domain> domain, Expression predicate, Mode mode,
      const std::string& field = "restriction");

  template <class G>
  static std::shared_ptr<PredicateRestriction> from_callable(std::shared_ptr<const Domain> domain,
                                                             G g, Mode mode,
                                                             std::string description = "callable",
                                                             std::vector<std::size_t> reads = {}) {
    PointFunction point = [g](std::span<const double> x) { return static_cast<double>(g(x)); };
    BoxFunction box = [g](std::span<const Enclosure> x) { return Enclosure(g(x)); };
    return from_functions(std::move(domain), std::move(point), std::move(box), mode,
                          std::move(description), std::move(reads));
  }
  // The two evaluations given separately (same contract as from_callable).
  static std::shared_ptr<PredicateRestriction> from_functions(std::shared_ptr<const Domain> domain,
                                                              PointFunction point, BoxFunction box,
                                                              Mode mode,
                                                              std::string description = "callable",
                                                              std::vector<std::size_t> reads = {});

  PredicateRestriction(Passkey, std::shared_ptr<const Domain> domain,
                       std::optional<Expression> expression, PointFunction point, BoxFunction box,
                       Mode mode, std::string description, std::vector<std::size_t> reads);

  const Domain& domain() const { return *domain_; }
  const std::shared_ptr<const Domain>& domain_ptr() const { return domain_; }
  Mode mode() const { return mode_; }
  // The predicate string, or the callable's description.
  const std::string& description() const { return description_; }
  // The compiled predicate when built from a string.
  const std::optional<Expression>& expression() const { return expression_; }
  // The components g reads (ascending).
  const std::vector<std::size_t>& reads() const { return reads_; }

  std::string_view kind() const override { return "nonlinear"; }
  // cl(region ∩ F) through the region's paving (Region::constrain).
  RegionPtr apply(const RegionPtr& region) const override;
  bool admits(const Point& x) const override;
  Verdict classify(const Box& b) const override;
  // The core's paving, with find_witness (NLopt) to decide pieces no cell centre lies in.
  PavingOptions paving() const override;

  const Inequality* as_inequality() const override { return this; }
  // The predicate's separator; none for a callable.
  const Separator* separator() const override { return tree_ ? this : nullptr; }
  void separate(const Box& b, BoxList& outer, BoxList& inner) const override;
  // g with the mode folded in (the predicate's g to keep, -g to forbid): x is admitted exactly
  // when g(x) <= 0. NaN where undefined. x holds one value per component.
  double g(std::span<const double> x) const override;
  // An enclosure of that g over a box of the domain (arcs through the seam split and joined).
  Enclosure g(const Box& b) const;
  // Exceptions caught from a callable so far.
  std::size_t failures() const { return failures_.load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<const Domain> domain_;
  std::optional<Expression> expression_;
  PointFunction point_;
  BoxFunction box_;
  Mode mode_;
  std::string description_;
  std::vector<std::size_t> reads_;
  const detail::Tree* tree_ = nullptr;  // the expression's, for its contractors
  bool defined_everywhere_ = false;     // g is defined on the whole domain (proved)
  mutable std::atomic<std::size_t> failures_{0};
};

}  // namespace intervote::nlopt
