#include "json_input.hpp"

#include <cstdio>

namespace ghostflow::spec {

namespace {

using json = nlohmann::json;

// Thrown from inside the parser callback: it unwinds the parse before the value is built.
struct LimitReached {
  std::string message;
};

bool contains(const char* text, const char* part) { return std::string_view(text).find(part) != std::string_view::npos; }

JsonInputError syntax_error(std::string_view text, std::string_view subject, const json::parse_error& e) {
  // e.byte counts from 1 and points just past the offending character.
  const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
  // The library's text only classifies the problem; it is never passed on.
  std::string what;
  if (contains(e.what(), "UTF-8") || contains(e.what(), "surrogate") || contains(e.what(), "\\u"))
    what = "is not valid UTF-8 text (or has an invalid \\u escape) at byte " + std::to_string(at);
  else if (at >= text.size())
    what = "ends before the JSON value is complete (" + std::to_string(text.size()) + " bytes)";
  else
    what = "is not valid JSON at byte " + std::to_string(at) + ", near '" + quote_excerpt(text, at) + "'";
  return {"malformed_json", std::string(subject) + " " + what};
}

}  // namespace

std::string quote_excerpt(std::string_view text, std::size_t offset, std::size_t max_bytes) {
  std::string out;
  for (std::size_t i = offset; i < text.size() && i < offset + max_bytes; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += char(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  return out;
}

std::variant<json, JsonInputError> parse_json_input(std::string_view text, std::string_view subject,
                                                   const JsonLimits& limits) {
  std::size_t values = 0;
  const json::parser_callback_t guard = [&](int depth, json::parse_event_t event, json&) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        // `depth` is the level of the container being opened (0 for the document itself).
        if (depth >= limits.max_depth)
          throw LimitReached{"nests objects and arrays more than " + std::to_string(limits.max_depth) +
                             " levels deep (the limit)"};
        [[fallthrough]];
      case json::parse_event_t::value:
        if (++values > limits.max_values)
          throw LimitReached{"holds more than " + std::to_string(limits.max_values) + " values (the limit)"};
        break;
      default: break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), guard);
  } catch (const LimitReached& e) {
    return JsonInputError{"json_too_complex", std::string(subject) + " " + e.message};
  } catch (const json::parse_error& e) {
    return syntax_error(text, subject, e);
  } catch (const json::out_of_range&) {
    // The only range error of the parser: a number beyond a double (1e999).
    return JsonInputError{"malformed_json",
                          std::string(subject) + " holds a number too large for a double (beyond about 1.8e308)"};
  } catch (const json::exception&) {
    return JsonInputError{"malformed_json", std::string(subject) + " is not valid JSON"};
  }
}

}  // namespace ghostflow::spec
