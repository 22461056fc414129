// Cost figures (printed, not asserted beyond sanity): compiling a predicate, evaluating it at a
// point, classifying a box, finding a witness, polygonising.

#include <chrono>
#include <cstdio>

#include <gtest/gtest.h>

#include "intervote/nlopt/hull.hpp"
#include "intervote/nlopt/polygonise.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/nlopt/witness.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::Box;
using intervote::Point;
using intervote::RestrictionPtr;
using intervote::nlopt::PredicateRestriction;
using Mode = PredicateRestriction::Mode;
using Clock = std::chrono::steady_clock;

template <class F>
double microseconds_per_call(int n, F f) {
  const auto t0 = Clock::now();
  for (int k = 0; k < n; ++k)
    f(k);
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
}

TEST(Figures, Costs) {
  const auto d = nltest::speed_heading();
  const char* text = "speed * tan(heading * _pi / 180) < 10";
  const double compile = microseconds_per_call(
      200, [&](int) { (void)PredicateRestriction::from_expression(d, text, Mode::keep); });
  const auto r = PredicateRestriction::from_expression(d, text, Mode::keep);
  intervote::Rng rng(1);
  std::vector<Box> boxes;
  std::vector<Point> points;
  for (int k = 0; k < 4096; ++k) {
    boxes.push_back(nltest::random_box(*d, rng));
    points.push_back(nltest::sample(*d, boxes.back(), rng, 9));
  }
  long inside = 0;
  const double classify = microseconds_per_call(200000, [&](int k) {
    inside += r->classify(boxes[static_cast<std::size_t>(k) & 4095]) == intervote::Verdict::inside;
  });
  long admitted = 0;
  const double admits = microseconds_per_call(
      1000000, [&](int k) { admitted += r->admits(points[static_cast<std::size_t>(k) & 4095]); });
  const auto xy = nltest::xy(0, 1);
  const std::vector<RestrictionPtr> thin{
      PredicateRestriction::from_expression(xy, "abs(x^2 + y^2 - 0.5) <= 1e-5", Mode::keep),
      PredicateRestriction::from_expression(xy, "x < 0.3", Mode::keep)};
  intervote::nlopt::WitnessReport report;
  long found = 0, evaluations = 0;
  const double witness = microseconds_per_call(200, [&](int k) {
    intervote::Rng seeded(static_cast<std::uint64_t>(k));
    found += intervote::nlopt::find_witness(*xy, nltest::box({{0, 1}, {0, 1}}), thin, seeded, {},
                                            &report)
                 .has_value();
    evaluations += report.evaluations;
  });
  std::size_t vertices = 0;
  const double polygonise = microseconds_per_call(5, [&](int) {
    vertices = intervote::nlopt::polygonise(*r, 0, 1, nltest::box({{0, 20}, {0, 360}}), 1.0 / 128)
                   .front()
                   .outer.size();
  });
  // A paving's outer hull of one piece of s*tan(h) < 10 over speed [10, 20] (tolerance 1/64):
  // the true hull is [10, 20] x [90, 225].
  const std::vector<RestrictionPtr> one{r};
  intervote::nlopt::TightHull tight;
  const double hull = microseconds_per_call(20, [&](int k) {
    intervote::Rng seeded(static_cast<std::uint64_t>(k));
    tight =
        intervote::nlopt::tighten_hull(*d, nltest::box({{10, 20}, {84.375, 230.625}}), one, seeded);
  });
  ASSERT_TRUE(tight.inner);
  EXPECT_LE(tight.outer[1].lo, 90);
  EXPECT_GE(tight.outer[1].hi, 225);
  std::printf(
      "tighten_hull of [10, 20] x [84.375, 230.625]: %.0f us, outer heading [%.6f, %.6f], "
      "inner [%.6f, %.6f]\n",
      hull, tight.outer[1].lo, tight.outer[1].hi, tight.inner->operator[](1).lo,
      tight.inner->operator[](1).hi);
  std::printf(
      "compile %.1f us; admits %.3f us; classify %.3f us (%ld inside of 200000);\n"
      "witness on a thin annulus sector %.1f us (%ld of 200 found, %.1f evaluations each);\n"
      "polygonise s*tan(h)<10 at 1/128: %.0f us (%zu outer vertices)\n",
      compile, admits, classify, inside, witness, found, static_cast<double>(evaluations) / 200,
      polygonise, vertices);
  RecordProperty("classify_us", std::to_string(classify));
  RecordProperty("witness_us", std::to_string(witness));
  EXPECT_GT(admitted, 0);
  EXPECT_EQ(found, 200);
}

}  // namespace
