#include "auth/access_policy.hpp"

#include <boost/algorithm/string/predicate.hpp>

namespace ghostflow::server {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

}  // namespace

const char* to_string(AuthMode mode) {
  switch (mode) {
    case AuthMode::required: return "required";
    case AuthMode::tokens_if_any: return "tokens-if-any";
    case AuthMode::off: return "off";
  }
  return "required";
}

std::optional<AuthMode> auth_mode_named(std::string_view name) {
  for (const AuthMode m : {AuthMode::required, AuthMode::tokens_if_any, AuthMode::off})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

AuthMode default_auth_mode(bool loopback_only) { return loopback_only ? AuthMode::tokens_if_any : AuthMode::required; }

std::optional<std::string_view> bearer_token(std::string_view v) {
  constexpr std::string_view scheme = "Bearer";
  if (v.size() <= scheme.size() || !boost::algorithm::iequals(v.substr(0, scheme.size()), scheme) || !is_space(v[scheme.size()]))
    return std::nullopt;
  v.remove_prefix(scheme.size());
  while (!v.empty() && is_space(v.front())) v.remove_prefix(1);
  while (!v.empty() && is_space(v.back())) v.remove_suffix(1);
  if (v.empty()) return std::nullopt;
  return v;
}

bool token_required(TokenStore& tokens, AuthMode mode) {
  switch (mode) {
    case AuthMode::required: return true;
    case AuthMode::tokens_if_any: return tokens.auth_locked();
    case AuthMode::off: return false;
  }
  return true;
}

std::variant<Caller, Refusal> identify(TokenStore& tokens, AuthMode mode, std::string_view authorization) {
  // A token sent to a daemon that needs none is ignored: no token exists that it could match,
  // and a client with a stale GHOSTFLOW_TOKEN keeps working.
  if (!token_required(tokens, mode)) return Caller::anonymous();
  const auto token = bearer_token(authorization);
  if (!token) return Refusal::missing;
  if (auto caller = tokens.authenticate(*token)) return *caller;
  return Refusal::invalid;
}

}  // namespace ghostflow::server
