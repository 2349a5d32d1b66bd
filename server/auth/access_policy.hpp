#pragma once
// When a request needs a token, and who it is from. The daemon's --auth mode decides:
//   required       every API request needs a valid token (GET /v1/health excepted), tokens or not;
//   tokens-if-any  once a token was ever created in the store, as `required`; before that the API
//                  is open (a fresh loopback daemon, the Quick start). Revoking the last token
//                  therefore locks the API: it never opens it again (token_store.hpp);
//   off            no token is asked for; every caller is the anonymous user, who sees everything.
// Without --auth: required beyond loopback, tokens-if-any on it.
#include "auth/caller.hpp"
#include "auth/token_store.hpp"

#include <optional>
#include <string_view>
#include <variant>

namespace ghostflow::server {

enum class AuthMode { required, tokens_if_any, off };
const char* to_string(AuthMode mode);  // "required", "tokens-if-any", "off"
std::optional<AuthMode> auth_mode_named(std::string_view name);
AuthMode default_auth_mode(bool loopback_only);

enum class Refusal {
  missing,  // no Authorization header, or not a Bearer one
  invalid,  // a Bearer token that is malformed, unknown, revoked or wrong
};

// The token of an "Authorization: Bearer <token>" value (the scheme in any case); nullopt for
// anything else.
std::optional<std::string_view> bearer_token(std::string_view authorization);

// Whether API requests need a token now (a token created meanwhile counts at once).
bool token_required(TokenStore& tokens, AuthMode mode);

// `authorization`: the header's value, "" when absent.
std::variant<Caller, Refusal> identify(TokenStore& tokens, AuthMode mode, std::string_view authorization);

}  // namespace ghostflow::server
