#include "intervote/experiment/csv_export.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "intervote/error.hpp"

namespace intervote::experiment {

namespace {

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

// RFC 4180: quote a field that holds a separator, a quote or a line break.
std::string field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

// An empty field for NULL.
std::string nullable(const std::optional<double>& v) {
  return v ? number(*v) : std::string();
}

}  // namespace

void write_runs_csv(const Store& store, std::ostream& out) {
  out << "experiment,experiment_seed,world,method,rate,run,seed,world_seed,success,steps,"
         "locked_no_action,locked_blocked,decision_us_mean,decision_us_median,decision_us_max,"
         "decision_cpu_us_mean,decision_cpu_us_median,decision_cpu_us_max,agenda_mean,"
         "agenda_max,smoothness,clearance_min\n";
  for (const ExperimentRecord& e : store.experiments()) {
    const std::string world = field(world_name(e));
    for (const sim::RunResult& r : store.runs(e.id))
      out << e.id << ',' << e.seed << ',' << world << ',' << field(r.method) << ','
          << number(r.rate) << ',' << r.run << ',' << r.seed << ',' << r.world_seed << ','
          << (r.success ? 1 : 0) << ',' << r.steps << ',' << r.locked_no_action << ','
          << r.locked_blocked << ',' << number(r.decision_us_mean) << ','
          << number(r.decision_us_median) << ',' << number(r.decision_us_max) << ','
          << number(r.decision_cpu_us_mean) << ',' << number(r.decision_cpu_us_median) << ','
          << number(r.decision_cpu_us_max) << ',' << number(r.agenda_mean) << ',' << r.agenda_max
          << ',' << nullable(r.smoothness) << ',' << nullable(r.clearance_min) << '\n';
  }
}

void write_experiments_csv(const Store& store, std::ostream& out) {
  out << "experiment,seed,world,version,host,date,parameters\n";
  for (const ExperimentRecord& e : store.experiments())
    out << e.id << ',' << e.seed << ',' << field(world_name(e)) << ',' << field(e.version) << ','
        << field(e.host) << ',' << field(e.date) << ',' << field(e.parameters) << '\n';
}

void write_steps_csv(const Store& store, std::ostream& out) {
  out << "experiment,method,rate,run,step,x,y,speed,heading,lock,decision_us,decision_cpu_us,"
         "agenda\n";
  for (const ExperimentRecord& e : store.experiments())
    for (const sim::RunResult& r : store.runs(e.id))
      for (const StepRow& s : store.trace(e.id, {r.method, r.rate, r.run}))
        out << e.id << ',' << field(r.method) << ',' << number(r.rate) << ',' << r.run << ','
            << s.step << ',' << number(s.x) << ',' << number(s.y) << ',' << nullable(s.speed) << ','
            << nullable(s.heading) << ',' << to_string(s.lock) << ',' << number(s.decision_us)
            << ',' << number(s.decision_cpu_us) << ',' << s.agenda << '\n';
}

std::vector<std::filesystem::path> export_csv(const std::filesystem::path& database,
                                              const std::filesystem::path& directory) {
  const Store store(database, Store::Options{Store::Access::read_only});
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw InputError(directory.string(), "cannot create the directory: " + ec.message());

  std::vector<std::filesystem::path> written;
  const auto write = [&](const char* name, void (*writer)(const Store&, std::ostream&)) {
    const std::filesystem::path file = directory / name;
    const std::filesystem::path partial = directory / (std::string(name) + ".partial");
    {
      std::ofstream out(partial, std::ios::binary | std::ios::trunc);
      if (!out) throw InputError(partial.string(), "cannot write");
      writer(store, out);
      out.flush();
      if (!out) throw InputError(partial.string(), "write failed");
    }
    std::filesystem::rename(partial, file);  // whole or not at all
    written.push_back(file);
  };
  write("experiments.csv", write_experiments_csv);
  write("runs.csv", write_runs_csv);
  if (store.has_traces()) write("steps.csv", write_steps_csv);
  return written;
}

}  // namespace intervote::experiment
