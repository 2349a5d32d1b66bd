#include "server_url.hpp"

#include <boost/url.hpp>

namespace ghostflow::cli {

namespace urls = boost::urls;

namespace {

// Built with append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
UrlError bad_url(const std::string& text, const char* why) {
  return UrlError(std::string("'").append(text).append("': ").append(why));
}

}  // namespace

ServerUrl parse_server_url(const std::string& text) {
  if (text.rfind("unix:", 0) == 0) {
    ServerUrl s{"localhost", "80", "", text, text.substr(5)};
    if (s.socket.empty() || s.socket.front() != '/') throw bad_url(text, "a socket's path must be absolute (unix:/PATH)");
    return s;
  }
  // "127.0.0.1:8787" parses as a URI with scheme "127.0.0.1"; people type it, so accept it.
  const std::string with_scheme = text.find("://") == std::string::npos ? "http://" + text : text;
  const auto parsed = urls::parse_uri(with_scheme);
  if (!parsed) throw bad_url(text, "not a URL; expected http://HOST:PORT");
  const urls::url_view& u = *parsed;

  if (u.scheme_id() != urls::scheme::http)
    throw bad_url(text, "only http:// is supported (ghostflowd speaks plain HTTP; put a TLS proxy in front for https)");
  if (u.host_address().empty()) throw bad_url(text, "names no host");
  if (u.has_userinfo() || u.has_query() || u.has_fragment())
    throw bad_url(text, "give only scheme, host, port and an optional path prefix");

  ServerUrl s;
  s.text = text;
  s.host = u.host_address();  // IPv6 without its brackets, as the resolver wants it
  if (u.has_port()) {
    // Boost.URL accepts any digits as a port; a TCP port is 1-65535.
    const std::string port = u.port();
    if (port.empty() || port.size() > 5 || std::stoul(port) == 0 || std::stoul(port) > 65535)
      throw bad_url(text, "port must be 1-65535");
    s.port = std::to_string(std::stoul(port));
  } else {
    s.port = "80";
  }
  s.prefix = u.encoded_path();
  while (!s.prefix.empty() && s.prefix.back() == '/') s.prefix.pop_back();
  return s;
}

std::string ServerUrl::target(const std::string& api_path,
                              const std::vector<std::pair<std::string, std::string>>& query) const {
  urls::url u;
  for (const auto& [key, value] : query) u.params().append({key, value});  // percent-encodes
  std::string t = prefix + api_path;
  if (!query.empty()) t.append("?").append(u.encoded_query());
  return t;
}

}  // namespace ghostflow::cli
