#pragma once
// One page of a listing (jobs, sweeps): ?limit=M (default 50, at most 1000) rows from ?offset=N
// (default 0), the newest first. Listings page by offset, not by seq as a job's outputs do
// (output_page.hpp), because their rows change status, and so order, while a client pages.
#include "api/request_target.hpp"

#include <variant>

namespace ghostflow::server {

struct ListPage {
  long long limit = 50;
  long long offset = 0;
};

// ?limit and ?offset, or the 400 refusing one.
std::variant<ListPage, ApiResponse> list_page(const RequestTarget& target);

}  // namespace ghostflow::server
