#include "stable_dt_estimate.hpp"

#include "fluid_solver.hpp"
#include "ib_coupling.hpp"
#include "membrane_model.hpp"

#include <cmath>
#include <random>

namespace ghostflow::sim {

StableDtEstimate estimate_stable_dt(const TriMesh& mesh, const StrainEnergy& law,
                                    const DomainSpec& domain, const NumericsSpec& numerics,
                                    int max_iterations) {
  const PeriodicGrid g(domain.grid, domain.box);
  FluidOptions fo;
  fo.symbols = numerics.symbols;
  fo.planning = FftPlanning::estimate;
  fo.threads = numerics.threads;
  auto fluid = make_fluid_solver(g, fo);
  MembraneModel membrane(mesh, law, numerics.threads);
  IbCoupling ib(g, numerics.kernel, numerics.threads);
  ib.locate(mesh.nodes);

  const std::size_t nn = mesh.nodes.size();
  std::vector<Vec3> v(nn), fp, fm, w;
  std::mt19937 rng(12345);
  std::normal_distribution<double> gauss;
  for (auto& p : v) p = Vec3(gauss(rng), gauss(rng), gauss(rng));
  auto normalise = [](std::vector<Vec3>& a) {
    double s = 0;
    for (const auto& p : a) s += p.squaredNorm();
    s = std::sqrt(s);
    for (auto& p : a) p /= s;
    return s;
  };
  normalise(v);

  const double eps = 1e-7;
  Positions xp(nn), xm(nn);
  StableDtEstimate out;
  double mu_prev = 0;
  for (int it = 0; it < max_iterations; ++it) {
    for (std::size_t n = 0; n < nn; ++n) {
      xp[n] = mesh.nodes[n] + eps * v[n];
      xm[n] = mesh.nodes[n] - eps * v[n];
    }
    membrane.forces(xp, fp);
    membrane.forces(xm, fm);
    // dF = -H v; the velocity response to it is -S H v, and we iterate on S H.
    for (std::size_t n = 0; n < nn; ++n) fp[n] = -(fp[n] - fm[n]) / (2 * eps);
    fluid->clear_forces();
    ib.spread(fp, *fluid);
    fluid->solve();
    ib.interpolate(*fluid, w);
    const double mu = normalise(w);
    v.swap(w);
    out.mu_max = mu;
    out.iterations = it + 1;
    if (it > 10 && std::abs(mu - mu_prev) < 1e-4 * mu) break;
    mu_prev = mu;
  }
  out.dt_max = out.mu_max > 0 ? 2.0 / out.mu_max : 0.0;
  return out;
}

}  // namespace ghostflow::sim
