#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/parameters.hpp"
#include "intervote/pipeline/behavior.hpp"

namespace intervote {

// A non-voting way to turn concurrent behaviours into one action: the baselines the paper asks
// to compare with (§5). It sees what the vote sees — each behaviour's proposals (first proposal:
// its wish) and restrictions — and returns an action every restriction admits, or nullopt (a
// locked decision). Set as Options::baseline ("baseline" in scenarios and methods);
// docs/methods.md gives each one's definition and source.
class Arbiter {
 public:
  virtual ~Arbiter() = default;
  virtual std::string_view name() const = 0;
  // The arbiter's parameters as its constructor took them (e.g. slots = 32), by the names a
  // registry builds it from; none by default.
  virtual Parameters parameters() const { return {}; }
  virtual std::optional<Point> decide(const std::shared_ptr<const Domain>& domain,
                                      const std::vector<Behavior>& behaviors,
                                      const std::optional<Point>& current) const = 0;
};

}  // namespace intervote
