#include "auth/token_store.hpp"

#include "store/unix_time.hpp"

#include <algorithm>
#include <stdexcept>

namespace ghostflow::server {

namespace {

constexpr std::size_t max_user_name = 64;
// A token's last use is rewritten once this much older than the request: `token list` shows it to
// the minute, and a busy client does not turn every request into a commit.
constexpr double last_used_resolution_s = 60;

bool allowed_in_name(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
}

}  // namespace

std::optional<std::string> user_name_problem(std::string_view name) {
  if (name.empty()) return "a user name cannot be empty";
  if (name.size() > max_user_name) return "a user name has at most " + std::to_string(max_user_name) + " characters";
  if (!std::all_of(name.begin(), name.end(), allowed_in_name))
    return "a user name holds only letters, digits, '.', '_' and '-'";
  return std::nullopt;
}

GeneratedToken TokenStore::create(const std::string& user, bool admin) {
  if (const auto problem = user_name_problem(user)) throw std::invalid_argument(*problem);
  const GeneratedToken t = generate_token();
  const double now = unix_now();
  Transaction tx(db_);
  db_.prepare("INSERT INTO tokens (id, user, admin, secret_hash, created_at) VALUES (?1, ?2, ?3, ?4, ?5)")
      .bind_all(t.id, user, admin ? 1 : 0, token_hash(t.token), now)
      .run();
  db_.prepare("INSERT OR IGNORE INTO store_settings (key, value) VALUES ('auth_locked_at', ?1)")
      .bind_all(std::to_string(now))
      .run();
  tx.commit();
  return t;
}

std::vector<TokenInfo> TokenStore::list() {
  auto st = db_.prepare("SELECT id, user, admin, created_at, last_used_at, revoked_at FROM tokens ORDER BY created_at, id");
  std::vector<TokenInfo> out;
  while (st.step())
    out.push_back({st.text(0), st.text(1), st.integer(2) != 0, st.real(3), st.optional_real(4), st.optional_real(5)});
  return out;
}

int TokenStore::revoke(const std::string& id) {
  db_.prepare("UPDATE tokens SET revoked_at = ?2 WHERE id = ?1 AND revoked_at IS NULL").bind_all(id, unix_now()).run();
  return db_.changes();
}

int TokenStore::revoke_user(const std::string& user) {
  db_.prepare("UPDATE tokens SET revoked_at = ?2 WHERE user = ?1 AND revoked_at IS NULL").bind_all(user, unix_now()).run();
  return db_.changes();
}

bool TokenStore::auth_locked() {
  return db_.scalar("SELECT EXISTS (SELECT 1 FROM store_settings WHERE key = 'auth_locked_at')") != 0;
}

bool TokenStore::any_active() { return db_.scalar("SELECT EXISTS (SELECT 1 FROM tokens WHERE revoked_at IS NULL)") != 0; }

std::optional<Caller> TokenStore::authenticate(std::string_view token) {
  // The id is public (it names the row); the secret is what the hash comparison checks.
  const auto id = token_id_of(token);
  if (!id) return std::nullopt;
  Caller caller;
  std::optional<double> last_used;
  {
    auto st = db_.prepare("SELECT user, admin, secret_hash, last_used_at FROM tokens WHERE id = ?1 AND revoked_at IS NULL");
    st.bind_all(*id);
    if (!st.step() || !same_hash(token_hash(token), st.text(2))) return std::nullopt;
    caller = {st.text(0), st.integer(1) != 0};
    last_used = st.optional_real(3);
  }
  const double now = unix_now();
  if (now - last_used.value_or(0) >= last_used_resolution_s)
    db_.prepare("UPDATE tokens SET last_used_at = ?2 WHERE id = ?1").bind_all(*id, now).run();
  return caller;
}

}  // namespace ghostflow::server
