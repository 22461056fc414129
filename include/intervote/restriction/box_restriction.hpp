#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "intervote/restriction/distances.hpp"
#include "intervote/restriction/restriction.hpp"
#include "intervote/restriction/separator.hpp"

namespace intervote {

// Keep a box (F = the box) or forbid one (R = the box). A component the restriction does not
// name spans the whole domain, so a one-component box is the paper's Table 1.
class BoxRestriction final : public Restriction, public Distances, public Separator {
 public:
  using Mode = RestrictionMode;

  BoxRestriction(std::shared_ptr<const Domain> domain, Box box, Mode mode);

  // Builds from named bounds as the user writes them ([350, 10] is an arc); bounds may reach
  // past the domain. Throws InputError naming `field`.
  static std::shared_ptr<BoxRestriction> from_bounds(
      std::shared_ptr<const Domain> domain,
      const std::vector<std::pair<std::string, Interval>>& bounds, Mode mode,
      const std::string& field = "restriction");

  const Box& box() const { return form_.box; }
  Mode mode() const { return form_.mode; }

  std::string_view kind() const override { return "box"; }
  RegionPtr apply(const RegionPtr& region) const override;
  bool admits(const Point& x) const override;
  Verdict classify(const Box& b) const override;
  const BoxForm* as_box() const override { return &form_; }
  const Distances* distances() const override { return this; }
  const Separator* separator() const override { return this; }
  double clearance(const Domain& d, const Point& x) const override;
  double violation(const Domain& d, const Point& x) const override;
  // Exact: the box algebra's b ∩ box and cl(b \ box), a paving under a box restriction (a paved
  // region kept or forbidden a box) is cut exactly where the box algebra would cut it.
  void separate(const Box& b, BoxList& outer, BoxList& inner) const override;

 private:
  std::shared_ptr<const Domain> domain_;
  BoxForm form_;
};

}  // namespace intervote
