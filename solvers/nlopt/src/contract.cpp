// HC4Revise over a Tree: for each comparison, a forward evaluation of its operands over the
// box (outward rounded, enclosure.hpp) and a backward projection from the root to the leaves,
// each node narrowing its arguments to the values that can give a value in its own range.
// Every projection is outward rounded too, so no point of the set is ever removed.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "expression_tree.hpp"
#include "projections.hpp"

namespace intervote::nlopt::detail {

namespace {

using I = Interval;
using Values = boost::container::small_vector<I, 32>;

I of(const Enclosure& e) {
  return e.empty() ? I::empty() : I(e.lower(), e.upper());
}
Enclosure enclosure_of(const I& v) {
  return is_empty(v) ? Enclosure::undefined() : Enclosure(v.lower(), v.upper());
}

bool integer_constant(const Node& n) {
  return n.op == TreeOp::constant && n.value == std::nearbyint(n.value) && std::fabs(n.value) < 1e9;
}

// Narrows node i's arguments from its range v[i]; false when one becomes empty.
bool project(const Tree& t, std::uint32_t i, Values& v) {
  const Node& n = t.nodes[i];
  const I z = v[i];
  I& a = v[n.left];
  I& b = v[n.right];
  switch (n.op) {
    case TreeOp::constant:
      return contains(z, n.value);
    case TreeOp::variable:
      return true;
    case TreeOp::negate:
      return narrow(a, -z);
    case TreeOp::add:
      return narrow(a, fix(z - b)) && narrow(b, fix(z - a));
    case TreeOp::sub:
      return narrow(a, fix(z + b)) && narrow(b, fix(a - z));
    case TreeOp::mul:
      return narrow(a, solve_mul(a, z, b)) && narrow(b, solve_mul(b, z, a));
    case TreeOp::div:
      return narrow(a, fix(z * b)) && narrow(b, solve_mul(b, a, z));
    case TreeOp::pow: {
      const Node& e = t.nodes[n.right];
      if (integer_constant(e)) return narrow(a, inverse_power(a, z, static_cast<int>(e.value)));
      // A huge integer exponent is read as a real one forward (enclosure.hpp), yet negative
      // bases give defined doubles: no contraction then.
      if (e.op == TreeOp::constant)
        return e.value == std::nearbyint(e.value) || narrow(a, inverse_real_power(z, e.value));
      return inverse_general_power(a, b, z);
    }
    case TreeOp::sin:
      return narrow(a, inverse_sin(a, z));
    case TreeOp::cos:
      return narrow(a, inverse_cos(a, z));
    case TreeOp::tan:
      return narrow(a, inverse_tan(a, z));
    case TreeOp::asin:
      return narrow(a, inverse_asin(z));
    case TreeOp::acos:
      return narrow(a, inverse_acos(z));
    case TreeOp::atan:
      return narrow(a, inverse_atan(z));
    case TreeOp::sinh:
      return narrow(a, monotone(z, Fn1::asinh));
    case TreeOp::cosh:
      return narrow(a, inverse_cosh(a, z));
    case TreeOp::tanh:
      return narrow(a, inverse_tanh(z));
    case TreeOp::asinh:
      return narrow(a, monotone(z, Fn1::sinh));
    case TreeOp::acosh:
      return narrow(a, inverse_acosh(z));
    case TreeOp::atanh:
      return narrow(a, inverse_atanh(z));
    case TreeOp::exp:
      return narrow(a, inverse_exp(z));
    case TreeOp::ln:
      return narrow(a, inverse_log(z, Fn1::exp));
    case TreeOp::log2:
      return narrow(a, inverse_log(z, Fn1::exp2));
    case TreeOp::log10:
      return narrow(a, inverse_log(z, Fn1::exp10));
    case TreeOp::sqrt:
      return narrow(a, inverse_sqrt(z));
    case TreeOp::abs: {
      const Node& c = t.nodes[n.left];
      if (c.op == TreeOp::angdiff) {
        // |angdiff(p, q)| in z: the difference lies in z or in -z, two ranges whose hull would
        // span 0 (abs(angdiff(h, 0)) >= 10 on [0, 360] keeps [10, 350], not all). Project each
        // onto angdiff's arguments and join.
        const I zz = meet(z, I(0, kInf));
        if (is_empty(zz)) return false;
        I p1 = v[c.left], q1 = v[c.right], p2 = p1, q2 = q1;
        const I d1 = meet(a, zz), d2 = meet(a, -zz);
        const bool ok1 = !is_empty(d1) && inverse_angdiff(p1, q1, d1, c.value);
        const bool ok2 = !is_empty(d2) && inverse_angdiff(p2, q2, d2, c.value);
        if (!ok1 && !ok2) return false;
        v[c.left] = !ok2 ? p1 : !ok1 ? p2 : join(p1, p2);
        v[c.right] = !ok2 ? q1 : !ok1 ? q2 : join(q1, q2);
      }
      return narrow(a, inverse_abs(a, z));
    }
    case TreeOp::sign:
      return narrow(a, inverse_sign(z));
    case TreeOp::rint:
      return narrow(a, inverse_rint(z));
    case TreeOp::atan2:
      return inverse_atan2(a, b, z);
    case TreeOp::min:
      return inverse_min(a, b, z);
    case TreeOp::max:
      return inverse_max(a, b, z);
    case TreeOp::angdiff:
      return inverse_angdiff(a, b, z, n.value);
    default:
      return true;  // comparisons and logic are handled by the callers
  }
}

// a <= b (less) or a >= b, closed.
bool project_comparison(bool less, I& a, I& b) {
  if (!less) std::swap(a, b);
  const bool ok = narrow(a, I(-kInf, b.upper())) && narrow(b, I(a.lower(), kInf));
  if (!less) std::swap(a, b);
  return ok;
}

class Contractor {
 public:
  explicit Contractor(const Tree& t) : t_(t), v_(t.nodes.size()) {}

  bool node(std::uint32_t i, bool negated, std::span<I> box) {
    const Node& n = t_.nodes[i];
    if (is_comparison(n.op)) return comparison(i, negated, box);
    if (n.op == TreeOp::logical_not) return node(n.left, !negated, box);
    if (!is_logic(n.op)) return true;  // a number: nothing to contract
    const bool conjunction = (n.op == TreeOp::logical_and) != negated;
    if (conjunction) return node(n.left, negated, box) && node(n.right, negated, box);
    Ranges first(box.begin(), box.end());
    const bool left = node(n.left, negated, std::span<I>(first.data(), first.size()));
    const bool right = node(n.right, negated, box);
    if (!left) return right;
    if (!right) {
      std::copy(first.begin(), first.end(), box.begin());
      return true;
    }
    for (std::size_t k = 0; k < box.size(); ++k)
      box[k] = join(box[k], first[k]);
    return true;
  }

  // Appends to `out` boxes of `box` whose union holds every point where node i holds (or, with
  // `negated`, its negation): a disjunction keeps its branches apart, a conjunction contracts
  // each part of its first side by the second. Past `cap` parts, their hull.
  void parts(std::uint32_t i, bool negated, const Ranges& box, std::vector<Ranges>& out,
             std::size_t cap) {
    const Node& n = t_.nodes[i];
    if (n.op == TreeOp::logical_not) return parts(n.left, !negated, box, out, cap);
    if (is_comparison(n.op)) return comparison_parts(i, negated, box, out, cap);
    if (!is_logic(n.op)) {
      out.push_back(box);  // a number: nothing to contract
      return;
    }
    const bool conjunction = (n.op == TreeOp::logical_and) != negated;
    const std::size_t from = out.size();
    if (!conjunction) {
      parts(n.left, negated, box, out, cap);
      parts(n.right, negated, box, out, cap);
    } else {
      std::vector<Ranges> first;
      parts(n.left, negated, box, first, cap);
      for (const Ranges& f : first)
        parts(n.right, negated, f, out, cap);
    }
    if (out.size() - from <= cap) return;
    Ranges h(box.size(), I::empty());
    for (std::size_t k = from; k < out.size(); ++k)
      for (std::size_t j = 0; j < h.size(); ++j)
        h[j] = join(h[j], out[k][j]);
    out.resize(from);
    out.push_back(std::move(h));
  }

  // A comparison's contraction keeping apart the ranges a projection would join: where abs, min
  // or max has a preimage of two ranges (|x - 100| >= 25: x <= 75 or x >= 125; min(a, b) <= z:
  // a <= z or b <= z), the backward pass goes on with each, so `min(abs(h - b), 360 - abs(h -
  // b)) <= w` gives the sector's arcs themselves rather than their hull. At most `cap` boxes.
  void comparison_parts(std::uint32_t c, bool negated, const Ranges& box, std::vector<Ranges>& out,
                        std::size_t cap) {
    if (!forward_comparison(c, negated, std::span<const I>(box.data(), box.size()))) return;
    // Paths that die before the end push nothing: the branch points followed are bounded too.
    branch_budget_ = 2 * cap;
    backward(t_.nodes[c], c, v_, box, out, out.size() + cap);
  }

  // The backward pass from node i - 1 down to the comparison's first node.
  void backward(const Node& cmp, std::uint32_t i, Values v, Ranges box, std::vector<Ranges>& out,
                std::size_t limit) {
    while (i-- > cmp.first) {
      const Node& n = t_.nodes[i];
      if (n.op == TreeOp::variable) {
        if (!narrow(box[n.var], v[i])) return;
        continue;
      }
      I first = I::empty(), second = I::empty();
      std::uint32_t on = n.left, other = n.right;
      if (out.size() + 2 <= limit && branch_budget_ > 0 &&
          branches(n, v, first, second, on, other)) {
        --branch_budget_;
        // Two ranges for argument `on` (abs), or one argument or the other in range (min, max):
        // each goes on alone.
        Values w = v;
        if (narrow(w[on], first) && (n.op == TreeOp::abs || narrow(w[other], second)))
          backward(cmp, i, std::move(w), box, out, limit - 1);
        if (n.op == TreeOp::abs) {
          if (!narrow(v[on], second)) return;
        } else if (!narrow(v[other], first) || !narrow(v[on], second)) {
          return;
        }
        continue;
      }
      if (!project(t_, i, v)) return;
    }
    out.push_back(std::move(box));
  }

  // Whether node n's preimage is two ranges worth following apart: abs(x) in z with z > 0 on
  // both sides of 0 (first: x in z, second: x in -z), min(a, b) <= z where either may be the
  // smaller (first: a in z, second: b >= z.lo; then b in z, a >= z.lo), max alike.
  bool branches(const Node& n, const Values& v, I& first, I& second, std::uint32_t& on,
                std::uint32_t& other) const {
    const I& z = v[&n - t_.nodes.data()];
    if (n.op == TreeOp::abs) {
      if (t_.nodes[n.left].op == TreeOp::angdiff) return false;  // projected by project()
      const I& x = v[n.left];
      const I zz = meet(z, I(0, kInf));
      if (is_empty(zz) || !(zz.lower() > 0)) return false;
      first = meet(x, zz);
      second = meet(x, -zz);
      return !is_empty(first) && !is_empty(second);
    }
    if (n.op != TreeOp::min && n.op != TreeOp::max) return false;
    const I& a = v[n.left];
    const I& b = v[n.right];
    const bool is_min = n.op == TreeOp::min;
    // min: both could be below z's upper end and both are above it somewhere (else the
    // ordinary projection is exact); max mirrored.
    const bool both = is_min ? (a.lower() <= z.upper() && b.lower() <= z.upper() &&
                                a.upper() > z.upper() && b.upper() > z.upper())
                             : (a.upper() >= z.lower() && b.upper() >= z.lower() &&
                                a.lower() < z.lower() && b.lower() < z.lower());
    if (!both) return false;
    // first: the left argument in z, the right beyond z's near end; second: the other way.
    first = z;
    second = is_min ? I(z.lower(), kInf) : I(-kInf, z.upper());
    on = n.left;
    other = n.right;
    return true;
  }

  // The forward pass of comparison c's operands over the box, then the comparison's own
  // projection onto them: false when no point of the box can satisfy it.
  bool forward_comparison(std::uint32_t c, bool negated, std::span<const I> box) {
    const Node& cmp = t_.nodes[c];
    for (std::uint32_t i = cmp.first; i < c; ++i) {
      const Node& n = t_.nodes[i];
      v_[i] = n.op == TreeOp::variable
                  ? box[n.var]
                  : of(forward(n, enclosure_of(v_[n.left]), enclosure_of(v_[n.right])));
      if (is_empty(v_[i])) return false;  // undefined on the whole box
    }
    bool less = cmp.op == TreeOp::less || cmp.op == TreeOp::less_equal;
    if (negated) less = !less;
    return project_comparison(less, v_[cmp.left], v_[cmp.right]);
  }

  bool comparison(std::uint32_t c, bool negated, std::span<I> box) {
    const Node& cmp = t_.nodes[c];
    if (!forward_comparison(c, negated, box)) return false;
    for (std::uint32_t i = c; i-- > cmp.first;) {
      const Node& n = t_.nodes[i];
      if (n.op == TreeOp::variable) {
        if (!narrow(box[n.var], v_[i])) return false;
      } else if (!project(t_, i, v_)) {
        return false;
      }
    }
    return true;
  }

 private:
  const Tree& t_;
  Values v_;
  std::size_t branch_budget_ = 0;
};

void clear(std::span<I> box) {
  for (I& r : box)
    r = I::empty();
}

}  // namespace

Enclosure angdiff(const Enclosure& a, const Enclosure& b, double period) {
  if (a.empty() || b.empty()) return Enclosure::undefined();
  const I r = forward_angdiff(of(a), of(b), period);
  return {r.lower(), r.upper(), a.maybe_undefined() || b.maybe_undefined()};
}

bool contract(const Tree& t, std::span<Interval> box, Side side) {
  if (box.size() != t.domain.size()) return false;
  for (const I& r : box)
    if (is_empty(r)) {
      clear(box);
      return false;
    }
  Contractor c(t);
  if (c.node(static_cast<std::uint32_t>(t.nodes.size() - 1), side == Side::complement, box))
    return true;
  clear(box);
  return false;
}

bool contract_fixpoint(const Tree& t, std::span<Interval> box, Side side, double ratio,
                       int passes) {
  for (int k = 0; k < passes; ++k) {
    const Ranges before(box.begin(), box.end());
    if (!contract(t, box, side)) return false;
    bool shrank = false;
    for (std::size_t i = 0; i < box.size(); ++i) {
      const double w = before[i].upper() - before[i].lower();
      const double cut = w - (box[i].upper() - box[i].lower());
      shrank = shrank || (std::isfinite(w) ? cut > ratio * w : cut > 0);
    }
    if (!shrank) return true;
  }
  return true;
}

namespace {

// A box of the domain as plain ranges of representatives: an arc through the seam (or ending
// at it) of a component the tree reads is split into its range up to the seam and the range
// after it, as box_parts.hpp does for evaluation ([350, 10]: [350, 360] and [0, 10]; [300, 360]:
// [300, 360] and the point 0, the seam's representative).
struct SeamSplit {
  Ranges base, second;
  boost::container::small_vector<std::size_t, 4> split;

  SeamSplit(const Tree& t, const Box& box) : base(box.size()), second(box.size()) {
    for (std::size_t i = 0; i < box.size(); ++i) {
      const Component& c = t.domain[i];
      const intervote::Interval& v = box[i];
      base[i] = I(v.lo, v.hi);
      if (!reads(t, i)) {
        base[i] = I(c.min, c.max);  // never narrowed; an arc may have lo > hi
        continue;
      }
      if (!c.circular || v == whole(c)) continue;
      if (v.lo <= v.hi && v.hi < c.max) continue;
      base[i] = I(v.lo, c.max);
      second[i] = I(c.min, v.lo <= v.hi ? c.min : v.hi);
      split.push_back(i);
    }
  }
  static bool reads(const Tree& t, std::size_t i) {
    return std::binary_search(t.variables.begin(), t.variables.end(), i);
  }
  std::size_t parts() const { return std::size_t{1} << split.size(); }
  Ranges part(std::size_t mask) const {
    Ranges r = base;
    for (std::size_t k = 0; k < split.size(); ++k)
      if ((mask >> k) & 1) r[split[k]] = second[split[k]];
    return r;
  }
  bool is_split(std::size_t i) const {
    return std::find(split.begin(), split.end(), i) != split.end();
  }
};

// A contracted range as an interval of the component (the seam's point max as min).
intervote::Interval as_interval(const Component& c, const I& r) {
  if (c.circular && r.lower() >= c.max) return {c.min, c.min};
  return {r.lower(), r.upper()};
}

}  // namespace

bool contract(const Tree& t, Box& box, Side side) {
  const Domain& d = t.domain;
  if (box.size() != d.size()) return false;
  const SeamSplit s(t, box);
  // Per component, the hull of the contracted ranges of the parts that were not emptied; for a
  // split arc, separately for its range up to the seam and its range after it.
  Ranges joined(box.size(), I::empty()), first_range(box.size(), I::empty()),
      after(box.size(), I::empty());
  bool any = false;
  for (std::size_t mask = 0; mask < s.parts(); ++mask) {
    Ranges part = s.part(mask);
    if (!contract(t, std::span<I>(part.data(), part.size()), side)) continue;
    any = true;
    for (std::size_t i = 0; i < box.size(); ++i)
      joined[i] = join(joined[i], part[i]);
    for (std::size_t k = 0; k < s.split.size(); ++k) {
      const std::size_t i = s.split[k];
      I r = part[i];
      bool second_range = (mask >> k) & 1;
      // The seam's point max of the first range is the representative min of the second.
      if (!second_range && r.lower() == d[i].max) {
        r = I(d[i].min, d[i].min);
        second_range = true;
      }
      I& into = second_range ? after[i] : first_range[i];
      into = join(into, r);
    }
  }
  if (!any) return false;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const Component& c = d[i];
    if (!SeamSplit::reads(t, i)) continue;
    if (!s.is_split(i)) {
      box[i] = as_interval(c, joined[i]);
      continue;
    }
    // The sub-arc from the first kept point after the box's lower end to the last one.
    const I& a = first_range[i];
    const I& z = after[i];
    const double lo = !is_empty(a) ? a.lower() : z.lower();
    double hi = !is_empty(z) ? z.upper() : a.upper();
    if (lo > hi && hi == c.min) hi = c.max;
    box[i] = {lo, hi};
  }
  return true;
}

bool contract_parts(const Tree& t, const Box& box, Side side, BoxList& out) {
  if (box.size() != t.domain.size()) return false;
  const SeamSplit s(t, box);
  bool any = false;
  for (std::size_t mask = 0; mask < s.parts(); ++mask) {
    Ranges part = s.part(mask);
    if (!contract(t, std::span<I>(part.data(), part.size()), side)) continue;
    Box b = box;
    for (std::size_t i = 0; i < box.size(); ++i)
      if (SeamSplit::reads(t, i)) b[i] = as_interval(t.domain[i], part[i]);
    out.push_back(std::move(b));
    any = true;
  }
  return any;
}

bool contract_union(const Tree& t, const Box& box, Side side, BoxList& out, std::size_t cap) {
  if (box.size() != t.domain.size()) return false;
  const SeamSplit s(t, box);
  Contractor c(t);
  std::vector<Ranges> parts;
  const std::size_t before = out.size();
  for (std::size_t mask = 0; mask < s.parts(); ++mask) {
    parts.clear();
    const Ranges r = s.part(mask);
    if (std::any_of(r.begin(), r.end(), [](const I& x) { return is_empty(x); })) continue;
    c.parts(static_cast<std::uint32_t>(t.nodes.size() - 1), side == Side::complement, r, parts,
            cap);
    for (const Ranges& p : parts) {
      Box b = box;
      for (std::size_t i = 0; i < box.size(); ++i)
        if (SeamSplit::reads(t, i)) b[i] = as_interval(t.domain[i], p[i]);
      out.push_back(std::move(b));
    }
  }
  return out.size() > before;
}

Separation separate(const Tree& t, const Box& box) {
  Separation s{box, box, false, false};
  s.outer_empty = !contract(t, s.outer, Side::set);
  s.inner_empty = !contract(t, s.inner, Side::complement);
  return s;
}

}  // namespace intervote::nlopt::detail
