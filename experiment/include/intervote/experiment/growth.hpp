#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/pipeline/options.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote::experiment {

// How the agenda grows as restrictions pile up. One behaviour proposes the whole domain
// (components x1 … xn, each linear [0, 1]) and forbids k sets; ActionSelector::decide runs the
// whole pipeline under a split policy and the agenda cap. A case records the agenda's size,
// the decision's time and its peak heap, or that the cap was hit (LimitError, caught).

// The forbidden sets. interval: one component (the paper's Table 1, the others unrestricted);
// box: every component; polygon: over x1 and x2, the other components unrestricted (needs
// intervote::cgal and two components); nonlinear: a predicate string (needs intervote::nlopt);
// linear: half-spaces coupling components (needs intervote::linear and two components).
enum class GrowthShape { interval, box, polygon, nonlinear, linear };
// random: seeded sizes and places. adversarial: nested sets, each strictly inside a gap the
// earlier ones left, so that each one splits what it can (growth.cpp states what each shape
// gives; the unit tests check the counts).
enum class GrowthPlacement { random, adversarial };

// A forbidden polygon over (x1, x2), vertices counter-clockwise.
using GrowthRing = std::vector<std::array<double, 2>>;
// A half-space sum_c a[c] x_c <= le over the components x1 … xn.
struct GrowthHalfSpace {
  std::vector<double> a;
  double le = 0;
};

// The restriction kinds the core does not have, supplied by a program that links the solvers.
// Empty: those shapes are skipped.
struct GrowthSolvers {
  // A forbidden polygon over x1 and x2 (intervote::cgal::PolygonRestriction).
  std::function<RestrictionPtr(const std::shared_ptr<const Domain>&, const GrowthRing&)> polygon;
  // A forbidden set {x : predicate} (intervote::nlopt::PredicateRestriction).
  std::function<RestrictionPtr(const std::shared_ptr<const Domain>&, const std::string&)> nonlinear;
  // A forbidden conjunction of half-spaces (intervote::linear::LinearRestriction).
  std::function<RestrictionPtr(const std::shared_ptr<const Domain>&,
                               const std::vector<GrowthHalfSpace>&)>
      linear;
};

// Peak heap of a case, from a program that counts its heap (the intervote program replaces
// operator new). Empty: no memory column.
struct HeapMeter {
  std::function<void()> mark;  // a case starts: the high-water mark restarts at the live bytes
  std::function<std::size_t()> peak;  // the highest live bytes since mark, less those at mark
};

struct GrowthOptions {
  // Restriction counts of the interval and box shapes, and of the polygon, nonlinear and linear
  // ones:
  // those cost 100 to 1000 times a box per restriction (docs/benchmarks.md), and a paving
  // refines every earlier cell under every restriction again, so k of them cost ~k^2.
  std::vector<std::size_t> restrictions{1, 2, 4, 8, 16, 32, 64, 128, 256};
  std::vector<std::size_t> solver_restrictions{1, 2, 4, 8, 16};
  std::vector<std::size_t> components{1, 2, 3};
  std::vector<GrowthShape> shapes{GrowthShape::interval, GrowthShape::box, GrowthShape::polygon,
                                  GrowthShape::nonlinear, GrowthShape::linear};
  std::vector<SplitPolicy> policies{SplitPolicy::boxes, SplitPolicy::pieces, SplitPolicy::whole,
                                    SplitPolicy::best_piece};
  std::vector<GrowthPlacement> placements{GrowthPlacement::random, GrowthPlacement::adversarial};
  std::uint64_t seed = 1;
  std::size_t repeats = 1;
  // Options::agenda_cap of every decision: most cells held while restricting, most entries.
  std::size_t agenda_cap = 4096;
  GrowthSolvers solvers;
  HeapMeter heap;
};

struct GrowthCase {
  GrowthShape shape = GrowthShape::interval;
  GrowthPlacement placement = GrowthPlacement::random;
  std::size_t components = 1;
  SplitPolicy policy = SplitPolicy::pieces;
  std::size_t restrictions = 1;
  std::size_t repeat = 0;
};

enum class GrowthStatus { ok, cap, skipped };

struct GrowthRow {
  GrowthCase c;
  GrowthStatus status = GrowthStatus::ok;
  std::size_t entries = 0;    // agenda entries
  std::size_t cells = 0;      // Region::size() summed over the entries (boxes, polygons, cells)
  std::size_t undecided = 0;  // Decision::undecided
  double micros = 0;          // wall time of decide(), the Decision's destruction included
  std::optional<std::size_t> peak_bytes;
  std::string note;  // the cap's message, or why the case was skipped
};

// The first `count` forbidden sets of the series (shape, placement, components, repeat): a case
// with k restrictions takes the first k, so the counts of one series are nested. The series'
// seed is run_seed(seed, "growth/<shape>/<placement>", components, repeat); adversarial
// placements draw nothing. Throws InputError for a shape the solvers cannot build.
std::vector<RestrictionPtr> growth_restrictions(const std::shared_ptr<const Domain>& domain,
                                                GrowthShape shape, GrowthPlacement placement,
                                                std::size_t repeat, std::size_t count,
                                                const GrowthOptions& options);

// The domain x1 … xn, each linear [0, 1].
std::shared_ptr<const Domain> growth_domain(std::size_t components);

// One case: a decision on the first c.restrictions sets. A LimitError becomes status cap.
GrowthRow run_growth_case(const GrowthCase& c, const std::vector<RestrictionPtr>& series,
                          const GrowthOptions& options);

// Every case of the sweep, in the order shape, placement, components, repeat, policy,
// restrictions. A shape whose solver is missing, or a polygon over fewer than two components,
// gives skipped rows (with a note). Validates the options (InputError naming the option).
std::vector<GrowthRow> run_growth(const GrowthOptions& options,
                                  const std::function<void(const GrowthRow&)>& done = {});

// CSV, one row per case: shape,placement,components,policy,restrictions,repeat,status,entries,
// cells,undecided,micros,peak_bytes,note (entries, cells, undecided empty unless status ok;
// peak_bytes empty without a meter).
void write_growth_csv(std::ostream& out, const std::vector<GrowthRow>& rows);

// A table: one row per shape, placement, components and policy; the mean agenda entries over
// the repeats for each restriction count ("cap" when a repeat hit the cap), then the time and
// peak heap at the largest count below the cap.
std::string format_growth_summary(const std::vector<GrowthRow>& rows);

GrowthShape parse_growth_shape(std::string_view s, const std::string& field);
GrowthPlacement parse_growth_placement(std::string_view s, const std::string& field);
std::string_view to_string(GrowthShape s);
std::string_view to_string(GrowthPlacement p);
std::string_view to_string(GrowthStatus s);

}  // namespace intervote::experiment
