#include "mpi_sweep.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "exit_status.hpp"
#include "input.hpp"
#include "intervote/error.hpp"
#include "intervote/experiment/merge.hpp"
#include "intervote/experiment/store.hpp"
#include "intervote/experiment/sweep.hpp"
#include "options.hpp"

namespace intervote::cli {

namespace {

namespace fs = std::filesystem;

// MPI_Init_thread to MPI_Finalize. FUNNELED: the runner's worker threads never call MPI.
class Session {
 public:
  Session() {
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided_);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~Session() { MPI_Finalize(); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  bool threads() const { return provided_ >= MPI_THREAD_FUNNELED; }

  // An error line "intervote: ..." as the other ranks say it: "intervote: rank 1 of 4: ...".
  std::string label(const std::string& line) const {
    const std::string head = "intervote: ";
    if (root() || line.compare(0, head.size(), head) != 0) return line;
    return head + "rank " + std::to_string(rank_) + " of " + std::to_string(size_) + ": " +
           line.substr(head.size());
  }

 private:
  int provided_ = 0, rank_ = 0, size_ = 1;
};

// Rank 0's bytes on every rank (in pieces: MPI counts are ints).
void broadcast(std::string& bytes) {
  std::uint64_t size = bytes.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  bytes.resize(size);
  constexpr std::uint64_t kPiece = std::uint64_t{1} << 30;
  for (std::uint64_t at = 0; at < size; at += kPiece)
    MPI_Bcast(bytes.data() + at, static_cast<int>(std::min(kPiece, size - at)), MPI_CHAR, 0,
              MPI_COMM_WORLD);
}

// A step every rank takes, and its outcome agreed on: when some rank failed, the first of them
// reports its error (once, not once per rank) and every rank returns its exit status; else 0.
int agree(const Session& mpi, const std::exception_ptr& error) {
  std::ostringstream line;
  int status = error ? report_error(error, line) : 0;
  int first = status != 0 ? mpi.rank() : mpi.size();
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == mpi.size()) return 0;
  if (first == mpi.rank()) std::cerr << mpi.label(line.str()) << std::flush;
  MPI_Bcast(&status, 1, MPI_INT, first, MPI_COMM_WORLD);
  return status;
}

fs::path rank_file(const fs::path& db, int rank) {
  return db.string() + ".rank-" + std::to_string(rank);
}

// The rank files beside the database: this run's, or an interrupted run's (of any rank count).
std::vector<fs::path> rank_files(const fs::path& db) {
  const fs::path dir = db.has_parent_path() ? db.parent_path() : fs::path(".");
  const std::string prefix = db.filename().string() + ".rank-";
  std::vector<fs::path> out;
  std::error_code ec;  // a missing directory has none (and the database's Store says why)
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
        name.find_first_not_of("0123456789", prefix.size()) == std::string::npos)
      out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Merges the rank files into the database, then removes them (with SQLite's side files).
std::size_t merge_rank_files(const fs::path& db) {
  const std::vector<fs::path> files = rank_files(db);
  if (files.empty()) return 0;
  const experiment::MergeReport report = experiment::merge(files, db);
  for (const fs::path& f : files)
    for (const char* suffix : {"", "-wal", "-shm"})
      fs::remove(f.string() + suffix);
  return report.runs_written;
}

}  // namespace

int run_mpi_sweep(const experiment::ExperimentArgs& a) {
  Session mpi;
  const auto start = std::chrono::steady_clock::now();

  // The configuration is rank 0's to read: standard input, and a file perhaps only it sees.
  std::string config;
  int has_config = 0;
  std::exception_ptr error;
  if (mpi.root() && !a.config.empty()) {
    try {
      config = read_input(a.config);
      has_config = 1;
    } catch (...) {
      error = std::current_exception();
    }
  }
  if (const int status = agree(mpi, error)) return status;
  MPI_Bcast(&has_config, 1, MPI_INT, 0, MPI_COMM_WORLD);
  broadcast(config);

  // The plans, on every rank; on rank 0, which of their runs the database holds (after merging
  // an interrupted run's rank files into it).
  experiment::ExperimentSetup setup;
  std::vector<std::vector<experiment::Task>> plans;
  std::string stored;  // a byte per task of the plans, in their order: 1 when stored
  std::size_t recovered = 0;
  try {
    setup = read_setup(a, has_config ? std::optional(config) : std::nullopt);
    plans =
        make_plans(setup, a.shard.empty() ? experiment::Shard{} : experiment::parse_shard(a.shard));
    if (a.jobs > 1 && !mpi.threads())
      throw InputError("jobs",
                       "this MPI library does not allow threads beside MPI "
                       "(MPI_THREAD_FUNNELED); use --jobs 1 with --mpi");
    if (mpi.root()) {
      recovered = merge_rank_files(a.db);
      const experiment::Store store(a.db);
      for (std::size_t w = 0; w < plans.size(); ++w) {
        const auto id = store.find_experiment(setup.worlds[w].parameters, setup.seed);
        const std::set<experiment::RunKey> keys =
            id ? store.stored_runs(*id) : std::set<experiment::RunKey>{};
        for (const experiment::Task& t : plans[w])
          stored.push_back(keys.contains({t.method, t.rate, t.run}) ? 1 : 0);
      }
    }
  } catch (...) {
    error = std::current_exception();
  }
  if (const int status = agree(mpi, error)) return status;
  broadcast(stored);

  // The missing runs dealt out in turn over the ranks, across worlds: each rank gets an even
  // mix of methods (their costs differ a lot) and of worlds.
  std::vector<std::vector<experiment::Task>> mine(plans.size());
  std::size_t planned = 0, already = 0, pending = 0;
  for (std::size_t w = 0; w < plans.size(); ++w)
    for (const experiment::Task& t : plans[w])
      if (stored.at(planned++) != 0)
        ++already;
      else if (pending++ % static_cast<std::size_t>(mpi.size()) ==
               static_cast<std::size_t>(mpi.rank()))
        mine[w].push_back(t);
  if (mpi.root() && already > 0)
    std::cerr << "resuming: " << already << " of " << planned << " runs already stored"
              << (recovered > 0
                      ? " (" + count_of(recovered, "run") + " from an interrupted run's rank files)"
                      : "")
              << '\n';

  // Each rank into its own file. A failure ends the whole job now rather than when the other
  // ranks are done: what they wrote stays in their files for the next run.
  experiment::SweepReport report;
  try {
    experiment::Store store(rank_file(a.db, mpi.rank()));
    experiment::RunnerOptions options;
    options.jobs = a.jobs;
    options.trace = a.trace;
    if (!mpi.root()) options.progress_style = experiment::ProgressStyle::none;
    report = run_sweep(store, setup, mine, options);
  } catch (...) {
    std::ostringstream line;
    const int status = report_error(std::current_exception(), line);
    std::cerr << mpi.label(line.str()) << std::flush;
    MPI_Abort(MPI_COMM_WORLD, status);
  }

  // Every rank's file is closed once it has counted in.
  unsigned long long counts[2] = {report.computed, report.already_stored};
  MPI_Reduce(mpi.root() ? MPI_IN_PLACE : counts, counts, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, 0,
             MPI_COMM_WORLD);
  if (!mpi.root()) return 0;
  try {
    merge_rank_files(a.db);
    const experiment::Store store(a.db);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "intervote: " << count_of(counts[0], "run") << " computed, " << already + counts[1]
              << " already stored, in " << seconds << " s on "
              << count_of(static_cast<std::uint64_t>(mpi.size()), "rank") << "; database " << a.db
              << '\n';
    std::cout << sweep_summary(store, setup);
  } catch (...) {
    return report_error(std::current_exception(), std::cerr);
  }
  return 0;
}

}  // namespace intervote::cli
