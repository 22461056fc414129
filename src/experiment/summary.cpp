#include "intervote/experiment/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace intervote::experiment {

std::vector<SummaryRow> summarize(const Store& store, std::int64_t experiment,
                                  const std::vector<std::string>& method_order) {
  struct Sums {
    std::size_t runs = 0, successes = 0, success_steps = 0;
    double locked_pct = 0, decision_us = 0;
  };
  std::map<std::pair<std::string, double>, Sums> groups;
  for (const sim::RunResult& r : store.runs(experiment)) {
    Sums& s = groups[{r.method, r.rate}];
    ++s.runs;
    if (r.success) {
      ++s.successes;
      s.success_steps += r.steps;
    }
    if (r.steps > 0)
      s.locked_pct += 100.0 * static_cast<double>(r.locked()) / static_cast<double>(r.steps);
    s.decision_us += r.decision_us_mean;
  }

  std::vector<SummaryRow> rows;
  for (const auto& [key, s] : groups) {
    const auto n = static_cast<double>(s.runs);
    rows.push_back({key.first, key.second, s.runs, 100.0 * static_cast<double>(s.successes) / n,
                    s.successes
                        ? static_cast<double>(s.success_steps) / static_cast<double>(s.successes)
                        : std::numeric_limits<double>::quiet_NaN(),
                    s.locked_pct / n, s.decision_us / n});
  }
  const auto rank = [&](const std::string& method) {
    const auto it = std::find(method_order.begin(), method_order.end(), method);
    return static_cast<std::size_t>(it - method_order.begin());
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const SummaryRow& a, const SummaryRow& b) {
    return rank(a.method) < rank(b.method);  // the map already ordered by name, then rate
  });
  return rows;
}

std::string format_summary(const std::vector<SummaryRow>& rows) {
  std::size_t width = 6;  // "method"
  for (const SummaryRow& r : rows)
    width = std::max(width, r.method.size());
  const int w = static_cast<int>(width);
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-*s %6s %5s %9s %10s %9s %13s\n", w, "method", "rate", "runs",
                "success%", "steps", "locked%", "decision_us");
  out += line;
  for (const SummaryRow& r : rows) {
    char steps[32];
    if (std::isnan(r.mean_steps))
      std::snprintf(steps, sizeof steps, "-");
    else
      std::snprintf(steps, sizeof steps, "%.1f", r.mean_steps);
    std::snprintf(line, sizeof line, "%-*s %6g %5zu %9.1f %10s %9.2f %13.1f\n", w, r.method.c_str(),
                  r.rate, r.runs, r.success_pct, steps, r.locked_pct, r.decision_us);
    out += line;
  }
  return out;
}

}  // namespace intervote::experiment
