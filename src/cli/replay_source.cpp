#include "replay_source.hpp"

#include <sqlite3.h>

#include <charconv>
#include <map>
#include <memory>

#include "intervote/builtins.hpp"
#include "intervote/error.hpp"

namespace intervote::cli {

namespace {

using Db = std::unique_ptr<sqlite3, decltype(&sqlite3_close)>;
using Statement = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

// A query's row with its columns by name: columns added to a table later do not disturb it.
class Row {
 public:
  explicit Row(sqlite3_stmt* s) : s_(s) {
    for (int c = 0; c < sqlite3_column_count(s); ++c)
      index_[sqlite3_column_name(s, c)] = c;
  }
  int column(const std::string& name) const {
    const auto it = index_.find(name);
    if (it == index_.end()) throw InputError(name, "no such column in the database");
    return it->second;
  }
  bool null(const std::string& name) const {
    return sqlite3_column_type(s_, column(name)) == SQLITE_NULL;
  }
  double real(const std::string& name) const { return sqlite3_column_double(s_, column(name)); }
  std::int64_t integer(const std::string& name) const {
    return sqlite3_column_int64(s_, column(name));
  }
  std::string text(const std::string& name) const {
    const unsigned char* t = sqlite3_column_text(s_, column(name));
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  sqlite3_stmt* s_;
  std::map<std::string, int> index_;
};

Statement prepare(sqlite3* db, const std::string& file, const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) {
    sqlite3_finalize(s);
    throw InputError(file,
                     std::string("not an intervote results database (") + sqlite3_errmsg(db) + ")");
  }
  return {s, &sqlite3_finalize};
}

std::uint64_t seed_of(const std::string& text, const std::string& field) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc{} || r.ptr != text.data() + text.size())
    throw InputError(field, "'" + text + "' is not a seed");
  return v;
}

}  // namespace

StoredRun read_stored_run(const std::string& file, std::int64_t id) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  Db db(raw, &sqlite3_close);
  if (rc != SQLITE_OK) throw InputError(file, "cannot open the database");
  StoredRun out;
  {
    Statement s = prepare(db.get(), file,
                          "SELECT runs.*, experiments.parameters AS parameters FROM runs "
                          "JOIN experiments ON experiments.id = runs.experiment WHERE runs.id = ?");
    sqlite3_bind_int64(s.get(), 1, id);
    const int step = sqlite3_step(s.get());
    if (step != SQLITE_ROW) {
      if (step != SQLITE_DONE) throw InputError(file, "cannot read the runs table");
      Statement n = prepare(db.get(), file, "SELECT count(*), min(id), max(id) FROM runs");
      sqlite3_step(n.get());
      const std::int64_t count = sqlite3_column_int64(n.get(), 0);
      throw InputError(
          "--run", "no run " + std::to_string(id) + " in " + file +
                       (count == 0 ? " (it holds no runs)"
                                   : " (its runs have ids " +
                                         std::to_string(sqlite3_column_int64(n.get(), 1)) + " to " +
                                         std::to_string(sqlite3_column_int64(n.get(), 2)) + ")"));
    }
    const Row row(s.get());
    out.id = id;
    out.experiment = row.integer("experiment");
    out.method = row.text("method");
    out.rate = row.real("rate");
    out.run = static_cast<std::size_t>(row.integer("run"));
    out.seed = seed_of(row.text("seed"), "runs.seed");
    out.world_seed = seed_of(row.text("world_seed"), "runs.world_seed");
    try {
      out.parameters = nlohmann::json::parse(row.text("parameters"));
    } catch (const nlohmann::json::exception&) {
      throw InputError("experiments.parameters", "not JSON");
    }
  }
  Statement s = prepare(db.get(), file, "SELECT * FROM steps WHERE run = ? ORDER BY step");
  sqlite3_bind_int64(s.get(), 1, id);
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    const Row row(s.get());
    StoredStep st;
    st.step = static_cast<std::size_t>(row.integer("step"));
    st.x = row.real("x");
    st.y = row.real("y");
    if (!row.null("speed")) st.speed = row.real("speed");
    if (!row.null("heading")) st.heading = row.real("heading");
    if (!row.null("lock")) st.lock = row.text("lock");
    out.steps.push_back(std::move(st));
  }
  if (out.steps.empty())
    throw InputError("--run", "run " + std::to_string(id) + " of " + file +
                                  " has no trace (run the experiment with --trace)");
  return out;
}

RunSetup run_setup(const StoredRun& run) {
  const nlohmann::json& p = run.parameters;
  if (!p.is_object() || !p.contains("sim") || !p.contains("methods") || !p["methods"].is_array())
    throw InputError("experiments.parameters", "expected {\"sim\", \"methods\", ...}");
  RunSetup s{sim::read_sim_config(p["sim"], "experiments.parameters.sim"), {}};
  sim::validate(s.config, "experiments.parameters.sim");
  // The method as the experiment defined it (its stored definition, not today's built-in).
  const ScenarioReader reader(builtin_registry());
  for (const nlohmann::json& m : p["methods"])
    if (m.is_object() && m.value("name", "") == run.method) {
      s.method = sim::read_method(m, "experiments.parameters.methods", reader);
      sim::require_available(s.method);
      return s;
    }
  throw InputError("experiments.parameters.methods", "no method '" + run.method + "'");
}

sim::Episode rerun(const StoredRun& run, const RunSetup& setup) {
  return sim::Episode(setup.config, setup.method, run.rate,
                      sim::RunSeeds{run.world_seed, run.seed});
}

}  // namespace intervote::cli
