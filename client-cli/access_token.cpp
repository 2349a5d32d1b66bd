#include "access_token.hpp"

#include <boost/algorithm/string/trim.hpp>

#include <algorithm>

namespace ghostflow::cli {

std::optional<std::string> access_token_from(const char* value) {
  if (!value) return std::nullopt;
  const std::string token = boost::algorithm::trim_copy(std::string(value));
  if (token.empty()) return std::nullopt;
  // RFC 6750's b64token alphabet is narrower; visible ASCII is what a header can carry safely.
  if (!std::all_of(token.begin(), token.end(), [](char c) { return c > ' ' && c < 0x7f; }))
    throw TokenError(std::string(token_variable) + " holds a space or a character that a token cannot have");
  return token;
}

}  // namespace ghostflow::cli
