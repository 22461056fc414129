#pragma once

#include <cstddef>
#include <string>

namespace intervote::cli {

// Largest input file read, in MiB: a scenario with a million restrictions takes about 40.
inline constexpr std::size_t kMaxInputMiB = 256;

// The text of FILE, or of standard input for "-". Input over kMaxInputMiB is refused with a
// LimitError naming the file (a regular file by its size, before reading), so a huge input fails
// fast instead of exhausting memory. Other failures are InputErrors naming the file.
std::string read_input(const std::string& path);

// Writes `text` to the file at `path` (replacing it); an InputError naming the file when it
// cannot be written.
void write_file(const std::string& path, const std::string& text);

}  // namespace intervote::cli
