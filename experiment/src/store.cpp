#include "intervote/experiment/store.hpp"

#include <unistd.h>

#include <charconv>
#include <ctime>
#include <thread>

#include "intervote/version.hpp"
#include "schema.hpp"
#include "sqlite.hpp"

namespace intervote::experiment {

namespace {

std::string canonical(const nlohmann::json& parameters) {
  try {
    return parameters.dump();
  } catch (const nlohmann::json::exception& e) {
    throw InputError("parameters", e.what());
  }
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::int64_t to_int(std::size_t v) {
  return static_cast<std::int64_t>(v);
}

std::size_t to_count(std::int64_t v, const std::string& label, const char* column) {
  if (v < 0) throw InputError(label, std::string(column) + ": negative count in the database");
  return static_cast<std::size_t>(v);
}

std::uint64_t parse_seed(const std::string& text, const std::string& label, const char* column) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw InputError(label,
                     std::string(column) + ": \"" + text + "\" is not an unsigned 64-bit seed");
  return v;
}

std::string describe(const RunKey& key) {
  char rate[32];
  const auto end = std::to_chars(rate, rate + sizeof rate, key.rate).ptr;
  return "method " + key.method + ", rate " + std::string(rate, end) + ", run " +
         std::to_string(key.run);
}

}  // namespace

struct Store::Impl {
  std::filesystem::path path;
  sql::Database db;
  int depth = 0;  // open transactions (the outer one and savepoints)

  Impl(const std::filesystem::path& file, bool read_only)
      : path(file), db(file.string(), read_only, file.string()) {}

  sim::RunResult read_run(const sql::Statement& s, int first) const {
    sim::RunResult r;
    r.method = s.text(first);
    r.rate = s.real(first + 1);
    r.run = to_count(s.int64(first + 2), db.label(), "runs.run");
    r.seed = parse_seed(s.text(first + 3), db.label(), "runs.seed");
    r.world_seed = parse_seed(s.text(first + 4), db.label(), "runs.world_seed");
    r.success = s.int64(first + 5) != 0;
    r.steps = to_count(s.int64(first + 6), db.label(), "runs.steps");
    r.locked_no_action = to_count(s.int64(first + 7), db.label(), "runs.locked_no_action");
    r.locked_blocked = to_count(s.int64(first + 8), db.label(), "runs.locked_blocked");
    r.decision_us_mean = s.real(first + 9);
    r.decision_us_median = s.real(first + 10);
    r.decision_us_max = s.real(first + 11);
    r.decision_cpu_us_mean = s.real(first + 12);
    r.decision_cpu_us_median = s.real(first + 13);
    r.decision_cpu_us_max = s.real(first + 14);
    r.agenda_mean = s.real(first + 15);
    r.agenda_max = to_count(s.int64(first + 16), db.label(), "runs.agenda_max");
    r.smoothness = s.optional_real(first + 17);
    r.clearance_min = s.optional_real(first + 18);
    return r;
  }

  void insert_steps(std::int64_t run_id, const Trace& trace) {
    sql::Statement s(db,
                     "INSERT INTO steps (run, step, x, y, speed, heading, lock, decision_us, "
                     "decision_cpu_us, agenda) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (const StepRow& row : trace) {
      s.bind(1, run_id).bind(2, to_int(row.step)).bind(3, row.x).bind(4, row.y);
      s.bind(5, row.speed).bind(6, row.heading);
      if (row.lock == LockCause::none)
        s.bind_null(7);
      else
        s.bind(7, to_string(row.lock));
      s.bind(8, row.decision_us).bind(9, row.decision_cpu_us).bind(10, to_int(row.agenda));
      s.run();
      s.reset();
    }
  }

  // Throws for a file that is not (empty or) our results; true when empty. Call it inside a
  // transaction: its reads must see one state of a file another process may be creating.
  bool check_schema(bool read_only) {
    const std::int64_t app = db.pragma_int("application_id");  // fails for a non-database
    const std::int64_t version = db.pragma_int("user_version");
    sql::Statement count(db, "SELECT count(*) FROM sqlite_schema");
    count.step();
    if (count.int64(0) == 0 && app == 0 && version == 0) {
      if (read_only) throw InputError(db.label(), "an empty database, not intervote results");
      return true;
    }
    if (app != kApplicationId)
      throw InputError(db.label(), "an SQLite database of something else, not intervote results");
    if (version != kSchemaVersion)
      throw InputError(
          db.label(),
          "intervote results of schema version " + std::to_string(version) +
              "; this build reads version " + std::to_string(kSchemaVersion) +
              (version < kSchemaVersion ? " (older results are not converted: their runs "
                                          "did not share worlds across methods; run the "
                                          "experiment again into a new database)"
                                        : ""));
    return false;
  }

  // WAL lets readers and one writer work at once. Switching needs the file to itself, and SQLite
  // does not wait for that with the busy handler, so retry until the timeout.
  void use_wal(std::chrono::milliseconds timeout) {
    {
      sql::Statement mode(db, "PRAGMA journal_mode");
      if (mode.step() && mode.text(0) == "wal") return;  // persistent: set by whoever created it
    }
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      try {
        sql::Statement s(db, "PRAGMA journal_mode = WAL");
        s.step();  // a file system without WAL support keeps the rollback journal: safe too
        return;
      } catch (const sql::Busy&) {
        if (std::chrono::steady_clock::now() >= deadline) throw;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
  }
};

Store::Store(const std::filesystem::path& file) : Store(file, Options{}) {}

Store::Store(const std::filesystem::path& file, Options options) {
  const bool read_only = options.access == Access::read_only;
  if (read_only && !std::filesystem::exists(file))
    throw InputError(file.string(), "no such results database");
  impl_ = std::make_unique<Impl>(file, read_only);
  sql::Database& db = impl_->db;
  db.execute("PRAGMA busy_timeout = " + std::to_string(options.busy_timeout.count()));
  if (read_only) {
    db.execute("BEGIN");
    try {
      impl_->check_schema(true);
    } catch (...) {
      db.execute("ROLLBACK");
      throw;
    }
    db.execute("COMMIT");
  } else {
    // Under the write lock, as another process may be creating the schema right now.
    transaction([&] {
      if (impl_->check_schema(false)) {
        db.execute(kSchema);
        db.execute("PRAGMA application_id = " + std::to_string(kApplicationId));
        db.execute("PRAGMA user_version = " + std::to_string(kSchemaVersion));
      }
    });
    impl_->use_wal(options.busy_timeout);
    // Each commit survives a killed process; a power cut may lose the last runs (never corrupts).
    db.execute("PRAGMA synchronous = NORMAL");
  }
  db.execute("PRAGMA foreign_keys = ON");
}

Store::~Store() = default;
Store::Store(Store&&) noexcept = default;
Store& Store::operator=(Store&&) noexcept = default;

const std::filesystem::path& Store::path() const {
  return impl_->path;
}

void Store::transaction(const std::function<void()>& f) {
  sql::Database& db = impl_->db;
  const bool outer = impl_->depth == 0;
  // IMMEDIATE takes the write lock up front: a deferred one could fail to upgrade without waiting.
  db.execute(outer ? "BEGIN IMMEDIATE" : "SAVEPOINT nested");
  ++impl_->depth;
  try {
    f();
    db.execute(outer ? "COMMIT" : "RELEASE nested");
    --impl_->depth;
  } catch (...) {
    --impl_->depth;
    try {
      db.execute(outer ? "ROLLBACK" : "ROLLBACK TO nested; RELEASE nested");
    } catch (const Error&) {  // SQLite may have rolled back already
    }
    throw;
  }
}

std::optional<std::int64_t> Store::find_experiment(const nlohmann::json& parameters,
                                                   std::uint64_t seed) const {
  sql::Statement s(impl_->db, "SELECT id FROM experiments WHERE parameters = ? AND seed = ?");
  s.bind(1, canonical(parameters)).bind(2, std::to_string(seed));
  if (s.step()) return s.int64(0);
  return std::nullopt;
}

std::int64_t Store::open_experiment(const nlohmann::json& parameters, std::uint64_t seed) {
  ExperimentRecord record;
  record.parameters = canonical(parameters);
  record.seed = seed;
  return open_experiment(record);
}

std::int64_t Store::open_experiment(const ExperimentRecord& record) {
  nlohmann::json parameters;
  try {
    parameters = nlohmann::json::parse(record.parameters);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("parameters", e.what());
  }
  std::int64_t id = 0;
  transaction([&] {
    if (const auto found = find_experiment(parameters, record.seed)) {
      id = *found;
      return;
    }
    sql::Statement s(impl_->db,
                     "INSERT INTO experiments (parameters, seed, version, host, date) "
                     "VALUES (?, ?, ?, ?, ?)");
    s.bind(1, canonical(parameters)).bind(2, std::to_string(record.seed));
    s.bind(3, record.version.empty() ? std::string(kVersion) : record.version);
    s.bind(4, record.host.empty() ? host_name() : record.host);
    s.bind(5, record.date.empty() ? now_utc() : record.date);
    s.run();
    id = *find_experiment(parameters, record.seed);
  });
  return id;
}

std::vector<ExperimentRecord> Store::experiments() const {
  sql::Statement s(impl_->db,
                   "SELECT id, parameters, seed, version, host, date FROM experiments ORDER BY id");
  std::vector<ExperimentRecord> out;
  while (s.step())
    out.push_back({s.int64(0), s.text(1),
                   parse_seed(s.text(2), impl_->db.label(), "experiments.seed"), s.text(3),
                   s.text(4), s.text(5)});
  return out;
}

ExperimentRecord Store::experiment(std::int64_t id) const {
  for (ExperimentRecord& e : experiments())
    if (e.id == id) return e;
  throw InputError(impl_->db.label(), "no experiment with id " + std::to_string(id));
}

std::set<RunKey> Store::stored_runs(std::int64_t experiment) const {
  sql::Statement s(impl_->db, "SELECT method, rate, run FROM runs WHERE experiment = ?");
  s.bind(1, experiment);
  std::set<RunKey> out;
  while (s.step())
    out.insert({s.text(0), s.real(1), to_count(s.int64(2), impl_->db.label(), "runs.run")});
  return out;
}

std::size_t Store::run_count(std::int64_t experiment) const {
  sql::Statement s(impl_->db, "SELECT count(*) FROM runs WHERE experiment = ?");
  s.bind(1, experiment);
  s.step();
  return to_count(s.int64(0), impl_->db.label(), "count");
}

WriteOutcome Store::write_run(std::int64_t experiment, const sim::RunResult& r,
                              const Trace* trace) {
  WriteOutcome outcome = WriteOutcome::written;
  sql::Database& db = impl_->db;
  transaction([&] {
    sql::Statement find(db, std::string("SELECT id, ") + kRunColumns +
                                " FROM runs WHERE experiment = ? AND method = ? AND rate = ? "
                                "AND run = ?");
    find.bind(1, experiment).bind(2, r.method).bind(3, r.rate + 0.0).bind(4, to_int(r.run));
    if (find.step()) {
      const sim::RunResult stored = impl_->read_run(find, 1);
      if (!same_result(stored, r)) {
        const ExperimentRecord e = this->experiment(experiment);
        throw ConflictError(db.label() + ": experiment " + std::to_string(experiment) + " (seed " +
                            std::to_string(e.seed) + "), " + describe({r.method, r.rate, r.run}) +
                            ": a different result is already stored (seed " +
                            std::to_string(stored.seed) + " vs " + std::to_string(r.seed) +
                            ", steps " + std::to_string(stored.steps) + " vs " +
                            std::to_string(r.steps) + ")");
      }
      outcome = WriteOutcome::already_stored;
      const std::int64_t id = find.int64(0);
      if (trace && !trace->empty()) {  // complete a run stored without its trace
        sql::Statement count(db, "SELECT count(*) FROM steps WHERE run = ?");
        count.bind(1, id);
        count.step();
        if (count.int64(0) == 0) impl_->insert_steps(id, *trace);
      }
      return;
    }
    sql::Statement s(db, std::string("INSERT INTO runs (experiment, ") + kRunColumns +
                             ") VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                             "?, ?)");
    s.bind(1, experiment).bind(2, r.method).bind(3, r.rate + 0.0).bind(4, to_int(r.run));
    s.bind(5, std::to_string(r.seed)).bind(6, std::to_string(r.world_seed));
    s.bind(7, std::int64_t{r.success ? 1 : 0});
    s.bind(8, to_int(r.steps)).bind(9, to_int(r.locked_no_action));
    s.bind(10, to_int(r.locked_blocked)).bind(11, r.decision_us_mean);
    s.bind(12, r.decision_us_median).bind(13, r.decision_us_max);
    s.bind(14, r.decision_cpu_us_mean).bind(15, r.decision_cpu_us_median);
    s.bind(16, r.decision_cpu_us_max).bind(17, r.agenda_mean);
    s.bind(18, to_int(r.agenda_max)).bind(19, r.smoothness).bind(20, r.clearance_min);
    s.run();
    if (trace) impl_->insert_steps(db.last_insert_rowid(), *trace);
  });
  return outcome;
}

std::vector<sim::RunResult> Store::runs(std::int64_t experiment) const {
  sql::Statement s(impl_->db, std::string("SELECT ") + kRunColumns +
                                  " FROM runs WHERE experiment = ? ORDER BY method, rate, run");
  s.bind(1, experiment);
  std::vector<sim::RunResult> out;
  while (s.step())
    out.push_back(impl_->read_run(s, 0));
  return out;
}

Trace Store::trace(std::int64_t experiment, const RunKey& key) const {
  sql::Statement s(impl_->db,
                   "SELECT s.step, s.x, s.y, s.speed, s.heading, s.lock, s.decision_us, "
                   "s.decision_cpu_us, s.agenda "
                   "FROM steps s JOIN runs r ON s.run = r.id WHERE r.experiment = ? AND "
                   "r.method = ? AND r.rate = ? AND r.run = ? ORDER BY s.step");
  s.bind(1, experiment).bind(2, key.method).bind(3, key.rate + 0.0).bind(4, to_int(key.run));
  Trace out;
  const std::string& label = impl_->db.label();
  while (s.step())
    out.push_back({to_count(s.int64(0), label, "steps.step"), s.real(1), s.real(2),
                   s.optional_real(3), s.optional_real(4),
                   s.is_null(5) ? LockCause::none : parse_lock_cause(s.text(5)), s.real(6),
                   s.real(7), to_count(s.int64(8), label, "steps.agenda")});
  return out;
}

bool Store::has_traces() const {
  sql::Statement s(impl_->db, "SELECT EXISTS (SELECT 1 FROM steps)");
  s.step();
  return s.int64(0) != 0;
}

std::string Store::integrity_check() const {
  sql::Statement s(impl_->db, "PRAGMA integrity_check");
  std::string out;
  while (s.step()) {
    if (!out.empty()) out += '\n';
    out += s.text(0);
  }
  return out;
}

std::string world_name(const ExperimentRecord& record) {
  const nlohmann::json parameters = nlohmann::json::parse(record.parameters, nullptr, false);
  if (!parameters.is_object() || !parameters.contains("world")) return "";
  const nlohmann::json& world = parameters["world"];
  return world.is_string() ? world.get<std::string>() : world.dump();
}

bool same_result(const sim::RunResult& a, const sim::RunResult& b) {
  return a.method == b.method && a.rate == b.rate && a.run == b.run && a.seed == b.seed &&
         a.world_seed == b.world_seed && a.success == b.success && a.steps == b.steps &&
         a.locked_no_action == b.locked_no_action && a.locked_blocked == b.locked_blocked &&
         a.agenda_mean == b.agenda_mean && a.agenda_max == b.agenda_max &&
         a.smoothness == b.smoothness && a.clearance_min == b.clearance_min;
}

}  // namespace intervote::experiment
