#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "intervote/experiment/store.hpp"

namespace intervote::experiment {

// The experiment's results per method and change rate (the paper's figures, as numbers).
struct SummaryRow {
  std::string method;
  double rate = 0;
  std::size_t runs = 0;
  double success_pct = 0;  // runs that reached the target, %
  double mean_steps = 0;   // mean steps to the target over the successful runs (NaN: none)
  double locked_pct = 0;   // mean over runs of 100 * locked steps / steps
  // Mean over runs of the run's median decision thread CPU time, microseconds.
  double decision_cpu_us = 0;
  // Means over the runs that have one (NaN: none): smoothness, degrees per move; clearance_min.
  double smoothness = 0;
  double clearance = 0;
};

// Rows by method — in method_order first, then the others by name — then by rate.
std::vector<SummaryRow> summarize(const Store& store, std::int64_t experiment,
                                  const std::vector<std::string>& method_order = {});

// A fixed-width text table with a header line, one line per row, ending in a newline.
std::string format_summary(const std::vector<SummaryRow>& rows);

}  // namespace intervote::experiment
