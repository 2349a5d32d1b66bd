#include "api/request_target.hpp"

#include "api/api_error.hpp"

#include <boost/url/parse.hpp>
#include <boost/url/url_view.hpp>

#include <charconv>

namespace ghostflow::server {

const std::string* RequestTarget::param(const std::string& key) const {
  const auto it = params.find(key);
  return it == params.end() ? nullptr : &it->second;
}

std::optional<RequestTarget> parse_target(std::string_view target) {
  const auto parsed = boost::urls::parse_origin_form(target);
  if (!parsed) return std::nullopt;
  RequestTarget t;
  for (const auto& segment : parsed->segments()) t.segments.push_back(segment);
  // "/v1/jobs/" names the same resource as "/v1/jobs".
  while (!t.segments.empty() && t.segments.back().empty()) t.segments.pop_back();
  for (const auto& p : parsed->params()) t.params[p.key] = p.value;
  return t;
}

ApiResponse invalid_parameter(const std::string& key, const std::string& message) {
  return api_error("invalid_parameter", "query parameter '" + key + "': " + message);
}

ParamOr<long long> integer_param(const RequestTarget& t, const std::string& key, long long min, long long max) {
  const std::string* s = t.param(key);
  if (!s) return std::optional<long long>();
  long long v = 0;
  const auto [end, ec] = std::from_chars(s->data(), s->data() + s->size(), v);
  if (ec != std::errc() || end != s->data() + s->size() || v < min || v > max)
    return invalid_parameter(key, "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                                      "] (got '" + *s + "')");
  return std::optional<long long>(v);
}

ParamOr<bool> bool_param(const RequestTarget& t, const std::string& key) {
  const std::string* s = t.param(key);
  if (!s) return std::optional<bool>();
  // "?dry_run" alone means true, as a flag would.
  if (s->empty() || *s == "true" || *s == "1") return std::optional<bool>(true);
  if (*s == "false" || *s == "0") return std::optional<bool>(false);
  return invalid_parameter(key, "must be true or false (or 1, 0; alone, as ?" + key + ", it is true) (got '" + *s + "')");
}

std::optional<std::vector<std::string>> list_param(const RequestTarget& t, const std::string& key) {
  const std::string* s = t.param(key);
  if (!s) return std::nullopt;
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s->size()) {
    const std::size_t comma = std::min(s->find(',', start), s->size());
    if (comma > start) out.push_back(s->substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

}  // namespace ghostflow::server
