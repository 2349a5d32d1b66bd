#include "sim/coupling/ib_coupling.hpp"

#include <catch2/catch.hpp>

#include <iostream>
#include <random>

using namespace ghostflow::sim;

namespace {

struct Fixture {
  PeriodicGrid g{16, 4.0};
  std::mt19937 rng{7};
  std::uniform_real_distribution<double> uni{-1.0, 1.0};
  Positions nodes;
  std::vector<Vec3> forces;
  std::vector<double> ux, uy, uz;
  Fixture() {
    for (int n = 0; n < 300; ++n) {
      // Some nodes lie outside [0, L): positions are never wrapped, indices are.
      nodes.emplace_back(2.0 + 3.0 * uni(rng), 2.0 + 3.0 * uni(rng), 2.0 + 3.0 * uni(rng));
      forces.emplace_back(uni(rng), uni(rng), uni(rng));
    }
    for (auto* u : {&ux, &uy, &uz}) {
      u->assign(g.real_size(), 0.0);
      for (int i = 0; i < g.n; ++i)
        for (int j = 0; j < g.n; ++j)
          for (int k = 0; k < g.n; ++k) (*u)[g.at(i, j, k)] = uni(rng);
    }
  }
};

}  // namespace

TEST_CASE("spreading and interpolation are exact adjoints: h^3 <spread F, u> = <F, interp u>",
          "[ib]") {
  Fixture f;
  for (KernelType k : {KernelType::cosine, KernelType::peskin4}) {
    IbCoupling ib(f.g, k, 2);
    ib.locate(f.nodes);
    std::vector<double> fx(f.g.real_size()), fy(f.g.real_size()), fz(f.g.real_size());
    ib.spread(f.forces, fx.data(), fy.data(), fz.data());
    std::vector<Vec3> u;
    ib.interpolate(f.ux.data(), f.uy.data(), f.uz.data(), u);
    double lhs = 0, rhs = 0, scale = 0;
    for (std::size_t i = 0; i < fx.size(); ++i) lhs += fx[i] * f.ux[i] + fy[i] * f.uy[i] + fz[i] * f.uz[i];
    lhs *= f.g.h * f.g.h * f.g.h;
    for (std::size_t n = 0; n < u.size(); ++n) {
      rhs += f.forces[n].dot(u[n]);
      scale += f.forces[n].norm() * u[n].norm();
    }
    const double rel = std::abs(lhs - rhs) / scale;
    std::cout << "adjointness defect (" << (k == KernelType::cosine ? "cosine" : "peskin4")
              << "): " << rel << "\n";
    CHECK(rel < 1e-14);
  }
}

TEST_CASE("spreading conserves the total force", "[ib]") {
  Fixture f;
  IbCoupling ib(f.g, KernelType::cosine, 1);
  ib.locate(f.nodes);
  std::vector<double> fx(f.g.real_size()), fy(f.g.real_size()), fz(f.g.real_size());
  ib.spread(f.forces, fx.data(), fy.data(), fz.data());
  Vec3 grid_total(0, 0, 0), node_total(0, 0, 0);
  for (std::size_t i = 0; i < fx.size(); ++i) grid_total += Vec3(fx[i], fy[i], fz[i]);
  grid_total *= f.g.h * f.g.h * f.g.h;
  for (const auto& F : f.forces) node_total += F;
  CHECK((grid_total - node_total).norm() < 1e-12);
}

TEST_CASE("parallel spreading by slab colours equals the serial result exactly", "[ib]") {
  Fixture f;
  std::vector<double> a(f.g.real_size()), b(f.g.real_size()), dummy1(f.g.real_size()),
      dummy2(f.g.real_size());
  IbCoupling serial(f.g, KernelType::cosine, 1), parallel(f.g, KernelType::cosine, 2);
  serial.locate(f.nodes);
  parallel.locate(f.nodes);
  serial.spread(f.forces, a.data(), dummy1.data(), dummy2.data());
  parallel.spread(f.forces, b.data(), dummy1.data(), dummy2.data());
  CHECK(a == b);
}

TEST_CASE("interpolating a constant field returns it exactly", "[ib]") {
  Fixture f;
  std::vector<double> c(f.g.real_size(), 0.0);
  for (int i = 0; i < f.g.n; ++i)
    for (int j = 0; j < f.g.n; ++j)
      for (int k = 0; k < f.g.n; ++k) c[f.g.at(i, j, k)] = 2.5;
  IbCoupling ib(f.g, KernelType::peskin4, 1);
  ib.locate(f.nodes);
  std::vector<Vec3> u;
  ib.interpolate(c.data(), c.data(), c.data(), u);
  for (const auto& v : u) CHECK((v - Vec3(2.5, 2.5, 2.5)).norm() < 1e-13);
}

TEST_CASE("zero_touched clears every value a spread wrote", "[ib]") {
  Fixture f;
  // Nodes in a small cluster, so the touched region is a fraction of the grid.
  Positions cluster(f.nodes.begin(), f.nodes.begin() + 20);
  for (auto& p : cluster) p = Vec3(1.0, 3.9, 0.1) + 0.2 * p.normalized();
  std::vector<Vec3> forces(f.forces.begin(), f.forces.begin() + 20);
  IbCoupling ib(f.g, KernelType::cosine, 2);
  ib.locate(cluster);
  std::vector<double> fx(f.g.real_size()), fy(f.g.real_size()), fz(f.g.real_size());
  ib.spread(forces, fx.data(), fy.data(), fz.data());
  std::size_t nonzero = 0;
  for (double v : fx) nonzero += v != 0.0;
  REQUIRE(nonzero > 0);
  ib.zero_touched(fx.data(), fy.data(), fz.data());
  for (std::size_t i = 0; i < fx.size(); ++i) {
    CHECK(fx[i] == 0.0);
    CHECK(fy[i] == 0.0);
    CHECK(fz[i] == 0.0);
  }
}

TEST_CASE("zero_touched clears what every spread since the last call wrote, wherever the nodes were located", "[ib]") {
  Fixture f;
  IbCoupling ib(f.g, KernelType::cosine, 2);
  std::vector<double> fx(f.g.real_size()), fy(f.g.real_size()), fz(f.g.real_size());
  // Two spreads from two placements (the second moved across the periodic seams), then one clear.
  Positions moved = f.nodes;
  for (auto& p : moved) p += Vec3(1.7, -2.3, 3.1);
  ib.locate(f.nodes);
  ib.spread(f.forces, fx.data(), fy.data(), fz.data());
  ib.locate(moved);
  ib.spread(f.forces, fx.data(), fy.data(), fz.data());
  ib.zero_touched(fx.data(), fy.data(), fz.data());
  std::size_t left = 0;
  for (std::size_t i = 0; i < fx.size(); ++i) left += fx[i] != 0.0 || fy[i] != 0.0 || fz[i] != 0.0;
  CHECK(left == 0);
  // The current stencils spread again after the clear (an implicit step's products): the next
  // clear still finds what they wrote.
  ib.spread(f.forces, fx.data(), fy.data(), fz.data());
  ib.zero_touched(fx.data(), fy.data(), fz.data());
  left = 0;
  for (std::size_t i = 0; i < fx.size(); ++i) left += fx[i] != 0.0 || fy[i] != 0.0 || fz[i] != 0.0;
  CHECK(left == 0);
}

TEST_CASE("zero_touched leaves alone what no located stencil covers", "[ib]") {
  Fixture f;
  Positions cluster(f.nodes.begin(), f.nodes.begin() + 20);
  for (auto& p : cluster) p = Vec3(1.0, 1.0, 1.0) + 0.2 * p.normalized();
  IbCoupling ib(f.g, KernelType::cosine, 2);
  ib.locate(cluster);
  std::vector<double> fx(f.g.real_size(), 1.0), fy(f.g.real_size(), 1.0), fz(f.g.real_size(), 1.0);
  ib.zero_touched(fx.data(), fy.data(), fz.data());
  // Far from the cluster (cells near x = y = z = 3 of a box of 4): untouched.
  CHECK(fx[f.g.at(12, 12, 12)] == 1.0);
  CHECK(fz[f.g.at(12, 12, 12)] == 1.0);
  // At the cluster: cleared.
  CHECK(fx[f.g.at(4, 4, 4)] == 0.0);
}
