#pragma once
// The bearer tokens themselves: `gf_<id>_<secret>`, with a public id (6 random bytes, 12 hex
// digits: what `token list` shows and `token revoke` takes) and a secret of 32 random bytes (64
// hex digits) from OpenSSL's CSPRNG. Only the SHA-256 of the whole token is stored; a presented
// token is hashed and compared with the stored hash in constant time.
#include <optional>
#include <string>
#include <string_view>

namespace ghostflow::server {

struct GeneratedToken {
  std::string id;     // public
  std::string token;  // shown once, never stored
};

// Throws std::runtime_error if the random generator fails.
GeneratedToken generate_token();
// The public id of a token of the shape above; nullopt for anything else.
std::optional<std::string> token_id_of(std::string_view token);
// Hex SHA-256.
std::string token_hash(std::string_view token);
// Constant-time in the bytes compared (CRYPTO_memcmp), so that a timing does not tell how much of
// a guessed hash matched; hashes of different lengths are unequal.
bool same_hash(std::string_view a, std::string_view b);

}  // namespace ghostflow::server
