#pragma once

#include <string>

#include "intervote/io/registry.hpp"

namespace intervote::cli {

// "Title:\n" and the body: a section of a subcommand's --help footer.
std::string section(const std::string& title, const std::string& body);
// The registry's voting rules, point selectors, baselines and restriction kinds, one line each
// with its parameters: what `decide --help` lists.
std::string kinds_help(const Registry& registry);

}  // namespace intervote::cli
