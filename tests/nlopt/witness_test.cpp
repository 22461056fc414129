// find_witness: never a false witness, thin sets found, NLopt's failure modes contained,
// bit-for-bit determinism.

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include <gtest/gtest.h>

#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/nlopt/witness.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::Box;
using intervote::BoxRestriction;
using intervote::Point;
using intervote::RestrictionPtr;
using intervote::Rng;
using intervote::nlopt::Enclosure;
using intervote::nlopt::find_witness;
using intervote::nlopt::LocalAlgorithm;
using intervote::nlopt::PredicateRestriction;
using intervote::nlopt::WitnessOptions;
using intervote::nlopt::WitnessReport;
using Mode = PredicateRestriction::Mode;
using nltest::box;

RestrictionPtr where(const std::shared_ptr<const intervote::Domain>& d, const char* text,
                     Mode mode = Mode::keep) {
  return PredicateRestriction::from_expression(d, text, mode);
}

void expect_admitted(const std::vector<RestrictionPtr>& rs, const Box& b, const Point& x,
                     const intervote::Domain& d) {
  EXPECT_TRUE(intervote::contains(d, b, x));
  for (const RestrictionPtr& r : rs)
    EXPECT_TRUE(r->admits(x));
}

TEST(Witness, FoundAtTheCentreWhenItIsFeasible) {
  const auto d = nltest::speed_heading();
  const std::vector<RestrictionPtr> rs{where(d, "speed * tan(heading * _pi / 180) < 10")};
  Rng rng(1);
  WitnessReport report;
  const Box b = box({{0, 20}, {0, 360}});
  const auto w = find_witness(*d, b, rs, rng, {}, &report);
  ASSERT_TRUE(w);
  expect_admitted(rs, b, *w, *d);
  EXPECT_EQ(report.evaluations, 1);
}

TEST(Witness, ThinFeasibleSets) {
  const auto d = nltest::xy(0, 1);
  const Box b = box({{0, 1}, {0, 1}});
  const std::vector<std::vector<RestrictionPtr>> cases{
      {where(d, "abs(x + y - 1.3) < 1e-5"), where(d, "x > 0.6")},
      {where(d, "abs(x^2 + y^2 - 0.5) <= 1e-6")},
      {where(d, "(x - 0.9)^2 + (y - 0.1)^2 < 1e-6")},
      {std::make_shared<BoxRestriction>(d, box({{0.8, 0.9}, {0, 1}}), BoxRestriction::Mode::keep),
       where(d, "x + y > 1.75"), where(d, "y < 0.86")},
  };
  for (LocalAlgorithm a : {LocalAlgorithm::subplex, LocalAlgorithm::cobyla, LocalAlgorithm::bobyqa,
                           LocalAlgorithm::nelder_mead}) {
    for (const auto& rs : cases) {
      Rng rng(7);
      WitnessOptions o;
      o.algorithm = a;
      WitnessReport report;
      const auto w = find_witness(*d, b, rs, rng, o, &report);
      ASSERT_TRUE(w) << "algorithm " << static_cast<int>(a) << ", " << report.evaluations
                     << " evaluations";
      expect_admitted(rs, b, *w, *d);
      EXPECT_LE(report.evaluations, o.max_evaluations);
    }
  }
}

TEST(Witness, InfeasibleGivesNoWitness) {
  const auto d = nltest::xy(0, 1);
  const Box b = box({{0, 1}, {0, 1}});
  const std::vector<std::vector<RestrictionPtr>> cases{
      {where(d, "x > 2")},
      {where(d, "x^2 + y^2 < -1")},
      {where(d, "x < 0.4"), where(d, "x > 0.6")},
      {where(d, "x < 0.5", Mode::forbid), where(d, "x < 0.4999999")},
      // Flat (constant) violation everywhere: NLopt "converges" at once; we must not believe it.
      {PredicateRestriction::from_callable(
          d, [](auto x) { return 0 * x[0] + 1; }, Mode::keep)},
  };
  for (const auto& rs : cases) {
    Rng rng(3);
    WitnessReport report;
    WitnessOptions o;
    o.max_evaluations = 600;
    EXPECT_FALSE(find_witness(*d, b, rs, rng, o, &report));
    EXPECT_LE(report.evaluations, 600);
    EXPECT_GE(report.starts, 1);
  }
}

TEST(Witness, NaNPredicateGivesNoWitness) {
  const auto d = nltest::xy(0, 1);
  const Box b = box({{0, 1}, {0, 1}});
  const std::vector<RestrictionPtr> rs{where(d, "sqrt(x - 2) < 1")};
  Rng rng(4);
  EXPECT_FALSE(find_witness(*d, b, rs, rng));
  // Undefined on part of the box only: the defined part has witnesses.
  const std::vector<RestrictionPtr> part{where(d, "sqrt(x - 0.7) < 0.1")};
  const auto w = find_witness(*d, b, part, rng);
  ASSERT_TRUE(w);
  EXPECT_GE((*w)[0], 0.7);
  EXPECT_LE((*w)[0], 0.71 + 1e-12);
}

TEST(Witness, ThrowingCallableIsContained) {
  const auto d = nltest::xy(0, 1);
  const Box b = box({{0, 1}, {0, 1}});
  // Throws everywhere.
  const auto all = PredicateRestriction::from_functions(
      d, [](std::span<const double>) -> double { throw std::runtime_error("no"); },
      [](std::span<const Enclosure>) -> Enclosure { throw std::runtime_error("no"); }, Mode::keep);
  Rng rng(5);
  const std::vector<RestrictionPtr> rs{all};
  EXPECT_FALSE(find_witness(*d, b, rs, rng));
  EXPECT_GT(all->failures(), 0u);
  // Throws on part of the box: the rest is searched.
  auto g = [](auto x) {
    if constexpr (std::is_same_v<std::decay_t<decltype(x[0])>, double>) {
      if (x[0] > 0.5) throw std::runtime_error("right half");
    }
    return x[0] + x[1] - 0.2;
  };
  const std::vector<RestrictionPtr> half{PredicateRestriction::from_callable(d, g, Mode::keep)};
  const auto w = find_witness(*d, b, half, rng);
  ASSERT_TRUE(w);
  EXPECT_LE((*w)[0] + (*w)[1], 0.2);
}

TEST(Witness, SameSeedSameWitnessBitForBit) {
  const auto d = nltest::xy(0, 1);
  const Box b = box({{0, 1}, {0, 1}});
  // The centre is infeasible, so random starts and NLopt both matter.
  const std::vector<RestrictionPtr> rs{where(d, "abs(x^2 + y^2 - 0.5) <= 1e-5"),
                                       where(d, "x < 0.3")};
  for (std::uint64_t seed : {1u, 2u, 99u}) {
    Rng a(seed), c(seed);
    const auto w1 = find_witness(*d, b, rs, a);
    const auto w2 = find_witness(*d, b, rs, c);
    ASSERT_TRUE(w1);
    ASSERT_TRUE(w2);
    for (std::size_t i = 0; i < 2; ++i)  // bit for bit
      EXPECT_EQ(std::bit_cast<std::uint64_t>((*w1)[i]), std::bit_cast<std::uint64_t>((*w2)[i]));
    EXPECT_EQ(a.next(), c.next());  // the generators advanced alike
  }
}

TEST(Witness, ConcurrentSearchesGiveTheSameWitnesses) {
  const auto d = nltest::xy(0, 1);
  const Box b = box({{0, 1}, {0, 1}});
  const std::vector<RestrictionPtr> rs{where(d, "abs(x^2 + y^2 - 0.5) <= 1e-5"),
                                       where(d, "x < 0.3")};
  std::vector<std::optional<Point>> reference;
  for (std::uint64_t seed = 0; seed < 16; ++seed) {
    Rng rng(seed);
    reference.push_back(find_witness(*d, b, rs, rng));
  }
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  threads.reserve(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::uint64_t seed = 0; seed < 16; ++seed) {
        Rng rng(seed);
        if (find_witness(*d, b, rs, rng) != reference[seed]) ++mismatches[t];
      }
    });
  for (std::thread& th : threads)
    th.join();
  for (int m : mismatches)
    EXPECT_EQ(m, 0);
}

TEST(Witness, ArcsThroughTheSeam) {
  const auto d = nltest::speed_heading();
  const Box b = box({{0, 20}, {350, 10}});
  // Within the arc only headings in [355, 360) satisfy it.
  const std::vector<RestrictionPtr> rs{where(d, "heading > 355")};
  Rng rng(6);
  const auto w = find_witness(*d, b, rs, rng);
  ASSERT_TRUE(w);
  EXPECT_GE((*w)[1], 355);
  EXPECT_LT((*w)[1], 360);
}

TEST(Witness, DegenerateAndTinyBudgets) {
  const auto d = nltest::xy(0, 1);
  const std::vector<RestrictionPtr> rs{where(d, "x + y < 0.5")};
  Rng rng(8);
  EXPECT_TRUE(find_witness(*d, box({{0.1, 0.1}, {0.2, 0.2}}), rs, rng));
  EXPECT_FALSE(find_witness(*d, box({{0.4, 0.4}, {0.2, 0.2}}), rs, rng));
  WitnessOptions o;
  o.max_evaluations = 1;
  o.starts = 1;
  WitnessReport report;
  const std::vector<RestrictionPtr> corner{where(d, "x + y < 0.01")};
  EXPECT_FALSE(find_witness(*d, box({{0, 1}, {0, 1}}), corner, rng, o, &report));
  EXPECT_EQ(report.evaluations, 1);
  // A malformed box is no witness, not an exception.
  EXPECT_FALSE(find_witness(*d, box({{1, 0}, {0, 1}}), rs, rng));
}

}  // namespace
