// The recorded paper workload: real decision inputs of the default experiment (the simulator's
// behaviours, current action and seed at each step, per method), written by
// `intervote_record_workload` to benchmarks/data/paper-workload.json and replayed by
// `intervote_bench_workload`. Format and provenance: docs/benchmarks.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "intervote/error.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/behavior.hpp"
#include "intervote/restriction/box_restriction.hpp"

namespace intervote::bench {

inline constexpr const char* kWorkloadFormat = "intervote-workload/1";

// One decision as the simulator made it, with what it gave (to check a replay against).
struct RecordedDecision {
  double rate = 0;
  std::size_t run = 0;
  std::size_t step = 0;
  std::uint64_t seed = 0;
  std::optional<Point> current;
  std::vector<Behavior> behaviors;
  std::size_t agenda = 0;       // the recorded decision's agenda size
  std::optional<Point> action;  // and its action
};

struct Workload {
  std::shared_ptr<const Domain> domain;
  nlohmann::json source;  // how it was recorded
  std::map<std::string, std::vector<RecordedDecision>, std::less<>> methods;
};

// ---- Writing: the scenario format (docs/scenario-format.md), box restrictions only.

inline nlohmann::json bounds_json(const Domain& d, const Box& box, const Flags* indifferent) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (indifferent && (*indifferent)[i]) continue;
    j[d[i].name] = {box[i].lo, box[i].hi};
  }
  return j;
}

inline nlohmann::json point_json(const Domain& d, const Point& p) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < d.size(); ++i)
    j[d[i].name] = p[i];
  return j;
}

inline nlohmann::json behavior_json(const Domain& d, const Behavior& b) {
  nlohmann::json j{{"name", b.name}};
  nlohmann::json propose = nlohmann::json::array();
  for (const Alternative& a : b.proposals)
    propose.push_back(bounds_json(d, a.box, &a.indifferent));
  j["propose"] = std::move(propose);
  nlohmann::json restrict = nlohmann::json::array();
  for (const RestrictionPtr& r : b.restrictions) {
    const BoxForm* box = r->as_box();
    if (!box)
      throw InputError("restrict", "the workload records box restrictions only, not '" +
                                       std::string(r->kind()) + "'");
    const char* mode = box->mode == RestrictionMode::keep ? "keep" : "forbid";
    restrict.push_back({{mode, {{"box", bounds_json(d, box->box, nullptr)}}}});
  }
  if (!restrict.empty()) j["restrict"] = std::move(restrict);
  return j;
}

inline nlohmann::json domain_json(const Domain& d) {
  nlohmann::json j = nlohmann::json::array();
  for (std::size_t i = 0; i < d.size(); ++i)
    j.push_back(
        {{"name", d[i].name}, {"min", d[i].min}, {"max", d[i].max}, {"circular", d[i].circular}});
  return j;
}

// ---- Reading: each decision through ScenarioReader, as a scenario file would be.

inline Workload read_workload(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the workload file");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str());
  if (j.value("format", "") != kWorkloadFormat)
    throw InputError(path, std::string("is not a workload file (format ") + kWorkloadFormat + ")");
  const ScenarioReader reader;
  Workload w;
  w.source = j["source"];
  auto point = [&](const nlohmann::json& p) -> std::optional<Point> {
    if (p.is_null()) return std::nullopt;
    Point x(w.domain->size());
    for (std::size_t i = 0; i < w.domain->size(); ++i)
      x[i] = p.at((*w.domain)[i].name).get<double>();
    return x;
  };
  for (const auto& [method, decisions] : j.at("methods").items()) {
    std::vector<RecordedDecision>& out = w.methods[method];
    for (const nlohmann::json& r : decisions) {
      Scenario s = reader.read({{"domain", j.at("domain")},
                                {"current", r.at("current")},
                                {"behaviors", r.at("behaviors")}});
      if (!w.domain) w.domain = s.domain;
      RecordedDecision d;
      d.rate = r.at("rate").get<double>();
      d.run = r.at("run").get<std::size_t>();
      d.step = r.at("step").get<std::size_t>();
      d.seed = r.at("seed").get<std::uint64_t>();
      d.current = s.current;
      d.behaviors = std::move(s.behaviors);
      // One domain object for all, so the selectors of one method serve every decision.
      for (Behavior& b : d.behaviors)
        for (RestrictionPtr& rp : b.restrictions)
          if (const BoxForm* box = rp->as_box())
            rp = std::make_shared<BoxRestriction>(w.domain, box->box, box->mode);
      d.agenda = r.at("agenda").get<std::size_t>();
      d.action = point(r.at("action"));
      out.push_back(std::move(d));
    }
  }
  return w;
}

}  // namespace intervote::bench
