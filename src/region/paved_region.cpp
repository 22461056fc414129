#include "intervote/region/paved_region.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "intervote/error.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/region/connected.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/restriction/separator.hpp"

namespace intervote {

namespace {

// The finest tolerance and the largest budgets asked for by any of the restrictions.
PavingOptions merged(PavingOptions o, const std::vector<RestrictionPtr>& rs) {
  for (const RestrictionPtr& r : rs) {
    const PavingOptions p = r->paving();
    o.tolerance = std::min(o.tolerance, p.tolerance);
    o.max_cells = std::max(o.max_cells, p.max_cells);
    o.witness_budget = std::max(o.witness_budget, p.witness_budget);
    o.keep_undecided = o.keep_undecided && p.keep_undecided;
    if (!o.witness) o.witness = p.witness;
  }
  return o;
}

// Where v is cut: the coarsest point of the component's dyadic grid (min + width * k / 2^j)
// strictly inside v, the midpoint when both ends are on the grid. Pavings of one domain then
// share their cell faces, and a restriction whose bounds are grid points at the tolerance's
// level or coarser is paved with cells that end exactly on them.
double split_point(const Component& c, const Interval& v) {
  const double w = c.width();
  // The upper bound as it is, or an arc through the seam unrolled past it. Not lo + width: that
  // may round above v.hi, and a split point on v.hi leaves one half the whole of v, which the
  // paving would split again without end.
  const double lo = v.lo, hi = c.circular && v.hi < v.lo ? v.hi + w : v.hi;
  const double u = (lo - c.min) / w;
  // Past 2^-50 of the width the grid is finer than the bounds' doubles (and k + 1 == k).
  for (int j = 0; j <= 50; ++j) {
    const double n = std::ldexp(1.0, j);
    // The first grid point above lo: u * n is rounded and lo may be a grid point itself, so it
    // is the first, second or third from floor(u * n).
    const double first = std::floor(u * n);
    for (double k = first; k <= first + 2; ++k) {
      const double p = c.min + w * std::ldexp(k, -j);
      if (!(p > lo)) continue;
      if (!(p < hi)) break;
      const double m = c.circular && p >= c.max ? c.min + w * std::ldexp(k - n, -j) : p;
      if (m != v.lo && m != v.hi) return m;  // strictly inside, also once wrapped
    }
  }
  return midpoint(c, v);
}

// The two halves of v along its component (along the arc on a circle).
std::pair<Interval, Interval> halves(const Component& c, const Interval& v) {
  const double m = split_point(c, v);
  if (!c.circular) return {{v.lo, m}, {m, v.hi}};
  return {{v.lo, m == c.min ? c.max : m}, {m, v.hi}};
}

}  // namespace

RegionPtr Region::constrain(const std::shared_ptr<const Restriction>& r) const {
  RegionPtr self = shared_self();
  if (!self) throw Error("Region::constrain: the region must be owned by a std::shared_ptr");
  // A restriction proved to hold on the whole hull leaves the region as it is; one proved to
  // miss the hull empties it: no paving either way.
  if (empty()) return self;
  const Verdict v = r->classify(hull());
  if (v == Verdict::inside) return self;
  if (v == Verdict::outside) return std::make_shared<BoxRegion>(domain_ptr(), BoxList{});
  return std::make_shared<PavedRegion>(std::move(self), std::vector<RestrictionPtr>{r});
}

PavedRegion::PavedRegion(RegionPtr base, std::vector<RestrictionPtr> constraints,
                         const PavingOptions& options)
    : Region(base->domain_ptr()),
      base_(std::move(base)),
      constraints_(std::move(constraints)),
      options_(merged(options, constraints_)) {
  if (!(options_.tolerance > 0) || options_.max_cells == 0)
    throw InputError("paving", "tolerance must be positive and max_cells at least 1");
  std::vector<Box> start;
  for (const RegionPtr& cell : base_->cells())
    start.push_back(cell->hull());
  pave(std::move(start));
  split_into_pieces();
}

PavedRegion::PavedRegion(Slice, RegionPtr base, std::vector<RestrictionPtr> constraints,
                         std::vector<Cell> cells, const PavingOptions& options, bool undecided,
                         std::optional<Point> witness)
    : Region(base->domain_ptr()),
      base_(std::move(base)),
      constraints_(std::move(constraints)),
      cells_(std::move(cells)),
      piece_end_{cells_.size()},
      piece_undecided_{undecided},
      piece_witness_{std::move(witness)},
      options_(options),
      undecided_(undecided ? 1 : 0) {}

Verdict PavedRegion::judge(const Box& b) const {
  Verdict v = base_->classify(b);
  if (v == Verdict::outside) return v;
  bool all_inside = v == Verdict::inside;
  for (const RestrictionPtr& r : constraints_) {
    const Verdict w = r->classify(b);
    if (w == Verdict::outside) return w;
    all_inside = all_inside && w == Verdict::inside;
  }
  return all_inside ? Verdict::inside : Verdict::boundary;
}

void PavedRegion::settle(Box b) {
  // A boundary cell at the finest level. When the set meets the open cell, it stays as it is
  // (one classification). Otherwise the set lies on the cell's faces (a restriction's bound on
  // the cell's edge: it only touches the cell), and the cell becomes those faces, so that the
  // hull does not grow by a cell. Certified for the set's points with double coordinates: the
  // open cell runs from the next double on.
  const Domain& d = domain();
  const auto after = [](double x, double toward) { return std::nextafter(x, toward); };
  Box open = b;
  bool has_inside = false;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!(b[i].lo < b[i].hi)) continue;  // degenerate, or an arc through the seam
    const double lo = after(b[i].lo, b[i].hi), hi = after(b[i].hi, b[i].lo);
    if (!(lo <= hi)) continue;
    open[i] = {lo, hi};
    has_inside = true;
  }
  if (!has_inside || judge(open) != Verdict::outside) {
    const Verdict v = has_inside ? Verdict::boundary : judge(b);
    if (v != Verdict::outside) cells_.push_back({std::move(b), v == Verdict::inside});
    return;
  }
  // A face at the seam is stored at the circle's min (arcs start in [min, max)).
  const auto upper = [&](std::size_t i) {
    return d[i].circular && b[i].hi == d[i].max ? d[i].min : b[i].hi;
  };
  const auto take = [&](Box face) {
    const Verdict v = judge(face);
    if (v == Verdict::inside)
      cells_.push_back({std::move(face), true});
    else if (v == Verdict::boundary)
      settle(std::move(face));  // a face has a dimension less: ends
  };
  // One face holds the set when the rest of the cell, from the next double on, is outside.
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!(b[i].lo < b[i].hi)) continue;
    Box rest = b;
    rest[i] = {after(b[i].lo, b[i].hi), b[i].hi};
    if (judge(rest) == Verdict::outside) {
      rest[i] = {b[i].lo, b[i].lo};
      return take(std::move(rest));
    }
    rest[i] = {b[i].lo, after(b[i].hi, b[i].lo)};
    if (judge(rest) == Verdict::outside) {
      rest[i] = {upper(i), upper(i)};
      return take(std::move(rest));
    }
  }
  // Several faces (the corner of a forbidden box): each in turn.
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!(b[i].lo < b[i].hi)) continue;
    for (double end : {b[i].lo, upper(i)}) {
      Box face = b;
      face[i] = {end, end};
      take(std::move(face));
    }
  }
}

namespace {

// Part of a cell on its way through the constraints' separators: `box` holds what may be in
// the set, `outer` (when not empty) the outer parts of several boxes a disjunction left within
// it, `inner` the parts where some constraint may fail (the rest of `box` is proved).
struct Separating {
  Box box;
  BoxList outer;
  BoxList inner;
};

// Past this many boxes a side is replaced by its hull (sound: the hull holds them all).
constexpr std::size_t kMaxParts = 16;
// Past this many boxes of a cell's proved part, the cell is bisected instead.
constexpr std::size_t kMaxFragments = 64;

void clip_all(const Domain& d, const BoxList& boxes, const Box& to, BoxList& out) {
  for (const Box& b : boxes)
    intersect(d, b, to, out);
}

void cap(const Domain& d, BoxList& boxes) {
  if (boxes.size() > kMaxParts) boxes = BoxList{hull(d, boxes)};
}

// Whether some component of b is narrower than 9/10 of the same component of `from`: a
// contraction worth separating again before a bisection.
bool shrank(const Domain& d, const Box& b, const Box& from) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (width(d[i], b[i]) < 0.9 * width(d[i], from[i])) return true;
  return false;
}

// The number of components on which b is wider than 2^-32 of its component: a sliver of a
// few ulps left between the outward-rounded bounds of both sides of a separator counts as a face.
std::size_t thin_dimension(const Domain& d, const Box& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    n += width(d[i], b[i]) > std::ldexp(d[i].width(), -32) ? 1 : 0;
  return n;
}

// Whether some box of `boxes` meets x (closed).
bool meets_any(const Domain& d, const BoxList& boxes, const Box& x) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const Box& b) { return intersects(d, b, x); });
}

}  // namespace

void PavedRegion::separate(const Box& b, std::size_t from, BoxList& proved,
                           BoxList& undecided) const {
  const Domain& d = domain();
  proved.clear();
  undecided.clear();
  const Verdict base = from > 0 ? Verdict::inside : base_->classify(b);
  if (base == Verdict::outside) return;
  // One part, narrowed constraint by constraint; a constraint that proves it outside ends it.
  Separating p{b, {}, {}};
  if (base == Verdict::boundary) p.inner.push_back(b);
  BoxList outer, inner, clipped;
  for (std::size_t k = from; k < constraints_.size(); ++k) {
    const RestrictionPtr& r = constraints_[k];
    const Separator* sep = r->separator();
    if (!sep) {
      const Verdict v = r->classify(p.box);
      if (v == Verdict::outside) return;
      if (v == Verdict::boundary) p.inner = BoxList{p.box};
      continue;
    }
    sep->separate(p.box, outer, inner);
    if (outer.empty()) return;  // proved outside
    for (Box& u : inner)
      p.inner.push_back(std::move(u));
    if (outer.size() == 1) {
      // A contraction: the part shrinks to it, its other boxes with it.
      if (outer.front() != p.box) {
        Separating c{std::move(outer.front()), {}, {}};
        clip_all(d, p.outer, c.box, c.outer);
        // An earlier disjunction's parts that all miss the contracted part: proved outside.
        if (!p.outer.empty() && c.outer.empty()) return;
        clip_all(d, p.inner, c.box, c.inner);
        p = std::move(c);
      }
    } else if (p.outer.empty()) {
      p.outer = std::move(outer);
    } else {
      // Two disjunctions: their parts meet pairwise.
      clipped.clear();
      for (const Box& o : outer)
        clip_all(d, p.outer, o, clipped);
      if (clipped.empty()) return;
      p.outer = std::move(clipped);
    }
    cap(d, p.outer);
    cap(d, p.inner);
  }
  // What no inner part holds is proved (cut off with the box algebra, as the box path cuts);
  // each inner part, within the outer parts, is left undecided (disjoint from the proved
  // boxes' interiors and from each other).
  BoxList left{p.box}, rest, piece;
  for (const Box& u : p.inner) {
    piece.clear();
    clip_all(d, left, u, piece);
    for (Box& x : piece) {
      if (p.outer.empty()) {
        undecided.push_back(std::move(x));
        continue;
      }
      // Within the outer parts, each counted once.
      BoxList seen;
      for (const Box& o : p.outer) {
        BoxList in;
        intersect(d, x, o, in);
        for (const Box& y : seen) {
          BoxList cut;
          if (forbid_boxes(d, as_span(in), y, cut)) in = std::move(cut);
        }
        for (Box& z : in)
          undecided.push_back(std::move(z));
        seen.push_back(o);
      }
    }
    if (forbid_boxes(d, as_span(left), u, rest)) std::swap(left, rest);
    if (left.empty()) break;
    if (left.size() > kMaxFragments) {
      // Overlapping inner parts cut the rest into too many boxes: the part is left undecided
      // whole (bisection then separates smaller boxes).
      undecided = BoxList{p.box};
      left.clear();
      break;
    }
  }
  for (Box& x : left)
    proved.push_back(std::move(x));
  // An undecided face that the proved boxes and the full undecided ones cover adds nothing to
  // the set's closure (the face of a restriction's bound between two proved boxes).
  if (dimension(b) == 0) return;
  BoxList cover;
  for (const Box& x : proved)
    cover.push_back(x);
  for (const Box& u : undecided)
    if (dimension(u) == dimension(b)) cover.push_back(u);
  const auto covered = [&](const Box& u) {
    if (dimension(u) == dimension(b)) return false;
    BoxList uncovered{u}, remainder;
    for (const Box& x : cover) {
      if (!meets_any(d, uncovered, x)) continue;
      if (forbid_boxes(d, as_span(uncovered), x, remainder)) std::swap(uncovered, remainder);
      if (uncovered.empty()) return true;
    }
    return false;
  };
  undecided.erase(std::remove_if(undecided.begin(), undecided.end(), covered), undecided.end());
}

void PavedRegion::pave(std::vector<Box> start, std::vector<bool> proved_start) {
  // Breadth first, so that the cell budget refines the whole region evenly. A box proved under
  // the base and the constraints but the last (a proved cell of the paving this one refines),
  // and every part of it, is separated by the last constraint alone.
  const Domain& d = domain();
  const std::size_t known = constraints_.empty() ? 0 : constraints_.size() - 1;
  std::deque<std::pair<Box, std::size_t>> todo;
  for (std::size_t k = 0; k < start.size(); ++k)
    todo.emplace_back(std::move(start[k]), k < proved_start.size() && proved_start[k] ? known : 0);
  BoxList proved, undecided;
  // Undecided parts of less dimension than the region, up to rounding (a bound's
  // face between a proved part and a part proved outside, or the sliver of a few ulps where a
  // computed bound's two outward roundings overlap): never bisected, kept below unless proved
  // cells cover them.
  std::vector<Box> faces;
  std::size_t full = 0;  // the dimension of the set's widest start box
  for (const auto& [b, from] : todo)
    full = std::max(full, thin_dimension(d, b));
  while (!todo.empty()) {
    const Box b = std::move(todo.front().first);
    const std::size_t from = todo.front().second;
    todo.pop_front();
    separate(b, from, proved, undecided);
    for (Box& x : proved)
      cells_.push_back({std::move(x), true});
    for (Box& u : undecided) {
      if (thin_dimension(d, u) < full) {
        faces.push_back(std::move(u));
        continue;
      }
      // The widest side relative to its component.
      std::size_t widest = 0;
      double most = -1;
      for (std::size_t i = 0; i < d.size(); ++i) {
        const double w = width(d[i], u[i]) / d[i].width();
        if (w > most) {
          most = w;
          widest = i;
        }
      }
      if (most <= options_.tolerance ||
          cells_.size() + todo.size() + faces.size() + 2 > options_.max_cells) {
        settle(std::move(u));
        continue;
      }
      if (shrank(d, u, b)) {  // contracted: separate it again before splitting it
        todo.emplace_back(std::move(u), from);
        continue;
      }
      const auto [left, right] = halves(d[widest], u[widest]);
      Box other = u;
      u[widest] = left;
      other[widest] = right;
      todo.emplace_back(std::move(u), from);
      todo.emplace_back(std::move(other), from);
    }
  }
  BoxList uncovered, remainder;
  const std::size_t cells = cells_.size();
  for (Box& f : faces) {
    uncovered = BoxList{f};
    for (std::size_t k = 0; k < cells && !uncovered.empty(); ++k) {
      const Cell& c = cells_[k];
      if (!c.proved || !meets_any(d, uncovered, c.box)) continue;
      if (forbid_boxes(d, as_span(uncovered), c.box, remainder)) std::swap(uncovered, remainder);
    }
    if (!uncovered.empty()) settle(std::move(f));
  }
}

void PavedRegion::split_into_pieces() {
  // Cells whose closed boxes share a point are one piece (as for a union of boxes).
  const Domain& d = domain();
  std::vector<std::vector<Cell>> groups;
  std::vector<Box> cell_boxes;  // each cell its own hull
  cell_boxes.reserve(cells_.size());
  for (const Cell& c : cells_)
    cell_boxes.push_back(c.box);
  for (const auto& g :
       connected_groups(d, cell_boxes, [](std::size_t, std::size_t) { return true; })) {
    groups.emplace_back();
    for (std::size_t i : g)
      groups.back().push_back(cells_[i]);
  }
  // A piece without a proved cell needs a witness point, or stays undecided.
  std::vector<std::vector<Cell>> kept;
  std::vector<bool> kept_undecided;
  std::vector<std::optional<Point>> kept_witness;
  undecided_ = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    auto& cells = groups[g];
    bool found = std::any_of(cells.begin(), cells.end(), [](const Cell& c) { return c.proved; });
    std::optional<Point> witness;
    Rng rng(0x5eed0000ULL + g);  // deterministic: the same paving tries the same points
    for (int t = 0; !found && t < options_.witness_budget; ++t) {
      const Box& b = cells[static_cast<std::size_t>(t) % cells.size()].box;
      Point p = midpoint(d, b);
      if (static_cast<std::size_t>(t) >= cells.size())
        for (std::size_t i = 0; i < d.size(); ++i)
          p[i] = wrap(d[i], rng.uniform(b[i].lo, b[i].lo + width(d[i], b[i])));
      found = in_set(p);  // p lies in one of this piece's cells
      if (found) witness = std::move(p);
    }
    // Then the solver's search, on the boundary cells in canonical order (a few at most).
    for (std::size_t k = 0;
         !found && options_.witness && k < std::min<std::size_t>(cells.size(), 8); ++k) {
      auto p = options_.witness(d, cells[k].box, constraints_, rng);
      found = p && intervote::contains(d, cells[k].box, *p) && in_set(*p);
      if (found) witness = std::move(p);
    }
    if (!found) {
      ++undecided_;
      if (!options_.keep_undecided) continue;
    }
    std::sort(cells.begin(), cells.end(),
              [](const Cell& a, const Cell& b) { return canonical_less(a.box, b.box); });
    kept.push_back(std::move(cells));
    kept_undecided.push_back(!found);
    kept_witness.push_back(std::move(witness));
  }
  // Pieces in canonical order of their hulls.
  std::vector<std::pair<Box, std::size_t>> order;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    std::vector<Box> boxes;
    for (const Cell& c : kept[k])
      boxes.push_back(c.box);
    order.emplace_back(intervote::hull(d, boxes), k);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return canonical_less(a.first, b.first); });
  cells_.clear();
  piece_end_.clear();
  piece_undecided_.clear();
  piece_witness_.clear();
  for (const auto& [h, k] : order) {
    for (Cell& c : kept[k])
      cells_.push_back(std::move(c));
    piece_end_.push_back(cells_.size());
    piece_undecided_.push_back(kept_undecided[k]);
    piece_witness_.push_back(std::move(kept_witness[k]));
  }
}

Box PavedRegion::hull() const {
  std::vector<Box> boxes;
  boxes.reserve(cells_.size());
  for (const Cell& c : cells_)
    boxes.push_back(c.box);
  return intervote::hull(domain(), boxes);
}

std::optional<Box> PavedRegion::inner_hull() const {
  std::vector<Box> boxes;
  for (const Cell& c : cells_)
    if (c.proved) boxes.push_back(c.box);
  for (const std::optional<Point>& w : piece_witness_)
    if (w) {
      Box b;
      for (double x : *w)
        b.push_back({x, x});
      boxes.push_back(std::move(b));
    }
  if (boxes.empty()) return std::nullopt;
  return intervote::hull(domain(), boxes);
}

bool PavedRegion::in_set(const Point& x) const {
  if (!base_->contains(x)) return false;
  for (const RestrictionPtr& r : constraints_)
    if (!r->admits(x)) return false;
  return true;
}

bool PavedRegion::contains(const Point& x) const {
  if (!in_set(x)) return false;
  // In one of this region's cells: a piece holds only its own part of the set (the cells of two
  // pieces share no point), and a dropped undecided piece holds none.
  return std::any_of(cells_.begin(), cells_.end(),
                     [&](const Cell& c) { return intervote::contains(domain(), c.box, x); });
}

double PavedRegion::measure() const {
  double m = 0;
  for (const Cell& c : cells_)
    m += volume(domain(), c.box);
  return m;
}

RegionList PavedRegion::pieces() const {
  if (cells_.empty()) return {};
  if (piece_end_.size() == 1)
    if (RegionPtr self = shared_self()) return {self};
  RegionList out;
  std::size_t begin = 0;
  for (std::size_t k = 0; k < piece_end_.size(); ++k) {
    const std::size_t end = piece_end_[k];
    std::vector<Cell> cells(cells_.begin() + static_cast<std::ptrdiff_t>(begin),
                            cells_.begin() + static_cast<std::ptrdiff_t>(end));
    out.push_back(std::shared_ptr<const PavedRegion>(
        new PavedRegion(Slice{}, base_, constraints_, std::move(cells), options_,
                        piece_undecided_[k], piece_witness_[k])));
    begin = end;
  }
  return out;
}

RegionList PavedRegion::cells() const {
  RegionList out;
  for (const Cell& c : cells_)
    out.push_back(std::shared_ptr<const PavedRegion>(
        new PavedRegion(Slice{}, base_, constraints_, {c}, options_, false, std::nullopt)));
  return out;
}

Verdict PavedRegion::classify(const Box& b) const {
  bool meets = false;
  for (const Cell& c : cells_) {
    if (c.proved && inside(domain(), b, c.box)) return Verdict::inside;
    meets = meets || cuts(domain(), b, c.box);
  }
  return meets ? Verdict::boundary : Verdict::outside;
}

RegionPtr PavedRegion::keep(const Box& k) const {
  return constrain(std::make_shared<BoxRestriction>(domain_ptr(), k, BoxRestriction::Mode::keep));
}

RegionPtr PavedRegion::forbid(const Box& r) const {
  return constrain(std::make_shared<BoxRestriction>(domain_ptr(), r, BoxRestriction::Mode::forbid));
}

RegionPtr PavedRegion::constrain(const RestrictionPtr& r) const {
  if (cells_.empty()) return shared_self();
  const Verdict v = r->classify(hull());
  if (v == Verdict::outside) return std::make_shared<BoxRegion>(domain_ptr(), BoxList{});
  // Refine this paving rather than pave the base again.
  std::vector<RestrictionPtr> all = constraints_;
  all.push_back(r);
  auto out = std::shared_ptr<PavedRegion>(new PavedRegion(
      Slice{}, base_, std::move(all), {}, merged(options_, {r}), false, std::nullopt));
  std::vector<Box> start;
  std::vector<bool> proved;
  start.reserve(cells_.size());
  for (const Cell& c : cells_) {
    start.push_back(c.box);
    proved.push_back(c.proved);
  }
  out->pave(std::move(start), std::move(proved));
  out->split_into_pieces();
  return out;
}

std::optional<Point> PavedRegion::sample(Rng& rng) const {
  if (cells_.empty()) return std::nullopt;
  const Domain& d = domain();
  double total = 0;
  for (const Cell& c : cells_)
    total += volume(d, c.box);
  // Rejection from the cells by volume: uniform on the set (proved cells always accept).
  for (int attempt = 0; attempt < 1000; ++attempt) {
    std::size_t pick = 0;
    if (total > 0) {
      double u = rng.uniform() * total;
      for (pick = 0; pick + 1 < cells_.size(); ++pick) {
        const double w = volume(d, cells_[pick].box);
        if (u < w) break;
        u -= w;
      }
    } else {
      pick = rng.index(cells_.size());
    }
    const Cell& c = cells_[pick];
    Point p(d.size());
    for (std::size_t i = 0; i < d.size(); ++i)
      p[i] = c.box[i].degenerate()
                 ? c.box[i].lo
                 : wrap(d[i], rng.uniform(c.box[i].lo, c.box[i].lo + width(d[i], c.box[i])));
    if (in_set(p)) return p;  // p lies in cell c (proved: the set in real arithmetic)
  }
  // A piece decided by its witness alone may be too thin for rejection: its witness.
  for (const std::optional<Point>& w : piece_witness_)
    if (w) return *w;
  return std::nullopt;
}

std::optional<Point> PavedRegion::toward_centre(const Box& cell, const Point& p,
                                                bool search) const {
  const Domain& d = domain();
  Point m = midpoint(d, cell);
  if (!in_set(m)) return std::nullopt;
  if (!search) return m;
  // Bisection on the segment from p (not in the set) to the centre (in it), unrolled along the
  // cell's arcs: the last point found in the set is within 2^-40 of the segment from the edge.
  Point lo(d.size()), span(d.size()), q(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double from = cell[i].lo;
    const auto along = [&](double v) {
      if (!d[i].circular) return v - from;
      const double u = std::fmod(v - from, d[i].width());  // forward along the arc
      return u < 0 ? u + d[i].width() : u;
    };
    lo[i] = along(p[i]);
    span[i] = along(m[i]) - lo[i];
  }
  double out = 0, in = 1;
  for (int k = 0; k < 40; ++k) {
    const double t = (out + in) / 2;
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double v = cell[i].lo + lo[i] + t * span[i];
      q[i] = d[i].circular ? wrap(d[i], v) : v;
    }
    if (in_set(q)) {
      in = t;
      m = q;
    } else {
      out = t;
    }
  }
  return m;
}

std::optional<Point> PavedRegion::nearest(const Point& x) const {
  if (contains(x)) return x;
  // The nearest point of each cell when the set holds it, else the point nearest to it on the
  // way to the cell's centre that the set holds: exact for a proved cell but within rounding of
  // the boundary (a proved cell may end on the boundary in real arithmetic, where the double
  // evaluation of a restriction can round either way), within the paving's tolerance for a
  // boundary cell.
  const Domain& d = domain();
  std::optional<Point> best;
  double best_d = 0;
  for (const Cell& c : cells_) {
    Point p = intervote::nearest(d, c.box, x);
    // p, then the centre, lie in cell c: the set's membership is the question.
    if (!in_set(p)) {
      std::optional<Point> q = toward_centre(c.box, p, c.proved);
      if (!q) continue;
      p = std::move(*q);
    }
    const double dist = normalized_distance(d, p, x);
    if (!best || dist < best_d) {
      best = std::move(p);
      best_d = dist;
    }
  }
  // The witness points found when the pieces were decided are in the set too.
  for (const std::optional<Point>& w : piece_witness_) {
    if (!w) continue;
    const double dist = normalized_distance(d, *w, x);
    if (!best || dist < best_d) {
      best = *w;
      best_d = dist;
    }
  }
  return best;
}

}  // namespace intervote
