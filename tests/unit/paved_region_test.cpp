// The generic paving behind Region::constrain, on a disc whose classification is exact
// (nearest and farthest points of a box from the centre), so every expectation is geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/region/paved_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/select/point_selectors.hpp"

namespace {

using namespace intervote;

// Keep the closed disc of radius r around (cx, cy) on components 0 and 1 (linear).
class Disc final : public Restriction {
 public:
  Disc(double cx, double cy, double r) : cx_(cx), cy_(cy), r_(r) {}
  std::string_view kind() const override { return "disc"; }
  RegionPtr apply(const RegionPtr& region) const override {
    return region->constrain(shared_from_this());
  }
  bool admits(const Point& x) const override { return std::hypot(x[0] - cx_, x[1] - cy_) <= r_; }
  Verdict classify(const Box& b) const override {
    auto near = [](double c, const Interval& v) { return std::clamp(c, v.lo, v.hi) - c; };
    auto far = [](double c, const Interval& v) { return std::max(c - v.lo, v.hi - c); };
    const double dmin = std::hypot(near(cx_, b[0]), near(cy_, b[1]));
    const double dmax = std::hypot(far(cx_, b[0]), far(cy_, b[1]));
    if (dmax <= r_) return Verdict::inside;
    if (dmin >= r_) return Verdict::outside;  // touches at most at a boundary point
    return Verdict::boundary;
  }

 private:
  double cx_, cy_, r_;
};

// Admits nothing it can be asked about, and never decides a box.
class Undecidable final : public Restriction {
 public:
  std::string_view kind() const override { return "undecidable"; }
  RegionPtr apply(const RegionPtr& region) const override {
    return region->constrain(shared_from_this());
  }
  bool admits(const Point&) const override { return false; }
  Verdict classify(const Box&) const override { return Verdict::boundary; }
  PavingOptions paving() const override {
    PavingOptions o;
    o.tolerance = 1.0 / 8;
    return o;
  }
};

std::shared_ptr<const Domain> plane() {
  return std::make_shared<const Domain>(
      std::vector<Component>{{"x", -2, 2, false}, {"y", -2, 2, false}});
}

RegionPtr square(const std::shared_ptr<const Domain>& d) {
  return std::make_shared<BoxRegion>(d, Box{{-2, 2}, {-2, 2}});
}

TEST(PavedRegion, DiscIsPavedWithinTheTolerance) {
  const auto d = plane();
  const RegionPtr r = std::make_shared<Disc>(0, 0, 1)->apply(square(d));
  ASSERT_EQ(r->kind(), "paved");
  const auto& p = dynamic_cast<const PavedRegion&>(*r);
  // Cells are at most 4/64 wide: the boundary band is within one cell diagonal of the circle.
  const double cell = 4.0 / 64, band = cell * std::sqrt(2.0);
  double proved = 0, all = 0;
  for (const auto& c : p.paving()) {
    const double v = volume(*d, c.box);
    all += v;
    if (c.proved) proved += v;
  }
  // Proved cells lie inside the disc, all cells cover it.
  EXPECT_LE(proved, std::numbers::pi);
  EXPECT_GE(all, std::numbers::pi);
  EXPECT_GE(proved, std::numbers::pi * (1 - band) * (1 - band));
  EXPECT_LE(all, std::numbers::pi * (1 + band) * (1 + band));
  EXPECT_DOUBLE_EQ(r->measure(), all);
  // The hull is an outer hull of [-1, 1]^2, tight to a cell.
  const Box h = r->hull();
  for (const Interval& v : h) {
    EXPECT_LE(v.lo, -1.0);
    EXPECT_GE(v.lo, -1.0 - cell);
    EXPECT_GE(v.hi, 1.0);
    EXPECT_LE(v.hi, 1.0 + cell);
  }
  EXPECT_EQ(r->pieces().size(), 1u);
  EXPECT_EQ(r->undecided(), 0u);
  // Membership is exact, not the paving's.
  EXPECT_TRUE(r->contains({0.70, 0.71}));   // 0.9970 from the centre
  EXPECT_FALSE(r->contains({0.71, 0.71}));  // 1.0041
  EXPECT_FALSE(r->contains({0.0, 2.0}));
}

// Region::shape: the paving's cells, inside cells within the disc, boundary cells across its
// circle (each told by the cell's nearest and farthest points from the centre, computed here).
TEST(PavedRegion, ShapeIsThePavingsCellsMarkedInsideOrBoundary) {
  const auto d = plane();
  const RegionPtr r = std::make_shared<Disc>(0, 0, 1)->apply(square(d));
  const RegionShape shape = r->shape();
  EXPECT_EQ(shape.kind, "paved");
  EXPECT_TRUE(shape.exact);
  ASSERT_EQ(shape.cells.size(), r->size());
  std::size_t inside = 0, boundary = 0;
  for (const RegionShape::Cell& c : shape.cells) {
    const double fx = std::max(std::fabs(c.box[0].lo), std::fabs(c.box[0].hi));
    const double fy = std::max(std::fabs(c.box[1].lo), std::fabs(c.box[1].hi));
    const double nx = c.box[0].lo > 0 ? c.box[0].lo : c.box[0].hi < 0 ? -c.box[0].hi : 0;
    const double ny = c.box[1].lo > 0 ? c.box[1].lo : c.box[1].hi < 0 ? -c.box[1].hi : 0;
    if (c.inside) {
      ++inside;
      EXPECT_LE(std::hypot(fx, fy), 1.0);
    } else {
      ++boundary;
      EXPECT_LT(std::hypot(nx, ny), 1.0);
      EXPECT_GT(std::hypot(fx, fy), 1.0);
    }
  }
  EXPECT_GT(inside, 0u);
  EXPECT_GT(boundary, 0u);
}

// A union of boxes is its boxes, all inside: the square minus its middle is four boxes of
// total area 16 - 1.
TEST(PavedRegion, ABoxRegionsShapeIsItsBoxes) {
  const auto d = plane();
  const RegionPtr r = square(d)->forbid(Box{{-0.5, 0.5}, {-0.5, 0.5}});
  const RegionShape shape = r->shape();
  EXPECT_EQ(shape.kind, "box");
  EXPECT_TRUE(shape.exact);
  ASSERT_EQ(shape.cells.size(), 4u);
  double area = 0;
  for (const RegionShape::Cell& c : shape.cells) {
    EXPECT_TRUE(c.inside);
    area += (c.box[0].hi - c.box[0].lo) * (c.box[1].hi - c.box[1].lo);
  }
  EXPECT_DOUBLE_EQ(area, 15);
}

TEST(PavedRegion, ForbiddingTheMiddleSplitsTheDiscInTwo) {
  const auto d = plane();
  RegionPtr r = std::make_shared<Disc>(0, 0, 1)->apply(square(d));
  r = BoxRestriction(d, Box{{-0.25, 0.25}, {-2, 2}}, BoxRestriction::Mode::forbid).apply(r);
  const auto pieces = r->pieces();
  ASSERT_EQ(pieces.size(), 2u);
  // Canonical order: the left half first; each lies on its side of the forbidden strip. The
  // strip's sides are points of the domain's dyadic grid (-2 + 4 * 7/16): cells end on them, so
  // the hulls are exact there; the disc's sides +-1 are met in one point each, a cell's face.
  EXPECT_EQ(pieces[0]->hull()[0], (Interval{-1, -0.25}));
  EXPECT_EQ(pieces[1]->hull()[0], (Interval{0.25, 1}));
  EXPECT_FALSE(r->contains({0.0, 0.0}));
  EXPECT_TRUE(r->contains({0.5, 0.0}));
  // A piece holds its own part of the set only: its nearest point to a point of the other
  // piece is on its own side.
  EXPECT_FALSE(pieces[0]->contains({0.5, 0.0}));
  EXPECT_TRUE(pieces[1]->contains({0.5, 0.0}));
  EXPECT_EQ(pieces[0]->nearest({0.5, 0.0}), (Point{-0.25, 0.0}));
  EXPECT_EQ(pieces[1]->nearest({0.5, 0.0}), (Point{0.5, 0.0}));
}

TEST(PavedRegion, ADiscOutsideTheDomainIsProvedEmpty) {
  const auto d = plane();
  const RegionPtr r = std::make_shared<Disc>(10, 10, 1)->apply(square(d));
  EXPECT_TRUE(r->empty());
  EXPECT_EQ(r->pieces().size(), 0u);
  EXPECT_EQ(r->undecided(), 0u);
}

TEST(PavedRegion, SamplesAndNearestPointsLieInTheSet) {
  const auto d = plane();
  const RegionPtr r = std::make_shared<Disc>(0.5, 0, 1)->apply(square(d));
  Rng rng(3);
  for (int i = 0; i < 500; ++i) {
    const auto p = r->sample(rng);
    ASSERT_TRUE(p.has_value());
    EXPECT_TRUE(r->contains(*p));
  }
  // From (-2, 0) the true nearest point is (-0.5, 0): within a cell of it.
  const auto q = r->nearest({-2, 0});
  ASSERT_TRUE(q.has_value());
  EXPECT_TRUE(r->contains(*q));
  EXPECT_NEAR((*q)[0], -0.5, 4.0 / 64 * std::sqrt(2.0));
  EXPECT_NEAR((*q)[1], 0.0, 4.0 / 64 * std::sqrt(2.0));
  // A point inside is its own nearest point.
  EXPECT_EQ(*r->nearest({0.5, 0.25}), (Point{0.5, 0.25}));
}

TEST(PavedRegion, UndecidedPiecesAreKeptAndCounted) {
  const auto d = plane();
  const RegionPtr r = std::make_shared<Undecidable>()->apply(square(d));
  EXPECT_FALSE(r->empty());
  EXPECT_EQ(r->undecided(), 1u);  // one piece, no witness: kept by default
  // The agenda counts it; the selector finds no point in it.
  Options o;
  o.vote.tiebreak = TieBreak::first;
  ActionSelector selector(d, o);
  const std::vector<Behavior> behaviors{
      {"A",
       {Alternative::from_bounds(*d, {{"x", {-2, 2}}, {"y", {-2, 2}}})},
       {std::make_shared<Undecidable>()}}};
  const Decision dec = selector.decide(behaviors);
  EXPECT_EQ(dec.agenda.size(), 1u);
  EXPECT_EQ(dec.undecided, 1u);
  EXPECT_FALSE(dec.action.has_value());
  // median-before has no median to put in its place: the piece stays, undecided, and counted.
  o.before = BeforeVote::median;
  const Decision before = ActionSelector(d, o).decide(behaviors);
  EXPECT_EQ(before.agenda.size(), 1u);
  EXPECT_EQ(before.undecided, 1u);
  EXPECT_FALSE(before.action.has_value());
}

TEST(PavedRegion, DecisionWithADiscRestriction) {
  const auto d = plane();
  Options o;
  o.vote.tiebreak = TieBreak::first;
  o.select.method = std::make_shared<const intervote::ClosestCurrentSelector>();
  ActionSelector selector(d, o);
  // A proposes the whole square; B keeps the disc of radius 1 around (1, 0).
  const std::vector<Behavior> behaviors{
      {"A", {Alternative::from_bounds(*d, {{"x", {-2, 2}}, {"y", {-2, 2}}})}, {}},
      {"B", {}, {std::make_shared<Disc>(1, 0, 1)}}};
  const Decision dec = selector.decide(behaviors, Point{-2, 0});
  ASSERT_EQ(dec.agenda.size(), 1u);
  ASSERT_TRUE(dec.action.has_value());
  EXPECT_TRUE(Disc(1, 0, 1).admits(*dec.action));
  EXPECT_NEAR((*dec.action)[0], 0.0, 4.0 / 64 * std::sqrt(2.0));
  // Same inputs, same decision.
  const Decision again = selector.decide(behaviors, Point{-2, 0});
  EXPECT_EQ(*again.action, *dec.action);
}

// Decides nothing where x < 0 (boundary, admits nothing), holds everywhere else.
class UndecidableLeft final : public Restriction {
 public:
  std::string_view kind() const override { return "undecidable-left"; }
  RegionPtr apply(const RegionPtr& region) const override {
    return region->constrain(shared_from_this());
  }
  bool admits(const Point& x) const override { return x[0] >= 0; }
  Verdict classify(const Box& b) const override {
    return b[0].lo >= 0 ? Verdict::inside : Verdict::boundary;
  }
};

// The best score is an undecided piece (no point found in it): the action comes from the next
// best entry. A's entry [-2, -1] and B's [1, 2] tie at 3 points; the first tie-break picks A's,
// which yields to B's.
TEST(PavedRegion, AnUndecidedWinnerWithoutAPointYieldsToTheNextBest) {
  const auto d = plane();
  const auto r = std::make_shared<UndecidableLeft>();
  const std::vector<Behavior> behaviors{
      {"A", {Alternative::from_bounds(*d, {{"x", {-2, -1}}, {"y", {0, 1}}})}, {r}},
      {"B", {Alternative::from_bounds(*d, {{"x", {1, 2}}, {"y", {0, 1}}})}, {}}};
  Options o;
  o.vote.tiebreak = TieBreak::first;
  const Decision dec = ActionSelector(d, o).decide(behaviors);
  ASSERT_EQ(dec.agenda.size(), 2u);
  EXPECT_EQ(dec.scores, (std::vector<double>{3, 3}));
  EXPECT_EQ(dec.undecided, 1u);
  ASSERT_TRUE(dec.action.has_value());
  EXPECT_EQ(dec.winner, 1u);
  EXPECT_GE((*dec.action)[0], 1.0);
  EXPECT_LE((*dec.action)[0], 2.0);
}

}  // namespace
