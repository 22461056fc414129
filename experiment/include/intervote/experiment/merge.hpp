#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

namespace intervote::experiment {

struct MergeReport {
  std::size_t experiments = 0;     // experiments in the output after the merge
  std::size_t runs_written = 0;    // runs new to the output
  std::size_t runs_duplicate = 0;  // runs the output already held with the same result
};

// Writes the union of the input databases (e.g. the shards of one experiment) into output, which
// may already exist and hold results. Experiments match by (parameters, seed), runs by
// (experiment, method, rate, run). The same run in two inputs with the same result (decision
// times aside) is stored once; with different results it is an InputError naming the input, the
// experiment and the run, and the output is left as it was: the merge is one transaction.
// Traces are copied along. An output that is also an input is an InputError.
MergeReport merge(const std::vector<std::filesystem::path>& inputs,
                  const std::filesystem::path& output);

}  // namespace intervote::experiment
