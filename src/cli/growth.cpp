// intervote growth: how the agenda grows as restrictions pile up (src/experiment/growth.cpp),
// as CSV and a summary table.
#include <charconv>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "heap_meter.hpp"
#include "intervote/builtins.hpp"
#include "intervote/error.hpp"
#include "intervote/experiment/growth.hpp"

namespace intervote::cli {

namespace {

struct GrowthArgs {
  std::string restrictions, components, shapes, policies, placements, csv;
  std::uint64_t seed = 1;
  std::size_t repeats = 1;
  std::size_t agenda_cap = experiment::GrowthOptions{}.agenda_cap;
};

std::vector<std::string> items(const std::string& text, const std::string& field) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');)
    out.push_back(item);
  if (out.empty() || text.back() == ',')
    throw InputError(field, "'" + text + "' has an empty item");
  for (const std::string& i : out)
    if (i.empty()) throw InputError(field, "'" + text + "' has an empty item");
  return out;
}

std::size_t whole(const std::string& s, const std::string& field) {
  std::size_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc{} || r.ptr != s.data() + s.size())
    throw InputError(field, "'" + s + "' is not a whole number");
  return v;
}

// "1,2,4" or a range "1..6" (or both: "1..3,8").
std::vector<std::size_t> counts(const std::string& text, const std::string& field,
                                std::size_t most) {
  std::vector<std::size_t> out;
  for (const std::string& item : items(text, field)) {
    const auto dots = item.find("..");
    if (dots == std::string::npos) {
      out.push_back(whole(item, field));
    } else {
      const std::size_t lo = whole(item.substr(0, dots), field);
      const std::size_t hi = whole(item.substr(dots + 2), field);
      if (lo > hi) throw InputError(field, "'" + item + "' is an empty range");
      if (hi > most) throw InputError(field, "'" + item + "' goes past " + std::to_string(most));
      for (std::size_t v = lo; v <= hi; ++v)
        out.push_back(v);
    }
  }
  return out;
}

// The polygon, nonlinear and linear shapes through the restriction kinds "polygon", "where"
// and "linear" of the solvers this build has (builtin_registry()); a kind it lacks leaves its
// shape empty.
experiment::GrowthSolvers solvers() {
  experiment::GrowthSolvers s;
  const Registry& r = builtin_registry();
  if (const RestrictionKind* polygon = r.restrictions.find("polygon"))
    s.polygon = [polygon](const std::shared_ptr<const Domain>& d,
                          const experiment::GrowthRing& ring) {
      const nlohmann::json spec = {{"over", {"x1", "x2"}}, {"points", ring}};
      return polygon->make(d, spec, /*keep=*/false, "polygon");
    };
  if (const RestrictionKind* where = r.restrictions.find("where"))
    s.nonlinear = [where](const std::shared_ptr<const Domain>& d, const std::string& predicate) {
      return where->make(d, nlohmann::json(predicate), /*keep=*/false, "nonlinear");
    };
  if (const RestrictionKind* linear = r.restrictions.find("linear"))
    s.linear = [linear](const std::shared_ptr<const Domain>& d,
                        const std::vector<experiment::GrowthHalfSpace>& halves) {
      nlohmann::json spec = nlohmann::json::array();
      for (const experiment::GrowthHalfSpace& h : halves) {
        nlohmann::json a = nlohmann::json::object();
        for (std::size_t c = 0; c < h.a.size(); ++c)
          if (h.a[c] != 0) a["x" + std::to_string(c + 1)] = h.a[c];
        spec.push_back({{"a", a}, {"le", h.le}});
      }
      return linear->make(d, spec, /*keep=*/false, "linear");
    };
  return s;
}

int run(const GrowthArgs& a) {
  experiment::GrowthOptions o;
  o.solvers = solvers();
  if (!a.restrictions.empty())
    o.restrictions = o.solver_restrictions = counts(a.restrictions, "restrictions", 4096);
  if (!a.components.empty()) o.components = counts(a.components, "components", 16);
  if (!a.shapes.empty()) {
    o.shapes.clear();
    for (const std::string& s : items(a.shapes, "shapes")) {
      o.shapes.push_back(experiment::parse_growth_shape(s, "shapes"));
      // Asked for by name: a missing solver is an error, not a skipped row.
      if (o.shapes.back() == experiment::GrowthShape::polygon && !o.solvers.polygon)
        throw InputError("shapes", "polygon needs intervote::cgal, which this build lacks");
      if (o.shapes.back() == experiment::GrowthShape::nonlinear && !o.solvers.nonlinear)
        throw InputError("shapes", "nonlinear needs intervote::nlopt, which this build lacks");
      if (o.shapes.back() == experiment::GrowthShape::linear && !o.solvers.linear)
        throw InputError("shapes", "linear needs intervote::linear, which this build lacks");
    }
  }
  if (!a.policies.empty()) {
    o.policies.clear();
    for (const std::string& s : items(a.policies, "policies"))
      o.policies.push_back(parse_split(s, "policies"));
  }
  if (!a.placements.empty()) {
    o.placements.clear();
    for (const std::string& s : items(a.placements, "placements"))
      o.placements.push_back(experiment::parse_growth_placement(s, "placements"));
  }
  o.seed = a.seed;
  o.repeats = a.repeats;
  o.agenda_cap = a.agenda_cap;

  std::ofstream csv(a.csv, std::ios::binary);
  if (!csv) throw InputError("csv", a.csv + ": cannot be written");
  enable_heap_meter();
  o.heap.mark = mark_heap;
  o.heap.peak = heap_peak;
  const std::vector<experiment::GrowthRow> rows = experiment::run_growth(o);
  experiment::write_growth_csv(csv, rows);
  csv.close();
  if (!csv) throw Error(a.csv + ": write failed");

  std::size_t caps = 0, skipped = 0;
  for (const auto& r : rows) {
    caps += r.status == experiment::GrowthStatus::cap;
    skipped += r.status == experiment::GrowthStatus::skipped;
  }
  std::cout << experiment::format_growth_summary(rows);
  std::cerr << "intervote: " << rows.size() << " cases (" << caps << " at the agenda cap of "
            << o.agenda_cap << ", " << skipped << " skipped) into " << a.csv << '\n';
  return 0;
}

}  // namespace

Command add_growth(CLI::App& app) {
  auto a = std::make_shared<GrowthArgs>();
  CLI::App* sub = app.add_subcommand(
      "growth",
      "Measure how the agenda grows as restrictions pile up: one behaviour proposes the whole "
      "domain (x1..xn, each [0, 1]) and forbids k sets; each case is one decision, recording "
      "agenda entries, cells, time and peak heap, or the agenda cap hit. Writes CSV, prints a "
      "summary table (docs/benchmarks.md).");
  sub->add_option("--restrictions", a->restrictions,
                  "restriction counts k, a list or range, for every shape (default "
                  "1,2,4,8,16,32,64,128,256 for interval and box, 1,2,4,8,16 for polygon, "
                  "nonlinear and linear, which cost 10-1000x a box per restriction)");
  sub->add_option("--components", a->components,
                  "numbers of components n, e.g. 1..6 or 1,3 (default 1..3)");
  sub->add_option("--shapes", a->shapes,
                  "forbidden sets: interval (one component, Table 1), box (every component), "
                  "polygon (over x1, x2; the other components unrestricted; skipped for n = 1; "
                  "needs intervote::cgal), nonlinear (a predicate; needs intervote::nlopt), "
                  "linear (half-spaces coupling the components; skipped for n = 1; needs "
                  "intervote::linear). Default all five (those this build lacks are skipped)");
  sub->add_option("--policies", a->policies,
                  "split policies: boxes, pieces, whole, best-piece (default all four)");
  sub->add_option("--placements", a->placements,
                  "random (seeded) and adversarial (nested sets that split what they can); "
                  "default both");
  sub->add_option("--seed", a->seed, "seed of the random placements (default 1)");
  sub->add_option("--repeats", a->repeats,
                  "series per shape, placement and n (default 1; adversarial ones repeat exactly)");
  sub->add_option("--agenda-cap", a->agenda_cap,
                  "most cells held and agenda entries per decision; past it the case reports "
                  "'cap' (default 4096)");
  sub->add_option("--csv", a->csv, "CSV file to write, one row per case")->required();
  return {sub, [a] { return run(*a); }};
}

}  // namespace intervote::cli
