// The growth sweep (src/experiment/growth.cpp) on cases whose counts follow from the box
// algebra by hand (docs/design.md §3.1–3.3): closure of the set difference, peeling in component
// order, boxes that share a point are one piece.
#include <gtest/gtest.h>

#include <sstream>

#include "intervote/error.hpp"
#include "intervote/experiment/growth.hpp"

using namespace intervote;
using namespace intervote::experiment;

namespace {

GrowthRow one(GrowthShape shape, GrowthPlacement placement, std::size_t n, SplitPolicy policy,
              std::size_t k, std::size_t cap = 4096) {
  GrowthOptions o;
  o.agenda_cap = cap;
  const auto series = growth_restrictions(growth_domain(n), shape, placement, 0, k, o);
  return run_growth_case({shape, placement, n, policy, k, 0}, series, o);
}

GrowthRow adversarial(GrowthShape shape, std::size_t n, SplitPolicy policy, std::size_t k,
                      std::size_t cap = 4096) {
  return one(shape, GrowthPlacement::adversarial, n, policy, k, cap);
}

// The CSV without its time and memory columns (the 11th and 12th).
std::string without_measurements(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');)
      fields.push_back(f);
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (i != 10 && i != 11) out += fields[i] + ",";
    out += '\n';
  }
  return out;
}

std::string csv_of(const GrowthOptions& o) {
  std::ostringstream out;
  write_growth_csv(out, run_growth(o));
  return out.str();
}

}  // namespace

// k nested slabs on one component: each lies strictly inside a gap, so [0, 1] falls into k + 1
// disjoint intervals, each a box and a piece of its own.
TEST(growth, NestedIntervalsOnOneComponentGiveKPlusOnePieces) {
  for (std::size_t k : {1u, 2u, 3u, 7u, 8u, 20u}) {
    const GrowthRow pieces = adversarial(GrowthShape::interval, 1, SplitPolicy::pieces, k);
    ASSERT_EQ(pieces.status, GrowthStatus::ok) << pieces.note;
    EXPECT_EQ(pieces.entries, k + 1) << k;
    EXPECT_EQ(pieces.cells, k + 1) << k;
    const GrowthRow boxes = adversarial(GrowthShape::interval, 1, SplitPolicy::boxes, k);
    EXPECT_EQ(boxes.entries, k + 1) << k;
    const GrowthRow whole = adversarial(GrowthShape::interval, 1, SplitPolicy::whole, k);
    EXPECT_EQ(whole.entries, 1u) << k;
    EXPECT_EQ(whole.cells, k + 1) << k;  // one entry, still k + 1 boxes to hold
    const GrowthRow best = adversarial(GrowthShape::interval, 1, SplitPolicy::best_piece, k);
    EXPECT_EQ(best.entries, 1u) << k;
    EXPECT_EQ(best.cells, 1u) << k;
  }
}

// Slabs round-robin over n components: a slab on a component not cut yet splits every box in
// two (2^k for k <= n); after that component c with k_c slabs has k_c + 1 intervals and the
// region is their grid, prod_c (k_c + 1) boxes, each a piece.
TEST(growth, NestedIntervalsOverSeveralComponentsGiveTheirGrid) {
  struct Expect {
    std::size_t n, k, pieces;
  };
  for (const Expect& e :
       {Expect{2, 1, 2}, Expect{2, 2, 4}, Expect{3, 3, 8}, Expect{6, 6, 64},
        Expect{2, 3, std::size_t{3} * 2}, Expect{2, 5, std::size_t{4} * 3},
        Expect{3, 7, std::size_t{4} * 3 * 3}, Expect{4, 9, std::size_t{4} * 3 * 3 * 3}}) {
    const GrowthRow r = adversarial(GrowthShape::interval, e.n, SplitPolicy::pieces, e.k);
    ASSERT_EQ(r.status, GrowthStatus::ok) << r.note;
    EXPECT_EQ(r.entries, e.pieces) << e.n << " " << e.k;
    EXPECT_EQ(r.cells, e.pieces) << e.n << " " << e.k;
    const GrowthRow w = adversarial(GrowthShape::interval, e.n, SplitPolicy::whole, e.k);
    EXPECT_EQ(w.entries, 1u);
    EXPECT_EQ(w.cells, e.pieces);
  }
}

// Box holes: each hole is strictly inside one full box (its x1 slab lies in a gap of the
// earlier holes' slabs) and peels it into 2n boxes: 1 + k (2n - 1) boxes, one piece for n >= 2
// (the boxes beside a hole join the two sides). For n = 1 a hole is a slab: k + 1 pieces.
TEST(growth, NestedBoxHolesAddTwoNMinusOneBoxesAndNoPiece) {
  for (std::size_t n : {1u, 2u, 3u, 5u})
    for (std::size_t k : {1u, 2u, 6u, 16u}) {
      const GrowthRow boxes = adversarial(GrowthShape::box, n, SplitPolicy::boxes, k);
      ASSERT_EQ(boxes.status, GrowthStatus::ok) << boxes.note;
      EXPECT_EQ(boxes.entries, 1 + k * (2 * n - 1)) << n << " " << k;
      const GrowthRow pieces = adversarial(GrowthShape::box, n, SplitPolicy::pieces, k);
      EXPECT_EQ(pieces.entries, n == 1 ? k + 1 : 1u) << n << " " << k;
      EXPECT_EQ(pieces.cells, 1 + k * (2 * n - 1)) << n << " " << k;
    }
}

// The cap counts the cells held after each restriction: 8 slabs over two components leave
// 5 x 5 = 25 boxes, so a cap of 25 passes and 24 is hit — reported, not thrown.
TEST(growth, TheCapIsReportedNotThrown) {
  const GrowthRow at = adversarial(GrowthShape::interval, 2, SplitPolicy::pieces, 8, 25);
  EXPECT_EQ(at.status, GrowthStatus::ok) << at.note;
  EXPECT_EQ(at.entries, 25u);
  for (SplitPolicy p : {SplitPolicy::pieces, SplitPolicy::whole, SplitPolicy::best_piece}) {
    const GrowthRow past = adversarial(GrowthShape::interval, 2, p, 8, 24);
    EXPECT_EQ(past.status, GrowthStatus::cap);
    EXPECT_NE(past.note.find("agenda cap of 24 exceeded"), std::string::npos) << past.note;
    EXPECT_EQ(past.entries, 0u);
  }

  // Through the sweep: the case past the cap is a row and the sweep goes on.
  GrowthOptions o;
  o.shapes = {GrowthShape::interval};
  o.placements = {GrowthPlacement::adversarial};
  o.components = {2};
  o.policies = {SplitPolicy::pieces};
  o.restrictions = {4, 8, 2};
  o.agenda_cap = 24;
  const auto rows = run_growth(o);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].status, GrowthStatus::ok);
  EXPECT_EQ(rows[0].entries, 9u);
  EXPECT_EQ(rows[1].status, GrowthStatus::cap);
  EXPECT_EQ(rows[2].entries, 4u);
  const std::string summary = format_growth_summary(rows);
  EXPECT_NE(summary.find("| interval | adversarial | 2 | pieces | 4 | 9 | cap | 4 |"),
            std::string::npos)
      << summary;
}

TEST(growth, SameSeedSameCsvOtherSeedOtherSets) {
  GrowthOptions o;
  o.shapes = {GrowthShape::interval, GrowthShape::box};
  o.components = {1, 3};
  o.restrictions = {1, 5, 40};
  o.repeats = 2;
  o.seed = 7;
  int calls = 0;
  o.heap.mark = [&] { ++calls; };
  o.heap.peak = [] { return std::size_t{1234}; };
  const std::string a = csv_of(o);
  EXPECT_EQ(calls, 2 * 2 * 2 * 4 * 3 * 2);  // shapes, placements, n, policies, k, repeats
  EXPECT_NE(a.find(",1234,"), std::string::npos);
  const std::string b = csv_of(o);
  EXPECT_EQ(without_measurements(a), without_measurements(b));
  o.seed = 8;
  const std::string c = csv_of(o);
  EXPECT_NE(without_measurements(a), without_measurements(c));
  // Adversarial rows draw nothing: the same under any seed.
  auto adversarial_rows = [](const std::string& csv) {
    std::istringstream in(without_measurements(csv));
    std::string out;
    for (std::string line; std::getline(in, line);)
      if (line.find(",adversarial,") != std::string::npos) out += line + '\n';
    return out;
  };
  EXPECT_FALSE(adversarial_rows(a).empty());
  EXPECT_EQ(adversarial_rows(a), adversarial_rows(c));
}

// Random slabs against an independent count: the pieces are the runs of grid points that every
// restriction admits (Restriction::admits, not the box algebra).
TEST(growth, RandomIntervalsOnOneComponentMatchAnIndependentCount) {
  GrowthOptions o;
  o.seed = 3;
  for (std::size_t repeat = 0; repeat < 4; ++repeat) {
    const auto domain = growth_domain(1);
    const auto series =
        growth_restrictions(domain, GrowthShape::interval, GrowthPlacement::random, repeat, 30, o);
    const GrowthRow r = run_growth_case(
        {GrowthShape::interval, GrowthPlacement::random, 1, SplitPolicy::pieces, 30, repeat},
        series, o);
    // The kept set, probed on a grid of 2^16 steps: a gap or a part narrower than a step would
    // be missed (none is, for these seeds: the counts agree).
    std::size_t parts = 0;
    bool inside = false;
    const int steps = 1 << 16;
    for (int i = 0; i <= steps; ++i) {
      const Point x{static_cast<double>(i) / steps};
      bool kept = true;
      for (const auto& restriction : series)
        kept = kept && restriction->admits(x);
      if (kept && !inside) ++parts;
      inside = kept;
    }
    ASSERT_EQ(r.status, GrowthStatus::ok);
    EXPECT_EQ(r.entries, parts) << repeat;
  }
}

TEST(growth, ShapesWithoutTheirSolverAreSkipped) {
  GrowthOptions o;
  o.components = {1, 2};
  o.restrictions = o.solver_restrictions = {2};
  o.policies = {SplitPolicy::pieces};
  o.placements = {GrowthPlacement::adversarial};
  const auto rows = run_growth(o);
  ASSERT_EQ(rows.size(), 5u * 2);
  for (const GrowthRow& r : rows) {
    if (r.c.shape == GrowthShape::linear) {
      EXPECT_EQ(r.status, GrowthStatus::skipped);
      EXPECT_NE(r.note.find("intervote::linear"), std::string::npos) << r.note;
    } else if (r.c.shape == GrowthShape::polygon) {
      EXPECT_EQ(r.status, GrowthStatus::skipped);
      EXPECT_NE(r.note.find("intervote::cgal"), std::string::npos) << r.note;
    } else if (r.c.shape == GrowthShape::nonlinear) {
      EXPECT_EQ(r.status, GrowthStatus::skipped);
      EXPECT_NE(r.note.find("intervote::nlopt"), std::string::npos) << r.note;
    } else {
      EXPECT_EQ(r.status, GrowthStatus::ok);
    }
  }
  EXPECT_THROW(
      growth_restrictions(growth_domain(2), GrowthShape::polygon, GrowthPlacement::random, 0, 1, o),
      InputError);
  const std::string summary = format_growth_summary(rows);
  EXPECT_NE(summary.find("skipped: needs intervote::cgal"), std::string::npos) << summary;
}

TEST(growth, BadOptionsNameTheOption) {
  auto field_of = [](const GrowthOptions& o) {
    try {
      run_growth(o);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  GrowthOptions o;
  o.restrictions = {0};
  EXPECT_EQ(field_of(o), "restrictions");
  o.restrictions = {};
  EXPECT_EQ(field_of(o), "restrictions");
  o = {};
  o.components = {17};
  EXPECT_EQ(field_of(o), "components");
  o = {};
  o.repeats = 0;
  EXPECT_EQ(field_of(o), "repeats");
  o = {};
  o.agenda_cap = 0;
  EXPECT_EQ(field_of(o), "agenda-cap");
  o = {};
  o.policies = {};
  EXPECT_EQ(field_of(o), "policies");
  EXPECT_THROW(parse_growth_shape("hexagon", "shapes"), InputError);
  EXPECT_THROW(parse_growth_placement("nested", "placements"), InputError);
  EXPECT_EQ(parse_growth_shape("nonlinear", "shapes"), GrowthShape::nonlinear);
  EXPECT_EQ(parse_growth_shape("linear", "shapes"), GrowthShape::linear);
}
