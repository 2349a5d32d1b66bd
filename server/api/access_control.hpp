#pragma once
// Who may do what through the API, in one place: the router asks here who sent a request (401
// unauthorized when the daemon needs a token and gets none that is valid) and, for every path
// that names a job or a sweep, whether the caller may see it. Another user's job or sweep is
// answered exactly as one that does not exist (404 unknown_job, unknown_sweep), so that ids do not
// tell what others run; admins, and everyone on a daemon without tokens, see everything.
#include "api/api_context.hpp"

#include <optional>
#include <string_view>
#include <variant>

namespace ghostflow::server {

// The caller of a /v1 request, or its 401 (with WWW-Authenticate: Bearer). A request over the
// Unix socket is its peer's user (the same owner as a token user of that name), whatever --auth.

std::variant<Caller, ApiResponse> identify_caller(ApiContext& ctx, const ApiRequest& request);

// Whether `caller` may see a job or sweep owned by `owner`.
bool may_see(const Caller& caller, const Owner& owner);

// `collection`: "jobs" or "sweeps", the path's first segment after /v1. The 404 when `caller` may
// not see the one with this id; nothing when they may, or when it does not exist (its handler
// then answers the same 404).
std::optional<ApiResponse> refuse_unless_visible(ApiContext& ctx, const Caller& caller, std::string_view collection,
                                                 long long id);

// Whose jobs or sweeps a list shows: a user's own; everyone's for an admin (or anyone on a daemon
// without tokens), or one user's with ?owner=NAME. 400 for ?owner naming another user when the
// caller is not an admin.
std::variant<OwnerFilter, ApiResponse> list_owner_filter(const ApiCall& call);

}  // namespace ghostflow::server
