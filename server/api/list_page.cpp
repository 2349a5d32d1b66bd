#include "api/list_page.hpp"

#include <limits>

namespace ghostflow::server {

namespace {

constexpr long long default_page = 50, max_page = 1000;

}  // namespace

std::variant<ListPage, ApiResponse> list_page(const RequestTarget& target) {
  const auto limit = integer_param(target, "limit", 1, max_page);
  if (const auto* refusal = std::get_if<ApiResponse>(&limit)) return *refusal;
  const auto offset = integer_param(target, "offset", 0, std::numeric_limits<long long>::max());
  if (const auto* refusal = std::get_if<ApiResponse>(&offset)) return *refusal;
  return ListPage{std::get<0>(limit).value_or(default_page), std::get<0>(offset).value_or(0)};
}

}  // namespace ghostflow::server
