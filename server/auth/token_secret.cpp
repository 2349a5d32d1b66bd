#include "auth/token_secret.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/rand.h>

#include <algorithm>
#include <array>
#include <stdexcept>

namespace ghostflow::server {

namespace {

constexpr std::string_view prefix = "gf_";
constexpr std::size_t id_bytes = 6, secret_bytes = 32;

std::string hex(const unsigned char* bytes, std::size_t n) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string s;
  s.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    s += digits[bytes[i] >> 4];
    s += digits[bytes[i] & 0xf];
  }
  return s;
}

std::string random_hex(std::size_t n) {
  std::array<unsigned char, 64> bytes{};
  if (n > bytes.size() || RAND_bytes(bytes.data(), int(n)) != 1)
    throw std::runtime_error("the random generator failed; no token was made");
  return hex(bytes.data(), n);
}

bool is_lower_hex(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

}  // namespace

GeneratedToken generate_token() {
  GeneratedToken t;
  t.id = random_hex(id_bytes);
  t.token = std::string(prefix) + t.id + "_" + random_hex(secret_bytes);
  return t;
}

std::optional<std::string> token_id_of(std::string_view token) {
  if (token.size() != prefix.size() + 2 * id_bytes + 1 + 2 * secret_bytes || token.substr(0, prefix.size()) != prefix)
    return std::nullopt;
  const std::string_view id = token.substr(prefix.size(), 2 * id_bytes);
  const std::string_view secret = token.substr(prefix.size() + 2 * id_bytes + 1);
  if (token[prefix.size() + 2 * id_bytes] != '_' || !is_lower_hex(id) || !is_lower_hex(secret)) return std::nullopt;
  return std::string(id);
}

std::string token_hash(std::string_view token) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int n = 0;
  if (EVP_Digest(token.data(), token.size(), digest.data(), &n, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed");
  return hex(digest.data(), n);
}

bool same_hash(std::string_view a, std::string_view b) {
  return a.size() == b.size() && CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

}  // namespace ghostflow::server
