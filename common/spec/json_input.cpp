#include "json_input.hpp"

#include "field_reader.hpp"

#include <cstdio>
#include <set>
#include <vector>

namespace ghostflow::spec {

namespace {

using json = nlohmann::json;

// Thrown from inside the parser callback: it unwinds the parse before the value is built.
struct LimitReached {
  std::string message;
};

// Thrown when an object names a key twice: JSON allows it (RFC 8259: names SHOULD be unique) and
// nlohmann keeps the last, so {"grid": 9999, ..., "grid": 16} would quietly run on 16. A request
// with a doubled key is ambiguous, and refused.
struct DuplicateKey {
  std::string key;
  std::string where;  // JSON pointer of the object
};

// The containers open while parsing, innermost last: an object's keys so far and the key being
// read, an array's element count, so that a doubled key is caught and named by its pointer. The
// depth limit bounds the stack; the key sets hold at most the body's own keys.
class OpenContainers {
 public:
  void enter(bool object) {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
    frames_.push_back({object, {}, {}, 0});
  }
  // False if the innermost object already has this key.
  bool key(const std::string& k) {
    frames_.back().key = k;
    return frames_.back().keys.insert(k).second;
  }
  void element_done() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }
  void leave() {
    if (!frames_.empty()) frames_.pop_back();
  }
  // The innermost object's pointer, for the message.
  std::string pointer() const {
    std::string p;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      p = f.object ? child_path(p, f.key) : p + "/" + std::to_string(f.index - 1);
    }
    return p;
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;
    std::size_t index;
  };
  std::vector<Frame> frames_;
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
  OpenContainers open;
  const json::parser_callback_t guard = [&](int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        // `depth` is the level of the container being opened (0 for the document itself).
        if (depth >= limits.max_depth)
          throw LimitReached{"nests objects and arrays more than " + std::to_string(limits.max_depth) +
                             " levels deep (the limit)"};
        if (++values > limits.max_values)
          throw LimitReached{"holds more than " + std::to_string(limits.max_values) + " values (the limit)"};
        open.enter(event == json::parse_event_t::object_start);
        break;
      case json::parse_event_t::key:
        if (!open.key(parsed.get_ref<const std::string&>()))
          throw DuplicateKey{parsed.get<std::string>(), open.pointer()};
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end: open.leave(); break;
      case json::parse_event_t::value:
        if (++values > limits.max_values)
          throw LimitReached{"holds more than " + std::to_string(limits.max_values) + " values (the limit)"};
        open.element_done();
        break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), guard);
  } catch (const LimitReached& e) {
    return JsonInputError{"json_too_complex", std::string(subject) + " " + e.message};
  } catch (const DuplicateKey& e) {
    return JsonInputError{"malformed_json",
                          std::string(subject) + " has the key \"" + quote_excerpt(e.key, 0, 64) +
                              "\" twice in the object at " + (e.where.empty() ? "the top level" : e.where) +
                              ": keys must be unique (a parser would silently keep one of them)"};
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
