// The growth sweep's CSV and summary table, and the names of its shapes and placements.
#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

#include "intervote/error.hpp"
#include "intervote/experiment/growth.hpp"

namespace intervote::experiment {

namespace {

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + '"';
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

void write_growth_csv(std::ostream& out, const std::vector<GrowthRow>& rows) {
  out << "shape,placement,components,policy,restrictions,repeat,status,entries,cells,undecided,"
         "micros,peak_bytes,note\n";
  for (const GrowthRow& r : rows) {
    const bool ok = r.status == GrowthStatus::ok;
    out << to_string(r.c.shape) << ',' << to_string(r.c.placement) << ',' << r.c.components << ','
        << to_string(r.c.policy) << ',' << r.c.restrictions << ',' << r.c.repeat << ','
        << to_string(r.status) << ',';
    if (ok)
      out << r.entries << ',' << r.cells << ',' << r.undecided;
    else
      out << ",,";
    out << ',';
    if (r.status != GrowthStatus::skipped) out << fixed(r.micros, 1);
    out << ',';
    if (r.peak_bytes && r.status != GrowthStatus::skipped) out << *r.peak_bytes;
    out << ',' << csv_field(r.note) << '\n';
  }
}

std::string format_growth_summary(const std::vector<GrowthRow>& rows) {
  using Key = std::tuple<GrowthShape, GrowthPlacement, std::size_t, SplitPolicy>;
  std::vector<Key> order;
  std::map<Key, std::vector<const GrowthRow*>> groups;
  std::vector<std::size_t> counts;
  for (const GrowthRow& r : rows) {
    const Key key{r.c.shape, r.c.placement, r.c.components, r.c.policy};
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
    if (std::find(counts.begin(), counts.end(), r.c.restrictions) == counts.end())
      counts.push_back(r.c.restrictions);
  }
  std::sort(counts.begin(), counts.end());

  std::ostringstream out;
  out << "Agenda entries (mean over repeats) by number of restrictions; cap: the agenda cap was "
         "hit.\n\n| shape | placement | n | policy |";
  for (std::size_t k : counts)
    out << ' ' << k << " |";
  out << " largest k | µs | peak KiB |\n|---|---|---:|---|";
  for (std::size_t i = 0; i < counts.size() + 3; ++i)
    out << "---:|";
  out << '\n';
  for (const Key& key : order) {
    const auto& g = groups[key];
    out << "| " << to_string(std::get<0>(key)) << " | " << to_string(std::get<1>(key)) << " | "
        << std::get<2>(key) << " | " << to_string(std::get<3>(key)) << " |";
    if (g.front()->status == GrowthStatus::skipped) {
      out << " skipped: " << g.front()->note << " |\n";
      continue;
    }
    std::size_t best = 0;  // largest count with every repeat below the cap
    double best_micros = 0;
    std::optional<std::size_t> best_peak;
    for (std::size_t k : counts) {
      double entries = 0, micros = 0;
      std::size_t n = 0;
      bool cap = false, seen = false;
      std::optional<std::size_t> peak;
      for (const GrowthRow* r : g) {
        if (r->c.restrictions != k) continue;
        seen = true;
        cap = cap || r->status == GrowthStatus::cap;
        entries += static_cast<double>(r->entries);
        micros += r->micros;
        if (r->peak_bytes) peak = std::max(peak.value_or(0), *r->peak_bytes);
        ++n;
      }
      if (!seen) {
        out << " |";
        continue;
      }
      if (cap) {
        out << " cap |";
        continue;
      }
      const double mean = entries / static_cast<double>(n);
      out << ' '
          << (mean == static_cast<double>(static_cast<std::size_t>(mean))
                  ? std::to_string(static_cast<std::size_t>(mean))
                  : fixed(mean, 1))
          << " |";
      best = k;
      best_micros = micros / static_cast<double>(n);
      best_peak = peak;
    }
    if (best == 0) {
      out << " — | | |\n";
      continue;
    }
    out << ' ' << best << " | " << fixed(best_micros, best_micros < 100 ? 1 : 0) << " | "
        << (best_peak ? fixed(static_cast<double>(*best_peak) / 1024, 1) : std::string("—"))
        << " |\n";
  }
  return out.str();
}

GrowthShape parse_growth_shape(std::string_view s, const std::string& field) {
  if (s == "interval") return GrowthShape::interval;
  if (s == "box") return GrowthShape::box;
  if (s == "polygon") return GrowthShape::polygon;
  if (s == "nonlinear") return GrowthShape::nonlinear;
  if (s == "linear") return GrowthShape::linear;
  throw InputError(
      field, "unknown shape '" + std::string(s) + "' (interval, box, polygon, nonlinear, linear)");
}

GrowthPlacement parse_growth_placement(std::string_view s, const std::string& field) {
  if (s == "random") return GrowthPlacement::random;
  if (s == "adversarial") return GrowthPlacement::adversarial;
  throw InputError(field, "unknown placement '" + std::string(s) + "' (random, adversarial)");
}

std::string_view to_string(GrowthShape s) {
  switch (s) {
    case GrowthShape::interval:
      return "interval";
    case GrowthShape::box:
      return "box";
    case GrowthShape::polygon:
      return "polygon";
    case GrowthShape::nonlinear:
      return "nonlinear";
    case GrowthShape::linear:
      return "linear";
  }
  return "?";
}

std::string_view to_string(GrowthPlacement p) {
  return p == GrowthPlacement::random ? "random" : "adversarial";
}

std::string_view to_string(GrowthStatus s) {
  switch (s) {
    case GrowthStatus::ok:
      return "ok";
    case GrowthStatus::cap:
      return "cap";
    case GrowthStatus::skipped:
      return "skipped";
  }
  return "?";
}

}  // namespace intervote::experiment
