#include "sim/time/first_guess.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::sim;

namespace {
std::vector<Vec3> field(double t) { return {Vec3(1 + t, 2 * t, -t * t), Vec3(t, 0, 3)}; }
}  // namespace

TEST_CASE("the first guess: none, then the last solution, then the linear extrapolation of the last two", "[implicit]") {
  FirstGuess g;
  std::vector<Vec3> guess = field(9);
  g.predict(guess);
  CHECK(guess.empty());  // no history: GMRES starts from zero

  g.record(field(0));
  g.predict(guess);
  REQUIRE(guess.size() == 2);
  CHECK(guess[0] == field(0)[0]);

  g.record(field(1));
  g.predict(guess);
  // Exact for a field linear in the step (the y and the second node's components), O(dt^2) off
  // for the quadratic z.
  CHECK(guess[0].x() == Approx(field(2)[0].x()));
  CHECK(guess[0].y() == Approx(field(2)[0].y()));
  CHECK(guess[1].x() == Approx(field(2)[1].x()));
  CHECK(guess[0].z() == Approx(-2.0));  // 2 (-1) - 0, against -4 exactly
}

TEST_CASE("the first guess's history survives a checkpoint", "[implicit]") {
  FirstGuess g, restored;
  g.record(field(0));
  g.record(field(1));
  StateWriter w;
  g.save(w);
  StateReader r(w.bytes());
  restored.load(r);
  r.expect_end();
  std::vector<Vec3> a, b;
  g.predict(a);
  restored.predict(b);
  REQUIRE(a.size() == b.size());
  for (std::size_t n = 0; n < a.size(); ++n) CHECK(a[n] == b[n]);
}
