#include "api/static_files.hpp"

#include "api/api_error.hpp"
#include "embedded_files.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>

namespace ghostflow::server {

namespace {

// 'self' alone: the page's scripts and styles are its files under /static, its data the API.
// uPlot sets element styles through the CSSOM, which style-src does not restrict.
constexpr const char* content_security_policy =
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self'; connect-src 'self'; "
    "object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'";

std::string content_type_of(std::string_view path) {
  static const std::map<std::string_view, std::string, std::less<>> types = {
      {".html", "text/html; charset=utf-8"},  {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},    {".svg", "image/svg+xml"},
      {".json", "application/json"}};
  const auto dot = path.rfind('.');
  if (dot != std::string_view::npos)
    if (const auto it = types.find(path.substr(dot)); it != types.end()) return it->second;
  // LICENSE, VERSION: read as text, never sniffed into something else.
  return "text/plain; charset=utf-8";
}

// A strong validator of the bytes (FNV-1a, 64 bits): the same file has the same tag in every
// build, a changed one another.
std::string etag_of(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char buf[24];
  std::snprintf(buf, sizeof buf, "\"%016llx\"", static_cast<unsigned long long>(h));
  return buf;
}

struct WebFile {
  std::string_view bytes;
  std::string content_type;
  std::string etag;
};

const std::map<std::string, WebFile, std::less<>>& web_files_by_path() {
  static const auto files = [] {
    std::map<std::string, WebFile, std::less<>> m;
    for (const auto& f : embedded::web_files())
      m.emplace(std::string(f.path), WebFile{f.bytes, content_type_of(f.path), etag_of(f.bytes)});
    return m;
  }();
  return files;
}

// If-None-Match (RFC 9110, 13.1.2): "*", or a list of entity tags compared weakly (W/"x" matches
// "x"): a match means the client's copy is current.
bool none_match_holds(std::string_view header, std::string_view etag) {
  while (!header.empty()) {
    const std::size_t comma = std::min(header.find(','), header.size());
    std::string_view tag = header.substr(0, comma);
    header.remove_prefix(std::min(comma + 1, header.size()));
    while (!tag.empty() && (tag.front() == ' ' || tag.front() == '\t')) tag.remove_prefix(1);
    while (!tag.empty() && (tag.back() == ' ' || tag.back() == '\t')) tag.remove_suffix(1);
    if (tag == "*") return true;
    if (tag.starts_with("W/")) tag.remove_prefix(2);
    if (tag == etag) return true;
  }
  return false;
}

ApiResponse serve(const ApiRequest& request, const WebFile& file) {
  ApiResponse r{200, file.content_type, std::string(file.bytes), {}};
  if (none_match_holds(request.if_none_match, file.etag)) {
    r.status = 304;
    r.body.clear();
  }
  r.headers = {{"ETag", file.etag},
               {"Cache-Control", "no-cache"},
               {"Content-Security-Policy", content_security_policy},
               {"X-Content-Type-Options", "nosniff"},
               {"Referrer-Policy", "no-referrer"}};
  return r;
}

}  // namespace

std::optional<ApiResponse> static_file(const ApiRequest& request, const RequestTarget& target) {
  const auto& segments = target.segments;
  const bool index = segments.empty();
  if (!index && segments[0] != "static") return std::nullopt;
  if (request.method != "GET") {
    auto r = api_error("method_not_allowed", request.method + " is not allowed here; use GET");
    r.headers.emplace_back("Allow", "GET");
    return r;
  }
  std::string path = "index.html";
  if (!index) {
    // The segments are decoded: a "/" inside one ("%2F") or a ".." matches no embedded file anyway.
    path.clear();
    for (std::size_t i = 1; i < segments.size(); ++i) path += (i > 1 ? "/" : "") + segments[i];
  }
  const auto& files = web_files_by_path();
  const auto it = files.find(path);
  if (it == files.end()) return api_error("not_found", "the web page has no file '" + path + "'");
  return serve(request, it->second);
}

}  // namespace ghostflow::server
