#pragma once
// What a person reads when a command fails, and the exit status that goes with it: the daemon's
// message with the JSON path it points at, or what to do when there is no daemon to answer.
#include <exception>
#include <ostream>

namespace ghostflow::cli {

// Writes the report of `e` (rethrown inside) to `err` and returns the exit status.
int report_error(std::exception_ptr e, std::ostream& err);

}  // namespace ghostflow::cli
