#include "api/access_control.hpp"

#include "api/api_error.hpp"
#include "api/job_endpoints.hpp"
#include "api/sweep_endpoints.hpp"
#include "auth/access_policy.hpp"

#include <unistd.h>

namespace ghostflow::server {

namespace {

ApiResponse unauthorized(Refusal why) {
  auto r = api_error("unauthorized",
                     why == Refusal::missing
                         ? "this daemon needs a token: send Authorization: Bearer TOKEN (the ghostflow CLI sends "
                           "GHOSTFLOW_TOKEN); its operator creates one with ghostflowd token create --data DIR --user NAME"
                         : "the bearer token is not valid on this daemon: unknown, revoked or mistyped");
  // RFC 6750: a request without credentials gets the scheme only; a bad token, invalid_token.
  r.headers.emplace_back("WWW-Authenticate", why == Refusal::missing ? "Bearer realm=\"ghostflowd\""
                                                                     : "Bearer realm=\"ghostflowd\", error=\"invalid_token\"");
  return r;
}

}  // namespace

std::variant<Caller, ApiResponse> identify_caller(ApiContext& ctx, const ApiRequest& request) {
  // Over the Unix socket the kernel names the user: the account of that name, no token needed;
  // the daemon's own account (and root) is an admin.
  if (const auto& peer = request.local_peer) return Caller{peer->user, peer->uid == ::geteuid() || peer->uid == 0};
  TokenStore tokens(ctx.store.db());
  auto who = identify(tokens, ctx.auth, request.authorization);
  if (const auto* refusal = std::get_if<Refusal>(&who)) return unauthorized(*refusal);
  return std::get<Caller>(who);
}

bool may_see(const Caller& caller, const Owner& owner) { return caller.sees_everything() || owner == caller.user; }

std::optional<ApiResponse> refuse_unless_visible(ApiContext& ctx, const Caller& caller, std::string_view collection,
                                                 long long id) {
  if (caller.sees_everything()) return std::nullopt;
  const bool sweep = collection == "sweeps";
  const auto owner = sweep ? ctx.store.sweep_owner(id) : ctx.store.job_owner(id);
  if (!owner || may_see(caller, *owner)) return std::nullopt;
  return sweep ? unknown_sweep(id) : unknown_job(id);
}

std::variant<OwnerFilter, ApiResponse> list_owner_filter(const ApiCall& call) {
  const std::string* asked = call.target.param("owner");
  if (call.caller.sees_everything()) return asked ? OwnerFilter(*asked) : OwnerFilter();
  if (asked && *asked != *call.caller.user)
    return invalid_parameter("owner", "only an admin token lists other users' jobs and sweeps; yours are listed "
                                      "without ?owner");
  return OwnerFilter(call.caller.user);
}

}  // namespace ghostflow::server
