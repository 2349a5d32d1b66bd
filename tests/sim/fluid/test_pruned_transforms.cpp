// The pruned transforms give FFTW's full Stokes solve on every touched row (the only ones the
// interpolation reads) for forces on those rows only (where the membrane spreads them), and
// decline when nearly every row is touched.
#include "sim/fluid/fluid_solver.hpp"
#include "sim/fluid/pruned_transforms.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace ghostflow::sim;

namespace {

// Rows of an ellipse-shaped patch centred at (cx, cy) with half-widths (rx, ry) cells, wrapping
// across the periodic seams as a capsule near the box edge does.
std::vector<std::uint8_t> patch_rows(const PeriodicGrid& g, double cx, double cy, double rx, double ry) {
  std::vector<std::uint8_t> rows(std::size_t(g.n) * g.n, 0);
  for (int i = -g.n; i < 2 * g.n; ++i)
    for (int j = -g.n; j < 2 * g.n; ++j) {
      const double u = (i - cx) / rx, v = (j - cy) / ry;
      if (u * u + v * v <= 1.0) rows[std::size_t(g.wrap(i)) * g.n + g.wrap(j)] = 1;
    }
  return rows;
}

// The Stokes solution of random forces on `rows`, pruned and not, compared on those rows.
double largest_difference_on_rows(int n, const std::vector<std::uint8_t>& rows, bool& pruned) {
  const PeriodicGrid g(n, 4.0);
  FluidOptions o;
  o.planning = FftPlanning::estimate;
  o.threads = 2;
  auto full = make_fluid_solver(g, o);
  auto part = make_fluid_solver(g, o);
  full->clear_forces();
  part->clear_forces();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          full->force(c)[g.at(i, j, k)] = part->force(c)[g.at(i, j, k)] = rows[std::size_t(i) * n + j] ? uniform(rng) : 0.0;
  full->solve();
  part->solve(&rows);
  std::vector<double> real_sample(g.real_size()), complex_sample(g.real_size());
  PrunedTransforms probe(g, real_sample.data(), complex_sample.data(), FftPlanning::estimate, 1);
  pruned = probe.worth_it(rows);
  double diff = 0, scale = 0;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (!rows[std::size_t(i) * n + j]) continue;
        for (int k = 0; k < n; ++k) {
          const std::size_t at = g.at(i, j, k);
          diff = std::max(diff, std::abs(full->velocity(c)[at] - part->velocity(c)[at]));
          scale = std::max(scale, std::abs(full->velocity(c)[at]));
        }
      }
  return diff / scale;
}

}  // namespace

TEST_CASE("the pruned transforms give the full Stokes solve on every touched row, across the periodic seams", "[fluid]") {
  for (const int n : {16, 20, 32}) {
    INFO("N = " << n);
    bool pruned = false;
    // A capsule-sized patch straddling the x = 0 and y = 0 seams.
    const double d = largest_difference_on_rows(n, patch_rows(PeriodicGrid(n, 4.0), 1.0, n - 2.0, 0.25 * n, 0.2 * n), pruned);
    CHECK(pruned);
    CHECK(d < 1e-13);
  }
}

TEST_CASE("the pruned transforms decline when nearly every row is touched, and the solve is then the full one", "[fluid]") {
  const int n = 16;
  bool pruned = true;
  const double d = largest_difference_on_rows(n, std::vector<std::uint8_t>(std::size_t(n) * n, 1), pruned);
  CHECK_FALSE(pruned);
  CHECK(d == 0.0);
}
