// client-cli/access_token: GHOSTFLOW_TOKEN, trimmed; unset or empty is no token, and a value that
// would break the request's headers is refused before anything is sent.
#include "access_token.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::cli;

TEST_CASE("the token comes from the variable, without surrounding whitespace", "[cli][token]") {
  CHECK_FALSE(access_token_from(nullptr));
  CHECK_FALSE(access_token_from(""));
  CHECK_FALSE(access_token_from("  \n"));
  CHECK(access_token_from("gf_abc") == std::optional<std::string>("gf_abc"));
  CHECK(access_token_from(" gf_abc\n") == std::optional<std::string>("gf_abc"));
}

TEST_CASE("a token with a space or a control character is refused", "[cli][token]") {
  CHECK_THROWS_AS(access_token_from("gf_a b"), TokenError);
  CHECK_THROWS_AS(access_token_from("gf_a\r\nX-Injected: 1"), TokenError);
  CHECK_THROWS_AS(access_token_from("gf_\x7f"), TokenError);
}
