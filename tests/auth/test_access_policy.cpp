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
  CHECK_FALSE(token_required(tokens, true));
  const auto who = identify(tokens, true, "");
  REQUIRE(std::holds_alternative<Caller>(who));
  CHECK_FALSE(std::get<Caller>(who).user);
  CHECK(std::get<Caller>(who).sees_everything());
  // A stale token is ignored there.
  CHECK(std::holds_alternative<Caller>(identify(tokens, true, "Bearer gf_stale")));
}

TEST_CASE_METHOD(TokenDb, "beyond loopback a token is needed even when none exists", "[auth]") {
  CHECK(token_required(tokens, false));
  const auto who = identify(tokens, false, "");
  REQUIRE(std::holds_alternative<Refusal>(who));
  CHECK(std::get<Refusal>(who) == Refusal::missing);
}

TEST_CASE_METHOD(TokenDb, "once a token exists, requests need a valid one", "[auth]") {
  const auto alice = tokens.create("alice", false);
  CHECK(token_required(tokens, true));
  CHECK(std::get<Refusal>(identify(tokens, true, "")) == Refusal::missing);
  CHECK(std::get<Refusal>(identify(tokens, true, "Basic x")) == Refusal::missing);
  CHECK(std::get<Refusal>(identify(tokens, true, "Bearer " + generate_token().token)) == Refusal::invalid);
  const auto who = identify(tokens, true, "Bearer " + alice.token);
  REQUIRE(std::holds_alternative<Caller>(who));
  const Caller& c = std::get<Caller>(who);
  CHECK(c.user == "alice");
  CHECK_FALSE(c.sees_everything());
  CHECK(c.has_quota());

  // Revoking the last token turns the need off again on loopback.
  tokens.revoke(alice.id);
  CHECK_FALSE(token_required(tokens, true));
}
