// server/auth/token_store: a created token authenticates as its user; the store keeps its hash and
// never the token; a wrong secret, an unknown id or a revoked token authenticate as nobody.
#include "auth/token_store.hpp"
#include "token_db.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::server;
using ghostflow::test::TokenDb;

namespace {

// Every text column of every token row, joined: where a stored token would show up.
std::string everything_stored(Database& db) {
  std::string all;
  auto st = db.prepare("SELECT id, user, secret_hash FROM tokens");
  while (st.step()) all += st.text(0) + "|" + st.text(1) + "|" + st.text(2) + "\n";
  return all;
}

}  // namespace

TEST_CASE_METHOD(TokenDb, "a created token authenticates as its user, and only its hash is stored", "[auth]") {
  CHECK_FALSE(tokens.any_active());
  const auto alice = tokens.create("alice", false);
  const auto root = tokens.create("root", true);
  CHECK(tokens.any_active());

  const auto who = tokens.authenticate(alice.token);
  REQUIRE(who);
  CHECK(who->user == "alice");
  CHECK_FALSE(who->admin);
  CHECK(tokens.authenticate(root.token)->admin);

  const std::string stored = everything_stored(db);
  CHECK(stored.find(alice.token) == std::string::npos);
  CHECK(stored.find(alice.token.substr(16)) == std::string::npos);  // not even the secret part
  CHECK(stored.find(token_hash(alice.token)) != std::string::npos);
}

TEST_CASE_METHOD(TokenDb, "a wrong secret, an unknown id or garbage authenticates as nobody", "[auth]") {
  const auto made = tokens.create("alice", false);
  std::string wrong = made.token;
  wrong.back() = wrong.back() == '0' ? '1' : '0';  // the right id, a wrong secret
  CHECK_FALSE(tokens.authenticate(wrong));
  CHECK_FALSE(tokens.authenticate(generate_token().token));  // well formed, unknown id
  CHECK_FALSE(tokens.authenticate(""));
  CHECK_FALSE(tokens.authenticate("alice"));
}

TEST_CASE_METHOD(TokenDb, "a revoked token no longer authenticates, and its row stays listed", "[auth]") {
  const auto a1 = tokens.create("alice", false);
  const auto a2 = tokens.create("alice", false);
  const auto b = tokens.create("bob", false);
  CHECK(tokens.revoke(a1.id) == 1);
  CHECK(tokens.revoke(a1.id) == 0);  // already revoked
  CHECK_FALSE(tokens.authenticate(a1.token));
  CHECK(tokens.authenticate(a2.token));

  CHECK(tokens.revoke_user("alice") == 1);  // a2; a1 was already
  CHECK_FALSE(tokens.authenticate(a2.token));
  CHECK(tokens.any_active());  // bob's
  CHECK(tokens.revoke(b.id) == 1);
  CHECK_FALSE(tokens.any_active());

  const auto listed = tokens.list();
  REQUIRE(listed.size() == 3);
  for (const auto& row : listed) CHECK(row.revoked_at);
}

TEST_CASE_METHOD(TokenDb, "the store stays locked once a token was created, every token revoked or not", "[auth]") {
  CHECK_FALSE(tokens.auth_locked());
  const auto a = tokens.create("alice", false);
  CHECK(tokens.auth_locked());
  tokens.revoke(a.id);
  CHECK_FALSE(tokens.any_active());
  CHECK(tokens.auth_locked());
  // A second connection (the token command beside the daemon) sees it too.
  Database other(path);
  CHECK(TokenStore(other).auth_locked());
}

TEST_CASE_METHOD(TokenDb, "using a token records when it was last used", "[auth]") {
  const auto made = tokens.create("alice", false);
  CHECK_FALSE(tokens.list().front().last_used_at);
  REQUIRE(tokens.authenticate(made.token));
  CHECK(tokens.list().front().last_used_at);
}

TEST_CASE("user names are short words", "[auth]") {
  CHECK_FALSE(user_name_problem("alice"));
  CHECK_FALSE(user_name_problem("a.b-c_9"));
  CHECK(user_name_problem(""));
  CHECK(user_name_problem("alice smith"));
  CHECK(user_name_problem("al\nice"));
  CHECK(user_name_problem(std::string(65, 'a')));
  TokenDb t;
  CHECK_THROWS_AS(t.tokens.create("bad name", false), std::invalid_argument);
  CHECK(t.tokens.list().empty());
}
