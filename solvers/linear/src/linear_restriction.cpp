#include "intervote/linear/linear_restriction.hpp"

#include <cmath>
#include <optional>

#include "intervote/error.hpp"
#include "intervote/linear/polytope_region.hpp"

#include "polytope_support.hpp"

namespace intervote::linear {

using namespace detail;

namespace {

constexpr double kSmallest = 0x1p-100, kLargest = 0x1p100;

// The box the half-spaces are when each bounds one component at a bound that is a double
// (b / a exact): unnamed sides at the domain's bounds; on a circle clamped to [min, max], the
// seam's point stored as min. An empty box (some lo > hi) when they exclude each other; nullopt
// when they are no box.
std::optional<Box> as_box_bounds(const Domain& d, const std::vector<std::vector<double>>& rows,
                                 const std::vector<double>& bounds) {
  Box box = whole(d);
  std::vector<double> lo(d.size(), -INFINITY), hi(d.size(), INFINITY);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::size_t at = d.size(), nonzero = 0;
    for (std::size_t c = 0; c < d.size(); ++c)
      if (rows[i][c] != 0) ++nonzero, at = c;
    if (nonzero != 1) return std::nullopt;
    const double a = rows[i][at], b = bounds[i], q = b / a;
    if (!std::isfinite(q) || std::fma(a, q, -b) != 0) return std::nullopt;
    if (a > 0)
      hi[at] = std::min(hi[at], q);
    else
      lo[at] = std::max(lo[at], q);
  }
  for (std::size_t c = 0; c < d.size(); ++c) {
    Interval v{std::isfinite(lo[c]) ? lo[c] : d[c].min, std::isfinite(hi[c]) ? hi[c] : d[c].max};
    if (d[c].circular) v = {std::max(v.lo, d[c].min), std::min(v.hi, d[c].max)};
    if (v.lo > v.hi) return Box{};
    if (d[c].circular && v.lo == d[c].max) v = {d[c].min, d[c].min};
    box[c] = v;
  }
  return box;
}

}  // namespace

LinearRestriction::LinearRestriction(std::shared_ptr<const Domain> domain,
                                     const std::vector<HalfSpace>& halves, Mode mode,
                                     const std::string& field)
    : domain_(std::move(domain)), mode_(mode) {
  const Domain& d = *domain_;
  if (halves.empty()) throw InputError(field, "expected at least one half-space");
  // Every half-space over the components it names, then one polytope over all of them.
  set_.box = whole(d);
  std::vector<std::size_t> over;
  std::vector<std::vector<double>> rows;  // over all components
  std::vector<double> bounds;
  for (std::size_t k = 0; k < halves.size(); ++k) {
    const std::string f = field + '[' + std::to_string(k) + ']';
    std::vector<double> row(d.size(), 0.0);
    std::vector<bool> named(d.size(), false);
    for (const auto& [name, value] : halves[k].a) {
      const std::string fa = f + ".a." + name;
      const std::size_t i = d.index(name, fa);
      if (named[i]) throw InputError(fa, "component named twice");
      named[i] = true;
      if (!std::isfinite(value)) throw InputError(fa, "expected a finite coefficient");
      // Exact arithmetic stays cheap on numbers of moderate exponent.
      if (value != 0 && (std::fabs(value) < kSmallest || std::fabs(value) > kLargest))
        throw InputError(fa, "a non-zero coefficient must have a magnitude in [2^-100, 2^100]");
      row[i] = value;
    }
    bool nonzero = false;
    for (double v : row)
      nonzero = nonzero || v != 0;
    if (!nonzero) throw InputError(f + ".a", "expected a non-zero coefficient");
    if (!std::isfinite(halves[k].le)) throw InputError(f + ".le", "expected a finite bound");
    if (std::fabs(halves[k].le) > kLargest * kLargest)
      throw InputError(f + ".le", "the bound's magnitude must be at most 2^200");
    rows.push_back(std::move(row));
    bounds.push_back(halves[k].le);
  }
  if (auto box = as_box_bounds(d, rows, bounds)) {
    // Each half-space bounds one component at a double: the box restriction, its bounds as
    // written (past the domain too, as a box restriction's may be).
    if (!box->empty()) box_ = std::make_shared<BoxRestriction>(domain_, *box, mode_);
    empty_ = box->empty();
  }
  for (std::size_t c = 0; c < d.size(); ++c)
    for (const auto& row : rows)
      if (row[c] != 0) {
        over.push_back(c);
        break;
      }
  set_.over = over;
  set_.a = Matrix(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(over.size()));
  set_.b = Vector(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < over.size(); ++j)
      set_.a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][over[j]];
    set_.b(static_cast<Eigen::Index>(i)) = bounds[i];
  }
  if (!box_ && !empty_) empty_ = !simplify(d, set_) || linear::empty(d, set_);
}

RegionPtr LinearRestriction::apply(const RegionPtr& region) const {
  if (box_) return box_->apply(region);
  if (region->empty()) return region;
  if (empty_) {
    if (mode_ == Mode::forbid) return region;
    return PolytopeRegion::make(region->domain_ptr(), {});
  }
  const auto keep_or_forbid = [&](std::span<const Polytope> parts) {
    return mode_ == Mode::keep ? PolytopeRegion::keep_set(domain_, parts, set_)
                               : PolytopeRegion::forbid_set(domain_, parts, set_);
  };
  if (const BoxList* boxes = region->as_boxes())
    return keep_or_forbid(PolytopeRegion::parts_of(as_span(*boxes)));
  if (const auto* p = dynamic_cast<const PolytopeRegion*>(region.get()))
    return keep_or_forbid(p->parts());
  return region->constrain(shared_from_this());
}

bool LinearRestriction::admits(const Point& x) const {
  if (box_) return box_->admits(x);
  if (empty_) return mode_ == Mode::forbid;
  if (mode_ == Mode::keep) return contains(*domain_, set_, x);
  // x ∈ cl(F) = the complement of R's interior: some facet of R, or a bound of its box that is
  // inside the domain, holds x on or beyond it.
  const Domain& d = *domain_;
  for (std::size_t c = 0; c < d.size(); ++c) {
    const Interval& r = set_.box[c];
    if (d[c].circular) {
      if (r == whole(d[c])) continue;
      const double t = wrap(d[c], x[c]);
      if (!intervote::contains(d[c], r, t) || t == r.lo || t == wrap(d[c], r.hi)) return true;
      continue;
    }
    const bool above = r.lo < x[c] || (r.lo <= d[c].min && r.lo <= x[c]);
    const bool below = x[c] < r.hi || (r.hi >= d[c].max && x[c] <= r.hi);
    if (!(above && below)) return true;
  }
  // On a circle the seam's point reads as min and as max: inside R's interior only when every
  // reading is strictly inside every facet.
  return any_reading(d, set_, x, [&](const std::vector<double>& v) {
    for (std::size_t i = 0; i < set_.facets(); ++i)
      if (affine_sign(facet(set_, i), v, set_.b(static_cast<Eigen::Index>(i))) >= 0) return true;
    return false;
  });
}

Verdict LinearRestriction::classify(const Box& b) const {
  if (box_) return box_->classify(b);
  if (empty_) return mode_ == Mode::keep ? Verdict::outside : Verdict::inside;
  const PolytopeRegion set(domain_, {set_});
  const Verdict v = set.classify(b);
  if (mode_ == Mode::keep || v == Verdict::boundary) return v;
  // F is the complement of R: inside R is outside cl(F), outside R inside it.
  return v == Verdict::inside ? Verdict::outside : Verdict::inside;
}

}  // namespace intervote::linear
