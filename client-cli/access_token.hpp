#pragma once
// The bearer token the client sends (Authorization: Bearer ...): GHOSTFLOW_TOKEN, read from the
// environment only, never from the command line, where every user of the machine could read it
// in the process list.
#include <optional>
#include <stdexcept>
#include <string>

namespace ghostflow::cli {

inline constexpr const char* token_variable = "GHOSTFLOW_TOKEN";

// Thrown for a value that cannot be a token (a space, a control character): sent as is it would
// break the request's headers.
struct TokenError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// `value`: the variable's value, nullptr when unset. Surrounding whitespace (a newline from a
// file) is dropped; an unset or empty variable is no token.
std::optional<std::string> access_token_from(const char* value);

}  // namespace ghostflow::cli
