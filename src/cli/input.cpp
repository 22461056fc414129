#include "input.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>

#include "intervote/error.hpp"

namespace intervote::cli {

namespace {
constexpr std::size_t kMaxInput = std::size_t{256} << 20;

std::string read_stream(std::istream& in, const std::string& name) {
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInput) throw InputError(name, "input larger than 256 MiB");
  }
  if (in.bad()) throw InputError(name, "cannot read");
  return text;
}
}  // namespace

std::string read_input(const std::string& path) {
  if (path == "-") return read_stream(std::cin, "<stdin>");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  return read_stream(in, path);
}

}  // namespace intervote::cli
