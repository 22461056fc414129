#pragma once

#include <string>

namespace intervote::cli {

// The text of FILE, or of standard input for "-". Files over 256 MiB are refused, so a huge
// input fails fast instead of exhausting memory. Throws InputError naming the file.
std::string read_input(const std::string& path);

}  // namespace intervote::cli
