#pragma once
// What is wrong with a job spec, and where. Every error names the JSON pointer of the value it is
// about ("/capsule/membrane/G", "/outputs/series/2"), a stable machine-readable code and a message
// for a person, so a client can underline the field and a script can switch on the code.
#include <exception>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::spec {

struct SpecError {
  std::string path;     // JSON pointer; "" is the whole document
  std::string code;     // stable id: "unknown_field", "out_of_range", "missing_field", ...
  std::string message;  // says what is wrong and, where it can, what to do
};

// Thrown by parse_job with every error found, not just the first: a user fixes them in one go.
class SpecException : public std::exception {
 public:
  explicit SpecException(std::vector<SpecError> errors) : errors_(std::move(errors)) {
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
