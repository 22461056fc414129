#include "intervote/draw/replay_page.hpp"

namespace intervote::draw {

std::string replay_html(const ReplayRun&) {
  return {};
}

}  // namespace intervote::draw
