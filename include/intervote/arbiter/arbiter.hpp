#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/pipeline/behavior.hpp"

namespace intervote {

// A non-voting way to turn concurrent behaviours into one action: the baselines the paper asks
// to compare with (§5). It sees what the vote sees — each behaviour's proposals (first proposal:
// its wish) and restrictions — and returns an action every restriction admits, or nullopt (a
// locked decision). Selected by Options::baseline ("baseline" in scenarios and methods);
// docs/methods.md gives each one's definition and source.
class Arbiter {
 public:
  virtual ~Arbiter() = default;
  virtual std::string_view name() const = 0;
  virtual std::optional<Point> decide(const std::shared_ptr<const Domain>& domain,
                                      const std::vector<Behavior>& behaviors,
                                      const std::optional<Point>& current) const = 0;
};

// priority | fusion | context-steering | damn; throws InputError on `field` if unknown.
std::unique_ptr<Arbiter> make_arbiter(std::string_view name, const std::string& field = "baseline");
std::vector<std::string_view> arbiter_names();

}  // namespace intervote
