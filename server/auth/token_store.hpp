#pragma once
// The `tokens` table (schema/sql/006_owners_and_tokens.sql): create, list, revoke, and find the
// user behind a presented token. Rows hold the token's hash, never the token; a revoked row stays
// as a record of who had access when. Works on any connection to the store (the daemon's threads,
// `ghostflowd token` while the daemon runs: SQLite serialises the writers).
#include "auth/caller.hpp"
#include "auth/token_secret.hpp"
#include "store/sqlite_db.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ghostflow::server {

struct TokenInfo {
  std::string id;  // public
  std::string user;
  bool admin = false;
  double created_at = 0;  // Unix seconds
  std::optional<double> last_used_at, revoked_at;
};

// Why `name` cannot be a user name (1 to 64 of A-Z a-z 0-9 . _ -), or nullopt when it can.
std::optional<std::string> user_name_problem(std::string_view name);

class TokenStore {
 public:
  explicit TokenStore(Database& db) : db_(db) {}

  // Throws std::invalid_argument for a bad user name.
  GeneratedToken create(const std::string& user, bool admin);
  std::vector<TokenInfo> list();  // oldest first, revoked ones included
  // Rows revoked now (0: no such token, or revoked already).
  int revoke(const std::string& id);
  int revoke_user(const std::string& user);
  // Whether any token is not revoked.
  bool any_active();
  // Whether a token was ever created in this store (the store_settings row create() writes): from
  // then on the default auth mode asks for tokens, whether any is left or not.
  bool auth_locked();
  // The caller a token stands for: nullopt for a malformed, unknown or revoked token, or a wrong
  // secret. Records the use (at most once a minute, so that requests are not each a write).
  std::optional<Caller> authenticate(std::string_view token);

 private:
  Database& db_;
};

}  // namespace ghostflow::server
