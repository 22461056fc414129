#include "exit_status.hpp"

#include <new>
#include <ostream>

#include "intervote/error.hpp"

namespace intervote::cli {

int report_error(const std::exception_ptr& error, std::ostream& out) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    out << "intervote: " << e.what() << '\n';
    return 2;
  } catch (const LimitError& e) {
    out << "intervote: " << e.what() << '\n';
    return 3;
  } catch (const std::bad_alloc&) {
    out << "intervote: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    out << "intervote: internal error: " << e.what() << '\n';
    return 1;
  } catch (...) {
    out << "intervote: internal error: an exception that is not a std::exception\n";
    return 1;
  }
}

}  // namespace intervote::cli
