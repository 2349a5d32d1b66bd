#pragma once
// When a request needs a token, and who it is from. A daemon needs one for every API request once
// any token exists (created with `ghostflowd token create`, not revoked), and always when it
// listens beyond loopback: there, without tokens, it answers no API request at all. A loopback
// daemon without tokens serves everyone as the anonymous user, as before tokens existed.
#include "auth/caller.hpp"
#include "auth/token_store.hpp"

#include <optional>
#include <string_view>
#include <variant>

namespace ghostflow::server {

enum class Refusal {
  missing,  // no Authorization header, or not a Bearer one
  invalid,  // a Bearer token that is malformed, unknown, revoked or wrong
};

// The token of an "Authorization: Bearer <token>" value (the scheme in any case); nullopt for
// anything else.
std::optional<std::string_view> bearer_token(std::string_view authorization);

// Whether API requests need a token now (a token created or revoked meanwhile counts at once).
bool token_required(TokenStore& tokens, bool loopback_only);

// `authorization`: the header's value, "" when absent; `loopback_only`: the daemon listens on a
// loopback address.
std::variant<Caller, Refusal> identify(TokenStore& tokens, bool loopback_only, std::string_view authorization);

}  // namespace ghostflow::server
