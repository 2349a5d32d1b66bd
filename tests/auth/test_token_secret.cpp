// server/auth/token_secret: tokens are random, carry their public id, and are compared only as
// SHA-256 hashes, in constant time.
#include "auth/token_secret.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace ghostflow::server;

TEST_CASE("a generated token has the gf_ shape and names its id", "[auth]") {
  const GeneratedToken t = generate_token();
  CHECK(t.token.rfind("gf_", 0) == 0);
  CHECK(t.id.size() == 12);
  CHECK(t.token.size() == 3 + 12 + 1 + 64);
  REQUIRE(token_id_of(t.token));
  CHECK(*token_id_of(t.token) == t.id);
}

TEST_CASE("tokens do not repeat", "[auth]") {
  std::set<std::string> tokens, ids;
  for (int i = 0; i < 200; ++i) {
    const auto t = generate_token();
    tokens.insert(t.token);
    ids.insert(t.id);
  }
  CHECK(tokens.size() == 200);
  CHECK(ids.size() == 200);
}

TEST_CASE("anything but a well-formed token has no id", "[auth]") {
  const std::string good = generate_token().token;
  CHECK_FALSE(token_id_of(""));
  CHECK_FALSE(token_id_of("gf_"));
  CHECK_FALSE(token_id_of(good.substr(0, good.size() - 1)));       // one digit short
  CHECK_FALSE(token_id_of(good + "0"));                            // one too many
  CHECK_FALSE(token_id_of("xx" + good.substr(2)));                 // another prefix
  std::string upper = good;
  upper.back() = 'F';
  CHECK_FALSE(token_id_of(upper));                                 // hex digits are lower case
  std::string no_separator = good;
  no_separator[15] = '0';
  CHECK_FALSE(token_id_of(no_separator));
}

TEST_CASE("the stored hash is SHA-256, and comparing hashes needs equal bytes and lengths", "[auth]") {
  // FIPS 180-2's test vector.
  CHECK(token_hash("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const std::string h = token_hash("gf_token");
  CHECK(same_hash(h, token_hash("gf_token")));
  CHECK_FALSE(same_hash(h, token_hash("gf_tokem")));
  CHECK_FALSE(same_hash(h, h.substr(0, 63)));
  CHECK_FALSE(same_hash(h, ""));
}
