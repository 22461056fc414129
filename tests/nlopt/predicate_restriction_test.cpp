// PredicateRestriction: certified classification (never contradicted by sampled points),
// the paper's s * tan(h) < 10 on hand-checked boxes, callables, NaN, exceptions, threads.

#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/region/box_region.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::Box;
using intervote::Interval;
using intervote::Point;
using intervote::Verdict;
using intervote::nlopt::Enclosure;
using intervote::nlopt::PredicateRestriction;
using Mode = PredicateRestriction::Mode;
using nltest::box;

const char* const kTan = "speed * tan(heading * _pi / 180) < 10";

TEST(PredicateRestriction, SpeedTimesTanHandCheckedBoxes) {
  const auto d = nltest::speed_heading();
  const auto r = PredicateRestriction::from_expression(d, kTan, Mode::keep);
  EXPECT_EQ(r->kind(), "nonlinear");
  // 5 * tan(20 deg) = 1.82 < 10 everywhere.
  EXPECT_EQ(r->classify(box({{0, 5}, {10, 20}})), Verdict::inside);
  // 15 * tan(40 deg) = 12.6 > 10 everywhere.
  EXPECT_EQ(r->classify(box({{15, 20}, {40, 50}})), Verdict::outside);
  // The whole domain: tan is [-inf, inf].
  EXPECT_EQ(r->classify(box({{0, 20}, {0, 360}})), Verdict::boundary);
  // Speed 0 satisfies it, 5 * tan(85 deg) = 57 does not.
  EXPECT_EQ(r->classify(box({{0, 5}, {85, 89}})), Verdict::boundary);
  // Past the pole tan is negative: inside.
  EXPECT_EQ(r->classify(box({{1, 2}, {91, 179}})), Verdict::inside);
  EXPECT_EQ(r->classify(box({{1, 2}, {89, 91}})), Verdict::boundary);
  EXPECT_EQ(r->classify(box({{1, 2}, {260, 280}})), Verdict::boundary);
  // Through the seam: |tan| <= tan(10 deg) = 0.18.
  EXPECT_EQ(r->classify(box({{0, 1}, {350, 10}})), Verdict::inside);
  // 20 * tan(10 deg) = 3.5.
  EXPECT_EQ(r->classify(box({{0, 20}, {180, 190}})), Verdict::inside);
  // Forbidding the same set flips the decided verdicts.
  const auto f = PredicateRestriction::from_expression(d, kTan, Mode::forbid);
  EXPECT_EQ(f->classify(box({{0, 5}, {10, 20}})), Verdict::outside);
  EXPECT_EQ(f->classify(box({{15, 20}, {40, 50}})), Verdict::inside);
  EXPECT_EQ(f->classify(box({{0, 5}, {85, 89}})), Verdict::boundary);
}

// Exact arithmetic stays exact: a predicate that is a box is proved inside on that box.
TEST(PredicateRestriction, BoxLikePredicatesAreExact) {
  const auto d = nltest::speed_heading();
  const auto a = PredicateRestriction::from_expression(d, "speed <= 10", Mode::keep);
  EXPECT_EQ(a->classify(box({{0, 10}, {0, 360}})), Verdict::inside);
  EXPECT_EQ(a->classify(box({{10, 20}, {0, 360}})), Verdict::boundary);
  const auto b = PredicateRestriction::from_expression(
      d, "speed >= 2 && speed <= 5 && heading >= 30 && heading <= 60", Mode::keep);
  EXPECT_EQ(b->classify(box({{2, 5}, {30, 60}})), Verdict::inside);
  EXPECT_EQ(b->classify(box({{5, 6}, {30, 60}})), Verdict::boundary);
  EXPECT_EQ(b->classify(box({{5.5, 6}, {30, 60}})), Verdict::outside);
  const auto f = PredicateRestriction::from_expression(d, "speed < 2 || speed > 5", Mode::forbid);
  EXPECT_EQ(f->classify(box({{2, 5}, {0, 360}})), Verdict::inside);
  const auto c = PredicateRestriction::from_expression(d, "speed + heading / 4 <= 15", Mode::keep);
  EXPECT_EQ(c->classify(box({{0, 5}, {0, 40}})), Verdict::inside);
}

TEST(PredicateRestriction, AdmitsPoints) {
  const auto d = nltest::speed_heading();
  const auto r = PredicateRestriction::from_expression(d, kTan, Mode::keep);
  EXPECT_TRUE(r->admits(Point{5, 30}));
  EXPECT_FALSE(r->admits(Point{20, 45}));
  EXPECT_TRUE(r->admits(Point{10, 44.9}));
  EXPECT_FALSE(r->admits(Point{10, 45.1}));
  EXPECT_TRUE(r->admits(Point{20, 360}));  // heading 0
  const auto f = PredicateRestriction::from_expression(d, kTan, Mode::forbid);
  EXPECT_FALSE(f->admits(Point{5, 30}));
  EXPECT_TRUE(f->admits(Point{20, 45}));
  // Closure: the boundary s = 10 belongs to both closed sets.
  const auto k = PredicateRestriction::from_expression(d, "speed < 10", Mode::keep);
  const auto g = PredicateRestriction::from_expression(d, "speed < 10", Mode::forbid);
  EXPECT_TRUE(k->admits(Point{10, 0}));
  EXPECT_TRUE(g->admits(Point{10, 0}));
  EXPECT_FALSE(k->admits(Point{10, 0, 3}));  // wrong size: not a point of the domain
}

// Inside and outside verdicts are never contradicted by a sampled point, in either mode.
TEST(PredicateRestriction, VerdictsAreNeverContradicted) {
  const auto d = nltest::xyz();
  const char* const predicates[] = {
      "x*x + 2*x - 3*(y^2) >= -1 && (1/y <= 2 || x > 0)",
      "x*tan(y) < 1",
      "sqrt(x) + ln(y) < 1",
      "(x-y)*(x+y) <= z^0.5 || -x > 2",
      "sin(x)*cos(y) + exp(-z) < 0.5 && abs(x-z) <= 3",
      "min(x, y, z) > -1 && max(x, 2*y) < 4",
      "x^2 + y^2 + z^2 < 4 && x^-1 > 0.1",
      "atan2(y, x) > 1 || acos(z/5) < 0.5",
      "x < 0 || sqrt(x) < 1",
  };
  intervote::Rng rng(5);
  long decided = 0;
  for (const char* text : predicates) {
    for (Mode mode : {Mode::keep, Mode::forbid}) {
      const auto r = PredicateRestriction::from_expression(d, text, mode);
      for (int k = 0; k < 1500; ++k) {
        const Box b = nltest::random_box(*d, rng);
        const Verdict v = r->classify(b);
        if (v == Verdict::boundary) continue;
        ++decided;
        for (int s = 0; s < 16; ++s) {
          const Point x = nltest::sample(*d, b, rng, s);
          ASSERT_EQ(r->admits(x), v == Verdict::inside)
              << text << (mode == Mode::keep ? " keep" : " forbid") << " at " << x[0] << ", "
              << x[1] << ", " << x[2] << " g=" << r->g(x);
        }
      }
    }
  }
  EXPECT_GT(decided, 5000);
}

TEST(PredicateRestriction, SeamAndNonPeriodicFormulas) {
  const auto d = nltest::speed_heading();
  const auto r = PredicateRestriction::from_expression(d, "heading < 180", Mode::keep);
  EXPECT_EQ(r->classify(box({{0, 1}, {10, 20}})), Verdict::inside);
  EXPECT_EQ(r->classify(box({{0, 1}, {200, 300}})), Verdict::outside);
  EXPECT_EQ(r->classify(box({{0, 1}, {350, 10}})), Verdict::boundary);
  // [300, 360] holds heading 0 (= 360), which is admitted.
  EXPECT_EQ(r->classify(box({{0, 1}, {300, 360}})), Verdict::boundary);
  EXPECT_TRUE(r->admits(Point{0, 360}));
  const auto c =
      PredicateRestriction::from_expression(d, "cos(heading * _pi / 180) > 0.4", Mode::keep);
  EXPECT_EQ(c->classify(box({{0, 1}, {300, 360}})), Verdict::inside);
  EXPECT_EQ(c->classify(box({{0, 1}, {340, 20}})), Verdict::inside);
}

// The same set from a C++20 generic lambda, instantiated with double and with Enclosure.
TEST(PredicateRestriction, GenericCallable) {
  const auto d = nltest::speed_heading();
  auto g = [](auto x) {
    using std::tan;
    return x[0] * tan(x[1] * (std::numbers::pi / 180)) - 10;
  };
  const auto r = PredicateRestriction::from_callable(d, g, Mode::keep, "s*tan(h)-10");
  EXPECT_EQ(r->description(), "s*tan(h)-10");
  EXPECT_EQ(r->classify(box({{0, 5}, {10, 20}})), Verdict::inside);
  EXPECT_EQ(r->classify(box({{15, 20}, {40, 50}})), Verdict::outside);
  EXPECT_EQ(r->classify(box({{0, 20}, {0, 360}})), Verdict::boundary);
  EXPECT_TRUE(r->admits(Point{5, 30}));
  EXPECT_FALSE(r->admits(Point{20, 45}));
  // Sound on random boxes too.
  intervote::Rng rng(8);
  for (int k = 0; k < 2000; ++k) {
    const Box b = nltest::random_box(*d, rng);
    const Verdict v = r->classify(b);
    if (v == Verdict::boundary) continue;
    for (int s = 0; s < 8; ++s) {
      const Point x = nltest::sample(*d, b, rng, s);
      ASSERT_EQ(r->admits(x), v == Verdict::inside);
    }
  }
}

TEST(PredicateRestriction, NaNIsNeverAdmitted) {
  const auto d = nltest::speed_heading();
  // Undefined on the whole domain.
  const auto r = PredicateRestriction::from_expression(d, "sqrt(speed - 100) < 1", Mode::keep);
  const auto f = PredicateRestriction::from_expression(d, "sqrt(speed - 100) < 1", Mode::forbid);
  EXPECT_FALSE(r->admits(Point{5, 30}));
  EXPECT_FALSE(f->admits(Point{5, 30}));
  EXPECT_EQ(r->classify(box({{0, 20}, {0, 360}})), Verdict::outside);
  EXPECT_EQ(f->classify(box({{0, 20}, {0, 360}})), Verdict::outside);
  // A callable that returns NaN.
  auto nan = [](auto x) { return x[0] * std::numeric_limits<double>::quiet_NaN(); };
  const auto c = PredicateRestriction::from_callable(d, nan, Mode::keep);
  EXPECT_FALSE(c->admits(Point{5, 30}));
  EXPECT_NE(c->classify(box({{0, 20}, {0, 360}})), Verdict::inside);
}

TEST(PredicateRestriction, ThrowingCallableIsUndefinedNotACrash) {
  const auto d = nltest::speed_heading();
  const auto r = PredicateRestriction::from_functions(
      d, [](std::span<const double>) -> double { throw std::runtime_error("point"); },
      [](std::span<const Enclosure>) -> Enclosure { throw std::logic_error("box"); }, Mode::keep,
      "thrower");
  EXPECT_FALSE(r->admits(Point{5, 30}));
  EXPECT_EQ(r->classify(box({{0, 20}, {0, 360}})), Verdict::boundary);
  EXPECT_EQ(r->failures(), 2u);
  const auto i = PredicateRestriction::from_functions(
      d, [](std::span<const double>) -> double { throw 42; },
      [](std::span<const Enclosure>) -> Enclosure { throw 42; }, Mode::forbid, "int thrower");
  EXPECT_FALSE(i->admits(Point{5, 30}));
  EXPECT_EQ(i->classify(box({{0, 20}, {0, 360}})), Verdict::boundary);
}

// apply() hands the restriction to the region's paving (Region::constrain in the core).
TEST(PredicateRestriction, ApplyGoesThroughThePaving) {
  const auto d = nltest::speed_heading();
  const auto r = PredicateRestriction::from_expression(d, kTan, Mode::keep);
  const Box b = box({{0, 20}, {0, 360}});
  const intervote::RegionPtr region = std::make_shared<intervote::BoxRegion>(d, b);
  const intervote::RegionPtr out = r->apply(region);
  ASSERT_TRUE(out);
  EXPECT_FALSE(out->empty());
  intervote::Rng rng(4);
  for (int k = 0; k < 500; ++k) {
    const Point x = nltest::sample(*d, b, rng, 99);
    EXPECT_EQ(out->contains(x), r->admits(x));
    if (r->admits(x)) {
      EXPECT_TRUE(intervote::contains(*d, out->hull(), x));
    }
  }
  // A box the predicate holds on entirely stays whole.
  const intervote::RegionPtr small =
      std::make_shared<intervote::BoxRegion>(d, box({{0, 5}, {10, 20}}));
  const intervote::RegionPtr kept = r->apply(small);
  EXPECT_EQ(kept->hull()[0], (Interval{0, 5}));
  EXPECT_EQ(kept->hull()[1], (Interval{10, 20}));
}

// The separator's two parts (separator.hpp): a box proved outside is all inner part, one proved
// admitted all outer part, in both modes (found by fuzz_contractor: the inner part of a box
// proved outside came back empty).
TEST(PredicateRestriction, SeparatorOfABoxProvedOutsideIsAllInner) {
  const auto d = nltest::speed_heading();
  intervote::BoxList outer, inner;
  const Box far = box({{5, 10}, {350, 10}});
  const Box near = box({{0, 2}, {350, 10}});
  for (const auto& r : {PredicateRestriction::from_expression(d, "speed < 3", Mode::keep),
                        PredicateRestriction::from_expression(d, "!(speed < 3)", Mode::forbid)}) {
    r->separate(far, outer, inner);
    EXPECT_TRUE(outer.empty()) << r->description();
    ASSERT_EQ(inner.size(), 1u) << r->description();
    EXPECT_EQ(inner.front(), far);
    r->separate(near, outer, inner);
    ASSERT_EQ(outer.size(), 1u) << r->description();
    EXPECT_EQ(outer.front(), near);
    EXPECT_TRUE(inner.empty()) << r->description();
  }
}

TEST(PredicateRestriction, OneRestrictionFromManyThreads) {
  const auto d = nltest::speed_heading();
  const auto r = PredicateRestriction::from_expression(d, kTan, Mode::keep);
  intervote::Rng rng(9);
  std::vector<Box> boxes;
  std::vector<Point> points;
  for (int k = 0; k < 4000; ++k) {
    boxes.push_back(nltest::random_box(*d, rng));
    points.push_back(nltest::sample(*d, boxes.back(), rng, 9));
  }
  std::vector<Verdict> reference;
  std::vector<bool> admitted;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    reference.push_back(r->classify(boxes[k]));
    admitted.push_back(r->admits(points[k]));
  }
  std::atomic<long> mismatches{0};
  std::vector<std::thread> threads;
  threads.reserve(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int rep = 0; rep < 5; ++rep)
        for (std::size_t k = 0; k < boxes.size(); ++k)
          if (r->classify(boxes[k]) != reference[k] || r->admits(points[k]) != admitted[k])
            ++mismatches;
    });
  for (std::thread& t : threads)
    t.join();
  EXPECT_EQ(mismatches.load(), 0);
}

}  // namespace
