#pragma once
// Every error code the service hands out, in one table: the code (a stable id clients switch on),
// where it comes from, the HTTP status it is sent with (0 for the outcome of a job, which is
// stored in its result rather than sent as a refusal) and what it means. The daemon takes a
// refusal's status from here, docs/api.md's error table lists exactly these rows, and the tests
// check that every code the spec layer or the daemon emits is one of them.
#include <optional>
#include <string_view>
#include <vector>

namespace ghostflow::wire {

enum class ErrorSource {
  request,  // the HTTP request itself: its body, target or method
  spec,     // the job spec (422, with a JSON path)
  server,   // this daemon's limits and state
  job,      // how a job ended (its result's error)
  warning,  // something a finished result should say about itself (its result's warnings)
};

struct ErrorCode {
  std::string_view code;
  ErrorSource source;
  int http_status;  // 0: a job outcome or warning, never a response status
  std::string_view meaning;
};

const std::vector<ErrorCode>& error_codes();
const ErrorCode* find_error_code(std::string_view code);
// The status a refusal with this code is sent with; throws std::logic_error for a code that is
// not in the table (a bug: every code is declared here).
int http_status_of(std::string_view code);
const char* to_string(ErrorSource s);

}  // namespace ghostflow::wire
