#pragma once
// Untrusted JSON text -> a JSON value, with the size of what is built bounded while parsing. A
// request body of at most --max-body bytes can still describe a structure that is dangerous to
// build or to walk: 450,000 nested arrays fit in 900 KB and every recursive copy, dump or
// destructor of them overflows the stack. nlohmann's parser is iterative; its callback sees each
// value as it starts, so the limits refuse the document before anything deeper or larger exists.
//
// Errors are ours, never the library's text: a stable code, a message for a person with the byte
// offset, and nothing of the input that is not printable ASCII.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>

namespace ghostflow::spec {

struct JsonLimits {
  // Nesting of objects and arrays. A job is 4 deep; sweep values and a future capsules array add
  // two or three levels. 32 leaves room and keeps every recursive walk far from the stack's end.
  int max_depth = 32;
  // Values of any kind (objects, arrays, strings, numbers, ...). A job has about a hundred; a
  // sweep of 256 children a few hundred more. This bounds the memory the parse can take to a few
  // MiB whatever the body holds (each value costs 16 bytes plus its container's node).
  std::size_t max_values = 100'000;
};

struct JsonInputError {
  std::string code;     // "malformed_json" (syntax, encoding, number overflow) or "json_too_complex"
  std::string message;  // says what and where: "... at byte 123"
};

// Parses `text` (UTF-8, RFC 8259) within `limits`. `subject` begins every message ("the request
// body is not valid JSON at byte 12, near ...").
std::variant<nlohmann::json, JsonInputError> parse_json_input(std::string_view text,
                                                              std::string_view subject = "the request body",
                                                              const JsonLimits& limits = {});

// Up to `max_bytes` of `text` from `offset`, printable ASCII kept and every other byte as \xNN,
// so that a message can quote untrusted input safely.
std::string quote_excerpt(std::string_view text, std::size_t offset, std::size_t max_bytes = 24);

}  // namespace ghostflow::spec
