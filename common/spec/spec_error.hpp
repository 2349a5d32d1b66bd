#pragma once
// What is wrong with a job spec, and where. Every error names the JSON pointer of the value it is
// about ("/capsule/membrane/G", "/outputs/series/2"), a stable machine-readable code and a message
// for a person, so a client can underline the field and a script can switch on the code.
#include <cstddef>
#include <exception>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::spec {

// At most this many errors are reported for one job; the next one becomes a single
// "too_many_errors" entry and the rest are dropped, so a hostile job cannot make the error list
// (and the response) grow with its size.
inline constexpr std::size_t max_reported_errors = 100;

struct SpecError {
  std::string path;     // JSON pointer; "" is the whole document
  std::string code;     // stable id: "unknown_field", "out_of_range", "missing_field", ...
  std::string message;  // says what is wrong and, where it can, what to do
};

// Appends `e` to `errors` unless max_reported_errors are already there (see above).
inline void report(std::vector<SpecError>& errors, SpecError e) {
  if (errors.size() < max_reported_errors) {
    errors.push_back(std::move(e));
  } else if (errors.size() == max_reported_errors) {
    // Built in steps: GCC 12 warns falsely (-Wrestrict) on "literal" + std::to_string(...).
    std::string message = "more than ";
    message += std::to_string(max_reported_errors);
    message += " errors; fix these and submit again";
    errors.push_back({"", "too_many_errors", std::move(message)});
  }
}

// Thrown by parse_job with every error found, not just the first: a user fixes them in one go.
class SpecException : public std::exception {
 public:
  explicit SpecException(std::vector<SpecError> errors) : errors_(std::move(errors)) {
    if (errors_.size() > max_reported_errors + 1) errors_.resize(max_reported_errors + 1);
    for (const auto& e : errors_) {
      if (!what_.empty()) what_ += '\n';
      what_ += (e.path.empty() ? std::string("/") : e.path) + ": " + e.message + " [" + e.code + "]";
    }
  }
  const std::vector<SpecError>& errors() const noexcept { return errors_; }
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::vector<SpecError> errors_;
  std::string what_;
};

}  // namespace ghostflow::spec
