#include "help.hpp"

namespace intervote::cli {

std::string section(const std::string& title, const std::string& body) {
  return title + ":\n" + body;
}

std::string kinds_help(const Registry& r) {
  return section("Voting rules (vote.rule) [parameters = default]", r.rules.help()) + "\n" +
         section("Point selectors (select.method)", r.selectors.help()) + "\n" +
         section("Baselines (baseline)", r.arbiters.help()) + "\n" +
         section("Restriction kinds ({\"keep\"|\"forbid\": {KIND: spec}}) [spec keys]",
                 r.restrictions.help());
}

}  // namespace intervote::cli
