// server/auth/access_policy: who needs a token when, and what the Authorization header must hold.
#include "auth/access_policy.hpp"
#include "token_db.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::server;
using ghostflow::test::TokenDb;

TEST_CASE("the bearer token is read from the Authorization value", "[auth]") {
  CHECK(bearer_token("Bearer abc") == std::optional<std::string_view>("abc"));
  CHECK(bearer_token("bearer   abc  ") == std::optional<std::string_view>("abc"));
  CHECK_FALSE(bearer_token(""));
  CHECK_FALSE(bearer_token("Bearer"));
  CHECK_FALSE(bearer_token("Bearer   "));
  CHECK_FALSE(bearer_token("Basic YWxpY2U6cHc="));
  CHECK_FALSE(bearer_token("Bearerabc"));
}

TEST_CASE_METHOD(TokenDb, "a loopback daemon without tokens serves everyone as the anonymous user", "[auth]") {
  const AuthMode loopback = default_auth_mode(true);
  CHECK(loopback == AuthMode::tokens_if_any);
  CHECK_FALSE(token_required(tokens, loopback));
  const auto who = identify(tokens, loopback, "");
  REQUIRE(std::holds_alternative<Caller>(who));
  CHECK_FALSE(std::get<Caller>(who).user);
  CHECK(std::get<Caller>(who).sees_everything());
  // A stale token is ignored there.
  CHECK(std::holds_alternative<Caller>(identify(tokens, loopback, "Bearer gf_stale")));
}

TEST_CASE_METHOD(TokenDb, "beyond loopback a token is needed even when none exists", "[auth]") {
  CHECK(default_auth_mode(false) == AuthMode::required);
  CHECK(token_required(tokens, AuthMode::required));
  const auto who = identify(tokens, AuthMode::required, "");
  REQUIRE(std::holds_alternative<Refusal>(who));
  CHECK(std::get<Refusal>(who) == Refusal::missing);
}

TEST_CASE_METHOD(TokenDb, "once a token exists, requests need a valid one", "[auth]") {
  const AuthMode mode = AuthMode::tokens_if_any;
  const auto alice = tokens.create("alice", false);
  CHECK(token_required(tokens, mode));
  CHECK(std::get<Refusal>(identify(tokens, mode, "")) == Refusal::missing);
  CHECK(std::get<Refusal>(identify(tokens, mode, "Basic x")) == Refusal::missing);
  CHECK(std::get<Refusal>(identify(tokens, mode, "Bearer " + generate_token().token)) == Refusal::invalid);
  const auto who = identify(tokens, mode, "Bearer " + alice.token);
  REQUIRE(std::holds_alternative<Caller>(who));
  const Caller& c = std::get<Caller>(who);
  CHECK(c.user == "alice");
  CHECK_FALSE(c.sees_everything());
  CHECK(c.has_quota());

  // Revoking the last token locks the API: it stays closed, to everyone.
  tokens.revoke(alice.id);
  CHECK_FALSE(tokens.any_active());
  CHECK(token_required(tokens, mode));
  CHECK(std::get<Refusal>(identify(tokens, mode, "")) == Refusal::missing);
  CHECK(std::get<Refusal>(identify(tokens, mode, "Bearer " + alice.token)) == Refusal::invalid);
}

TEST_CASE_METHOD(TokenDb, "with --auth off everyone is served as the anonymous user, tokens or not", "[auth]") {
  tokens.create("alice", false);
  CHECK_FALSE(token_required(tokens, AuthMode::off));
  const auto who = identify(tokens, AuthMode::off, "");
  REQUIRE(std::holds_alternative<Caller>(who));
  CHECK(std::get<Caller>(who).sees_everything());
}

TEST_CASE("the auth modes are read by the names the option takes", "[auth]") {
  for (const AuthMode m : {AuthMode::required, AuthMode::tokens_if_any, AuthMode::off})
    CHECK(auth_mode_named(to_string(m)) == m);
  CHECK_FALSE(auth_mode_named("on"));
  CHECK_FALSE(auth_mode_named(""));
}
