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
    std::size_t runs = 0, successes = 0, success_steps = 0, smooth_runs = 0, clear_runs = 0;
    double locked_pct = 0, decision_cpu_us = 0, smoothness = 0, clearance = 0;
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
    s.decision_cpu_us += r.decision_cpu_us_median;
    if (r.smoothness) {
      ++s.smooth_runs;
      s.smoothness += *r.smoothness;
    }
    if (r.clearance_min) {
      ++s.clear_runs;
      s.clearance += *r.clearance_min;
    }
  }
  const auto mean = [](double sum, std::size_t n) {
    return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
  };

  std::vector<SummaryRow> rows;
  for (const auto& [key, s] : groups) {
    const auto n = static_cast<double>(s.runs);
    rows.push_back({key.first, key.second, s.runs, 100.0 * static_cast<double>(s.successes) / n,
                    mean(static_cast<double>(s.success_steps), s.successes), s.locked_pct / n,
                    s.decision_cpu_us / n, mean(s.smoothness, s.smooth_runs),
                    mean(s.clearance, s.clear_runs)});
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
  std::snprintf(line, sizeof line, "%-*s %6s %5s %9s %10s %9s %14s %10s %9s\n", w, "method", "rate",
                "runs", "success%", "steps", "locked%", "cpu_us_median", "smoothness", "clearance");
  out += line;
  // "-" for NaN (no run to average).
  const auto cell = [](double v, const char* format) {
    char text[32];
    if (std::isnan(v))
      std::snprintf(text, sizeof text, "-");
    else
      std::snprintf(text, sizeof text, format, v);
    return std::string(text);
  };
  for (const SummaryRow& r : rows) {
    std::snprintf(line, sizeof line, "%-*s %6g %5zu %9.1f %10s %9.2f %14.1f %10s %9s\n", w,
                  r.method.c_str(), r.rate, r.runs, r.success_pct,
                  cell(r.mean_steps, "%.1f").c_str(), r.locked_pct, r.decision_cpu_us,
                  cell(r.smoothness, "%.1f").c_str(), cell(r.clearance, "%.3f").c_str());
    out += line;
  }
  return out;
}

}  // namespace intervote::experiment
