#include "auth/access_policy.hpp"

#include <boost/algorithm/string/predicate.hpp>

namespace ghostflow::server {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

}  // namespace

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

bool token_required(TokenStore& tokens, bool loopback_only) { return !loopback_only || tokens.any_active(); }

std::variant<Caller, Refusal> identify(TokenStore& tokens, bool loopback_only, std::string_view authorization) {
  // A token sent to a daemon that needs none is ignored: no token exists that it could match,
  // and a client with a stale GHOSTFLOW_TOKEN keeps working.
  if (!token_required(tokens, loopback_only)) return Caller::anonymous();
  const auto token = bearer_token(authorization);
  if (!token) return Refusal::missing;
  if (auto caller = tokens.authenticate(*token)) return *caller;
  return Refusal::invalid;
}

}  // namespace ghostflow::server
