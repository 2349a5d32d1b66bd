#include "sim/first_guess.hpp"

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

  g.record(field(0), 40);
  g.predict(guess);
  REQUIRE(guess.size() == 2);
  CHECK(guess[0] == field(0)[0]);

  g.record(field(1), 3);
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
  g.record(field(0), 40);
  g.record(field(1), 7);
  StateWriter w;
  g.save(w);
  StateReader r(w.bytes());
  restored.load(r);
  r.expect_end();
  CHECK(restored.restart(100) == g.restart(100));
  CHECK(restored.restart(100) == 24);
  std::vector<Vec3> a, b;
  g.predict(a);
  restored.predict(b);
  REQUIRE(a.size() == b.size());
  for (std::size_t n = 0; n < a.size(); ++n) CHECK(a[n] == b[n]);
}

TEST_CASE("the Krylov basis is sized from the last solve: twice its iterations and 10, within [20, longest]",
          "[implicit]") {
  FirstGuess g;
  CHECK(g.restart(100) == 100);  // the first solve, from zero
  g.record(field(0), 3);
  CHECK(g.restart(100) == 20);
  g.record(field(1), 30);
  CHECK(g.restart(100) == 70);
  g.record(field(2), 60);
  CHECK(g.restart(100) == 100);
  CHECK(g.restart(12) == 12);  // never past the solve's own iteration limit
}
