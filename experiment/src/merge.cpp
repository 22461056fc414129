#include "intervote/experiment/merge.hpp"

#include <system_error>

#include "intervote/error.hpp"
#include "intervote/experiment/store.hpp"

namespace intervote::experiment {

namespace {
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec);  // false when either is missing
}
}  // namespace

MergeReport merge(const std::vector<std::filesystem::path>& inputs,
                  const std::filesystem::path& output) {
  if (inputs.empty()) throw InputError("inputs", "nothing to merge");
  for (const auto& input : inputs)
    if (same_file(input, output)) throw InputError(input.string(), "is also the merge's output");

  // Open every input first, so a bad file fails before the output is touched.
  std::vector<Store> sources;
  sources.reserve(inputs.size());
  for (const auto& input : inputs)
    sources.emplace_back(input, Store::Options{Store::Access::read_only});

  Store out(output);
  MergeReport report;
  out.transaction([&] {
    for (const Store& source : sources) {
      const bool traced = source.has_traces();
      for (const ExperimentRecord& e : source.experiments()) {
        const std::int64_t id = out.open_experiment(e);
        for (const sim::RunResult& r : source.runs(e.id)) {
          const Trace trace = traced ? source.trace(e.id, {r.method, r.rate, r.run}) : Trace{};
          try {
            const WriteOutcome w = out.write_run(id, r, trace.empty() ? nullptr : &trace);
            ++(w == WriteOutcome::written ? report.runs_written : report.runs_duplicate);
          } catch (const ConflictError& c) {
            throw InputError(source.path().string(),
                             "conflicts with a run merged before it: " + std::string(c.what()));
          }
        }
      }
    }
  });
  report.experiments = out.experiments().size();
  return report;
}

}  // namespace intervote::experiment
