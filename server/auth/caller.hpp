#pragma once
// Who sent a request, as the API sees it: a token's user (an admin or not), or the anonymous user
// of a daemon that requires no token (loopback, no token created), who sees everything as before
// tokens existed.
#include <optional>
#include <string>

namespace ghostflow::server {

struct Caller {
  std::optional<std::string> user;  // nullopt: anonymous
  bool admin = false;

  static Caller anonymous() { return {}; }
  // Every job and sweep, whoever owns it: an admin, or anyone on a daemon without tokens.
  bool sees_everything() const { return admin || !user; }
  // Per-user quotas bind token users that are not admins.
  bool has_quota() const { return user && !admin; }
};

}  // namespace ghostflow::server
