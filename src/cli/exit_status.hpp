#pragma once

#include <exception>
#include <iosfwd>

namespace intervote::cli {

// Writes the error's line ("intervote: ...", "intervote: internal error: ..." for one the
// program did not foresee) to `out` and returns the exit status it means: 2 invalid input,
// 3 a documented limit or out of memory, 1 anything else (main.cpp lists them).
int report_error(const std::exception_ptr& error, std::ostream& out);

}  // namespace intervote::cli
