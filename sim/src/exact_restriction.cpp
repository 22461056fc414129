// AvoidObstacle's exact restriction: the coupled set of moves that end in the obstacle's cell.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "intervote/error.hpp"
#include "intervote/sim/behaviors.hpp"

#ifdef INTERVOTE_SIM_HAVE_NLOPT
#include "intervote/geometry/interval.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/region/region.hpp"
#endif

namespace intervote::sim {

#ifdef INTERVOTE_SIM_HAVE_NLOPT

namespace {

// The larger of two values: std::max on doubles, the enclosure's max (found by ADL, preferred
// over the std::max template) on boxes.
template <class T>
T larger(const T& a, const T& b) {
  using std::max;
  return max(a, b);
}

// The predicate restriction, with a shortcut: every move
// that ends in the cell lies in the box `reach` (the sector × [near, far]), so a box that
// `reach` does not cut is admitted whole without evaluating the predicate, and an alternative
// it does not cut is left as it is (no paving).
class ExactAvoidRestriction final : public Restriction {
 public:
  ExactAvoidRestriction(std::shared_ptr<const Domain> domain, RestrictionPtr predicate, Box reach)
      : domain_(std::move(domain)), predicate_(std::move(predicate)), reach_(std::move(reach)) {}
  std::string_view kind() const override { return predicate_->kind(); }
  RegionPtr apply(const RegionPtr& region) const override {
    if (region->empty() || !cuts(*domain_, region->hull(), reach_)) return region;
    return region->constrain(shared_from_this());
  }
  bool admits(const Point& x) const override { return predicate_->admits(x); }
  Verdict classify(const Box& b) const override {
    if (!cuts(*domain_, b, reach_)) return Verdict::inside;
    return predicate_->classify(b);
  }
  PavingOptions paving() const override { return predicate_->paving(); }

 private:
  std::shared_ptr<const Domain> domain_;
  RestrictionPtr predicate_;
  Box reach_;
};

}  // namespace

bool exact_restriction_available() {
  return true;
}

RestrictionPtr avoid_exact_restriction(const std::shared_ptr<const Domain>& domain, Vec2 p,
                                       Cell c) {
  // The move (speed, heading) ends at E = p + speed (sin h, cos h); E lies in the closed cell
  // [x0, x0 + 1] × [y0, y0 + 1] exactly when g(speed, heading) <= 0 for
  //   g = max(x0 - Ex, Ex - x0 - 1, y0 - Ey, Ey - y0 - 1).
  // One generic body gives the point value (doubles) and the certified box enclosure
  // (intervote::nlopt::Enclosure: outward-rounded sin, cos, + and *).
  const double px = p.x, py = p.y, x0 = c.x, y0 = c.y;
  auto g = [px, py, x0, y0](auto x) {
    using std::cos;
    using std::sin;
    const auto h = x[1] * (std::numbers::pi / 180);
    const auto ex = px + x[0] * sin(h);
    const auto ey = py + x[0] * cos(h);
    return larger(larger(x0 - ex, ex - (x0 + 1)), larger(y0 - ey, ey - (y0 + 1)));
  };
  const ObstacleView v = view_obstacle(p, c);
  Box reach{Interval{v.near, v.far},
            make_interval((*domain)[1], v.sector_lo, v.sector_hi, false, "heading")};
  return std::make_shared<ExactAvoidRestriction>(
      domain,
      nlopt::PredicateRestriction::from_callable(
          domain, g, nlopt::PredicateRestriction::Mode::forbid,
          "move ends in cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"),
      std::move(reach));
}

#else

bool exact_restriction_available() {
  return false;
}

RestrictionPtr avoid_exact_restriction(const std::shared_ptr<const Domain>&, Vec2, Cell) {
  throw InputError("restriction",
                   "the exact AvoidObstacle restriction needs intervote::nlopt; this build has "
                   "none (configure with NLopt)");
}

#endif

}  // namespace intervote::sim
