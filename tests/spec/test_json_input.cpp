// Untrusted JSON text is parsed within limits: nothing deeper or larger than the limits is ever
// built, and every refusal is our code and message with a byte offset, never the library's text.
#include "spec/json_input.hpp"

#include <catch2/catch.hpp>

#include <string>

using ghostflow::spec::JsonInputError;
using ghostflow::spec::JsonLimits;
using ghostflow::spec::parse_json_input;
using ghostflow::spec::quote_excerpt;
using json = nlohmann::json;

namespace {

JsonInputError refusal(const std::string& text, const JsonLimits& limits = {}) {
  auto r = parse_json_input(text, "the body", limits);
  INFO(text.substr(0, 80));
  REQUIRE(std::holds_alternative<JsonInputError>(r));
  const auto e = std::get<JsonInputError>(r);
  INFO(e.message);
  // Never the library's own text, which names its exception types and ids.
  CHECK(e.message.find("json.exception") == std::string::npos);
  CHECK(e.message.rfind("the body ", 0) == 0);
  return e;
}

std::string nested(std::size_t levels) { return std::string(levels, '[') + std::string(levels, ']'); }

}  // namespace

TEST_CASE("a 900 KB body of 450,000 nested arrays is refused while parsing, not built", "[spec][json_input]") {
  const JsonInputError e = refusal(nested(450'000));
  CHECK(e.code == "json_too_complex");
  CHECK_THAT(e.message, Catch::Contains("32 levels"));
}

TEST_CASE("nesting up to the depth limit parses, one level more is refused", "[spec][json_input]") {
  const JsonLimits limits;
  auto ok = parse_json_input(nested(limits.max_depth));
  REQUIRE(std::holds_alternative<json>(ok));
  CHECK(refusal(nested(limits.max_depth + 1)).code == "json_too_complex");
  // Objects count as arrays do.
  std::string objects;
  for (int i = 0; i <= limits.max_depth; ++i) objects += "{\"a\":";
  objects += "1" + std::string(limits.max_depth + 1, '}');
  CHECK(refusal(objects).code == "json_too_complex");
}

TEST_CASE("a body of more values than the limit is refused", "[spec][json_input]") {
  JsonLimits limits;
  limits.max_values = 1000;
  std::string many = "[";
  for (int i = 0; i < 1000; ++i) many += "0,";
  many += "0]";  // 1001 numbers and the array
  const JsonInputError e = refusal(many, limits);
  CHECK(e.code == "json_too_complex");
  CHECK_THAT(e.message, Catch::Contains("1000 values"));
  std::string fewer = "[";
  for (int i = 0; i < 998; ++i) fewer += "0,";
  fewer += "0]";  // 999 numbers and the array: 1000 values
  CHECK(std::holds_alternative<json>(parse_json_input(fewer, "the body", limits)));
}

TEST_CASE("a number beyond a double (1e999) is malformed JSON, not a crash or a 500", "[spec][json_input]") {
  const JsonInputError e = refusal(R"({"time": {"dt": 1e999}})");
  CHECK(e.code == "malformed_json");
  CHECK_THAT(e.message, Catch::Contains("too large for a double"));
}

TEST_CASE("bytes that are not UTF-8 are refused with their offset", "[spec][json_input]") {
  const JsonInputError e = refusal("{\"name\": \"a\xFF\"}");
  CHECK(e.code == "malformed_json");
  CHECK_THAT(e.message, Catch::Contains("UTF-8"));
  CHECK_THAT(e.message, Catch::Contains("byte 11"));
  // A lone surrogate in an escape is not text either.
  CHECK(refusal(R"({"name": "\ud800"})").code == "malformed_json");
}

TEST_CASE("a syntax error names its byte and quotes the text there safely", "[spec][json_input]") {
  const JsonInputError e = refusal("{\"a\": 1,, \"b\x01\": 2}");
  CHECK(e.code == "malformed_json");
  CHECK_THAT(e.message, Catch::Contains("byte 8"));
  CHECK_THAT(e.message, Catch::Contains("\\x01"));  // a control byte is quoted, not copied
  const JsonInputError cut = refusal("{\"name\": ");
  CHECK_THAT(cut.message, Catch::Contains("ends before"));
}

TEST_CASE("a key given twice in one object is refused, naming the key and the object", "[spec][json_input]") {
  const JsonInputError e = refusal(R"({"domain": {"grid": 9999, "box": 4, "grid": 16}})");
  CHECK(e.code == "malformed_json");
  CHECK_THAT(e.message, Catch::Contains("\"grid\" twice") && Catch::Contains("/domain"));
  // Inside arrays the object is named by its index; a key escaped as a pointer token.
  const JsonInputError in_array = refusal(R"({"capsules": [{}, 7, {"a/b": 1, "a/b": 2}]})");
  CHECK_THAT(in_array.message, Catch::Contains("/capsules/2"));
  CHECK_THAT(refusal(R"({"x": 1, "x": 1})").message, Catch::Contains("the top level"));
  // The same key in different objects, or in an object and its parent, is fine.
  CHECK(std::holds_alternative<json>(parse_json_input(R"({"a": {"a": 1}, "b": [{"a": 1}, {"a": 2}]})")));
}

TEST_CASE("quote_excerpt keeps printable ASCII and escapes everything else", "[spec][json_input]") {
  CHECK(quote_excerpt("ab\"c", 0) == "ab\"c");
  CHECK(quote_excerpt("a\nb\xC3\xA9", 0) == "a\\x0Ab\\xC3\\xA9");
  CHECK(quote_excerpt("a\\b", 0) == "a\\x5Cb");
  CHECK(quote_excerpt("0123456789", 8, 5) == "89");
  CHECK(quote_excerpt("0123456789", 2, 3) == "234");
}
