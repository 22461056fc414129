#pragma once

#include <chrono>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "intervote/error.hpp"
#include "intervote/experiment/step_row.hpp"
#include "intervote/sim/run_result.hpp"

namespace intervote::experiment {

// The results schema this build writes and reads (PRAGMA user_version). Version 2 added the
// runs' smoothness and clearance_min; version 3 the world seed (worlds shared across methods)
// and the decisions' CPU times. A file of another version is refused, never converted (its
// runs did not share worlds, so they cannot be completed or compared with new ones).
inline constexpr int kSchemaVersion = 3;
// PRAGMA application_id of an intervote results database ("IVTE").
inline constexpr std::int32_t kApplicationId = 0x49565445;

// One row of the experiments table.
struct ExperimentRecord {
  std::int64_t id = 0;
  std::string parameters;  // canonical JSON text (sorted keys, no spaces)
  std::uint64_t seed = 0;
  std::string version;  // intervote version that created the row
  std::string host;
  std::string date;  // creation time, ISO 8601 UTC
};

// The name of the world an experiment ran in when it was one world of a sweep (its parameters'
// "world" key, docs/sweeps.md); empty for an experiment of one unnamed world.
std::string world_name(const ExperimentRecord& record);

// The identity of a run within an experiment.
struct RunKey {
  std::string method;
  double rate = 0;
  std::size_t run = 0;

  auto operator<=>(const RunKey&) const = default;
};

// Two results for the same run that differ (beyond the wall-clock decision times).
class ConflictError : public Error {
 public:
  using Error::Error;
};

// Whether write_run stored the run or found the same result already stored.
enum class WriteOutcome { written, already_stored };

// Experiment results in an SQLite file: tables experiments, runs and steps (see store.cpp for the
// schema). Every write is one transaction, so a process killed at any point leaves the file
// consistent, holding every run written before it. The file uses WAL journaling with a busy
// timeout, so several processes may write it at once; a writer that cannot get the lock within the
// timeout gets an Error saying so. A Store is one connection: use it from one thread at a time.
class Store {
 public:
  enum class Access { read_write, read_only };
  struct Options {
    Access access = Access::read_write;
    std::chrono::milliseconds busy_timeout{60'000};
  };

  // Opens (read_write: creates if missing or empty) the database. InputError naming the file when
  // it is missing (read_only), not SQLite, an SQLite file of something else, or of another schema
  // version.
  explicit Store(const std::filesystem::path& file);
  Store(const std::filesystem::path& file, Options options);
  ~Store();
  Store(Store&&) noexcept;
  Store& operator=(Store&&) noexcept;

  const std::filesystem::path& path() const;

  // The experiment with these parameters and seed: found if stored, else recorded now with this
  // build's version, the host name and the date. This is how a resumed experiment finds its runs,
  // so parameters should hold what determines a run's result and nothing else (not the shard,
  // the job count, nor the lists of methods and rates to run).
  std::int64_t open_experiment(const nlohmann::json& parameters, std::uint64_t seed);
  // The same from a record of another database (merge): keeps its version, host and date.
  std::int64_t open_experiment(const ExperimentRecord& record);
  std::optional<std::int64_t> find_experiment(const nlohmann::json& parameters,
                                              std::uint64_t seed) const;
  std::vector<ExperimentRecord> experiments() const;  // by id
  ExperimentRecord experiment(std::int64_t id) const;

  std::set<RunKey> stored_runs(std::int64_t experiment) const;
  std::size_t run_count(std::int64_t experiment) const;

  // Writes one run (and its trace, if given) in one transaction. A run already stored with the
  // same result is left as it is (already_stored); one stored with a different result is a
  // ConflictError naming it. So a run is never doubled, whoever writes it.
  WriteOutcome write_run(std::int64_t experiment, const sim::RunResult& result,
                         const Trace* trace = nullptr);

  // The runs of an experiment, ordered by method, rate and run.
  std::vector<sim::RunResult> runs(std::int64_t experiment) const;
  // The trace of one run; empty when none was recorded.
  Trace trace(std::int64_t experiment, const RunKey& key) const;
  bool has_traces() const;

  // Runs f in one transaction (nested writes join it); rolled back if f throws.
  void transaction(const std::function<void()>& f);

  // PRAGMA integrity_check: "ok" for a sound file.
  std::string integrity_check() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// True when two results of the same run agree on every column but the decision times
// (wall-clock, so they differ from one computation to the next).
bool same_result(const sim::RunResult& a, const sim::RunResult& b);

}  // namespace intervote::experiment
