// Strain histogram: zero-centred bins, reference-area weights summing to 1.
#include <catch2/catch.hpp>

#include "sim/diagnostics/strain_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>

using namespace ghostflow::sim;

TEST_CASE("strain histogram weights sum to 1 and bins are centred on multiples of the width", "[histogram]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ref(0.5, 2.0), strain(-0.03, 0.05);
  std::vector<double> a0(5000), a(5000);
  for (std::size_t e = 0; e < a0.size(); ++e) {
    a0[e] = ref(rng);
    a[e] = a0[e] * (1 + strain(rng));
  }
  const double w = 0.005;
  const StrainHistogram h = strain_histogram(a, a0, w);
  const double sum = std::accumulate(h.weights.begin(), h.weights.end(), 0.0);
  std::cout << "[measured] " << h.centres.size() << " bins from " << h.centres.front() << " to " << h.centres.back()
            << ", weights sum " << sum << "\n";
  CHECK(sum == Approx(1.0).epsilon(1e-12));
  REQUIRE(h.centres.size() == h.weights.size());
  CHECK(h.bin_width == w);
  double off = 0;
  for (double c : h.centres) off = std::max(off, std::abs(c / w - std::round(c / w)));
  CHECK(off < 1e-9);
  CHECK(std::find(h.centres.begin(), h.centres.end(), 0.0) != h.centres.end());  // a bin at zero
  // Strains from -3% to +5% cover bins -6..10.
  CHECK(h.centres.front() == Approx(-0.03));
  CHECK(h.centres.back() == Approx(0.05));
}

TEST_CASE("a uniform +1% area change lands in the bin centred at 0.01 (k=2 for w=0.005)", "[histogram]") {
  const std::vector<double> a0 = {1.0, 2.0, 0.5, 3.0};
  std::vector<double> a;
  for (double x : a0) a.push_back(1.01 * x);
  const StrainHistogram h = strain_histogram(a, a0, 0.005);
  std::cout << "[measured] +1%: " << h.centres.size() << " bin(s), centre " << h.centres[0] << ", weight "
            << h.weights[0] << "\n";
  REQUIRE(h.centres.size() == 1);
  CHECK(h.centres[0] == Approx(0.01).epsilon(1e-12));
  CHECK(h.weights[0] == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("bin edges round half up: E_h = +w/2 goes to bin 1, -w/2 to bin 0", "[histogram]") {
  // w = 0.25 and areas 1.125, 0.875 make E_h = +-0.125 exactly representable.
  const StrainHistogram h = strain_histogram({1.125, 0.875, 1.0}, {1.0, 1.0, 1.0}, 0.25);
  std::cout << "[measured] half-width edges: centres";
  for (double c : h.centres) std::cout << ' ' << c;
  std::cout << ", weights";
  for (double x : h.weights) std::cout << ' ' << x;
  std::cout << "\n";
  REQUIRE(h.centres.size() == 2);
  CHECK(h.centres[0] == 0.0);
  CHECK(h.centres[1] == 0.25);
  CHECK(h.weights[0] == Approx(2.0 / 3.0));
  CHECK(h.weights[1] == Approx(1.0 / 3.0));
}

TEST_CASE("empty bins between occupied ones are kept, and weights are reference-area fractions", "[histogram]") {
  // Element 0 (area 3) unstrained, element 1 (area 1) at +3 bins.
  const StrainHistogram h = strain_histogram({3.0, 1.03}, {3.0, 1.0}, 0.01);
  std::cout << "[measured] gap histogram: " << h.weights.size() << " bins, weights " << h.weights.front() << " ... "
            << h.weights.back() << "\n";
  REQUIRE(h.weights.size() == 4);
  CHECK(h.weights[0] == Approx(0.75));
  CHECK(h.weights[1] == 0.0);
  CHECK(h.weights[2] == 0.0);
  CHECK(h.weights[3] == Approx(0.25));
  CHECK(h.centres[3] == Approx(0.03));
}

TEST_CASE("strain histogram rejects mismatched inputs and a non-positive bin width", "[histogram]") {
  CHECK_THROWS(strain_histogram({1.0}, {1.0, 1.0}, 0.005));
  CHECK_THROWS(strain_histogram({1.0}, {1.0}, 0.0));
  CHECK(strain_histogram({}, {}, 0.005).weights.empty());
}
