// The reply budget (server/http/reply_budget): answers hold their bytes until released; one that
// would pass the limit waits for room, and gets none past its deadline; one larger than the whole
// budget goes alone.
#include "http/reply_budget.hpp"

#include <catch2/catch.hpp>

#include <thread>

using namespace ghostflow::server;
using namespace std::chrono_literals;

TEST_CASE("answers hold their bytes until released, and one past the budget waits for room", "[http]") {
  auto budget = std::make_shared<ReplyBudget>(100);
  auto a = budget->reserve(60, 0ms);
  REQUIRE(a);
  CHECK(budget->held() == 60);
  CHECK_FALSE(budget->reserve(50, 0ms));  // 110 > 100: no room, and no time to wait
  auto b = budget->reserve(40, 0ms);
  REQUIRE(b);
  CHECK(budget->held() == 100);
  // Released by another thread (the connection that wrote `a`): the waiting one gets its room.
  std::thread writer([&] { a.reset(); });
  auto c = budget->reserve(50, 60s);
  writer.join();
  REQUIRE(c);
  CHECK(budget->held() == 90);
  b.reset();
  c.reset();
  CHECK(budget->held() == 0);
}

TEST_CASE("an answer larger than the whole budget goes when nothing else is held", "[http]") {
  auto budget = std::make_shared<ReplyBudget>(100);
  {
    auto small = budget->reserve(10, 0ms);
    CHECK_FALSE(budget->reserve(500, 0ms));
  }
  auto big = budget->reserve(500, 0ms);
  REQUIRE(big);
  CHECK(budget->held() == 500);
}
