#include "input.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <system_error>

#include "intervote/error.hpp"

namespace intervote::cli {

namespace {
constexpr std::size_t kMaxInput = std::size_t{kMaxInputMiB} << 20;

[[noreturn]] void too_large(const std::string& name) {
  throw LimitError(name + ": input larger than the limit of " + std::to_string(kMaxInputMiB) +
                   " MiB");
}

std::string read_stream(std::istream& in, const std::string& name) {
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    if (text.size() + static_cast<std::size_t>(in.gcount()) > kMaxInput) too_large(name);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(name, "cannot read");
  return text;
}
}  // namespace

std::string read_input(const std::string& path) {
  if (path == "-") return read_stream(std::cin, "<stdin>");
  // A regular file is measured before a byte is read, so a huge one costs nothing.
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxInput) too_large(path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  return read_stream(in, path);
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out << text;
  if (out) out.close();
  if (!out) throw InputError(path, "cannot write file");
}

}  // namespace intervote::cli
