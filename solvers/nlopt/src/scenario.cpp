#include "intervote/nlopt/scenario.hpp"

#include "intervote/io/json_input.hpp"
#include "intervote/nlopt/consensus.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"

namespace intervote::nlopt {

void add_nlopt_restrictions(ScenarioReader& reader) {
  reader.add_restriction_kind(
      "where",
      [](const std::shared_ptr<const Domain>& d, const nlohmann::json& spec, bool keep,
         const std::string& field) -> RestrictionPtr {
        const std::string text = json_in::string(spec, field);
        return PredicateRestriction::from_expression(
            d, text, keep ? PredicateRestriction::Mode::keep : PredicateRestriction::Mode::forbid,
            field);
      });
}

void add_nlopt_selectors(ScenarioReader& reader) {
  reader.add_point_selector("consensus", [](const SelectOptions&, const std::string&) {
    return std::make_shared<const ConsensusSelector>();
  });
}

}  // namespace intervote::nlopt
