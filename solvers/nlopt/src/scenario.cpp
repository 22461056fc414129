#include "intervote/nlopt/scenario.hpp"

#include "intervote/io/json_input.hpp"
#include "intervote/nlopt/consensus.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"

namespace intervote::nlopt {

void register_kinds(Registry& registry) {
  registry.restrictions.add(
      {"where",
       "a predicate string over the component names, e.g. \"speed * tan(heading * _pi / 180) < "
       "10\" (paved, certified)",
       {},
       [](const std::shared_ptr<const Domain>& d, const nlohmann::json& spec, bool keep,
          const std::string& field) -> RestrictionPtr {
         const std::string text = json_in::string(spec, field);
         return PredicateRestriction::from_expression(
             d, text, keep ? PredicateRestriction::Mode::keep : PredicateRestriction::Mode::forbid,
             field);
       }});
  registry.selectors.add({"consensus",
                          "the region's point minimising the sum of the behaviours' normalised "
                          "distances to their proposals (NLopt)",
                          {},
                          [](const Parameters&) -> std::shared_ptr<const PointSelector> {
                            return std::make_shared<const ConsensusSelector>();
                          }});
}

}  // namespace intervote::nlopt
