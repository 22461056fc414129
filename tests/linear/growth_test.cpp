// intervote growth's linear shape with the linear solver: hand-counted adversarial pieces (tilted
// slabs that cross like a grid) and random simplices that run to the end.

#include <gtest/gtest.h>

#include <memory>

#include "intervote/experiment/growth.hpp"
#include "intervote/linear/linear_restriction.hpp"

namespace {

using namespace intervote;
using namespace intervote::experiment;

GrowthOptions with_linear() {
  GrowthOptions o;
  o.solvers.linear = [](const std::shared_ptr<const Domain>& d,
                        const std::vector<GrowthHalfSpace>& halves) {
    std::vector<linear::HalfSpace> hs;
    for (const GrowthHalfSpace& h : halves) {
      linear::HalfSpace x;
      for (std::size_t c = 0; c < h.a.size(); ++c)
        if (h.a[c] != 0) x.a.emplace_back((*d)[c].name, h.a[c]);
      x.le = h.le;
      hs.push_back(std::move(x));
    }
    return std::make_shared<linear::LinearRestriction>(d, hs, RestrictionMode::forbid);
  };
  return o;
}

TEST(LinearGrowth, AdversarialTiltedSlabsCrossLikeAGrid) {
  const GrowthOptions o = with_linear();
  // One tilted slab per component, each crossing the whole domain (within nested(0) =
  // [1/4, 3/4], sheared by 1/8): 2^n corner pieces; then the next slabs, each within its own
  // nested interval, make the interval shape's grid: (k_1 + 1) ... (k_n + 1) pieces.
  for (std::size_t n : {2, 3}) {
    const auto d = growth_domain(n);
    const auto series =
        growth_restrictions(d, GrowthShape::linear, GrowthPlacement::adversarial, 0, n, o);
    const GrowthRow r = run_growth_case(
        {GrowthShape::linear, GrowthPlacement::adversarial, n, SplitPolicy::pieces, n, 0}, series,
        o);
    ASSERT_EQ(r.status, GrowthStatus::ok) << r.note;
    EXPECT_EQ(r.entries, std::size_t{1} << n) << n;
    // One slab: two pieces.
    const GrowthRow one = run_growth_case(
        {GrowthShape::linear, GrowthPlacement::adversarial, n, SplitPolicy::pieces, 1, 0}, series,
        o);
    EXPECT_EQ(one.entries, 2u);
  }
  const auto d2 = growth_domain(2);
  const auto eight =
      growth_restrictions(d2, GrowthShape::linear, GrowthPlacement::adversarial, 0, 8, o);
  const GrowthRow r8 = run_growth_case(
      {GrowthShape::linear, GrowthPlacement::adversarial, 2, SplitPolicy::pieces, 8, 0}, eight, o);
  EXPECT_EQ(r8.entries, 25u);  // four slabs on each component: 5 x 5
}

TEST(LinearGrowth, RandomSimplicesRunToTheEnd) {
  GrowthOptions o = with_linear();
  o.shapes = {GrowthShape::linear};
  // Three components go through exact linear programs (slow under the sanitizers): fewer
  // restrictions there; `intervote growth --shapes linear` measures the rest.
  o.policies = {SplitPolicy::pieces};
  o.placements = {GrowthPlacement::random};
  for (const auto& [n, counts] :
       {std::pair<std::size_t, std::vector<std::size_t>>{2, {1, 4, 16}}, {3, {1, 4}}}) {
    o.components = {n};
    o.solver_restrictions = counts;
    const auto rows = run_growth(o);
    ASSERT_EQ(rows.size(), counts.size());
    for (const GrowthRow& r : rows) {
      ASSERT_EQ(r.status, GrowthStatus::ok) << r.note;
      EXPECT_GE(r.entries, 1u);
      EXPECT_GE(r.cells, r.entries);
    }
  }
}

}  // namespace
