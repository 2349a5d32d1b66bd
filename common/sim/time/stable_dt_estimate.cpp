#include "sim/time/stable_dt_estimate.hpp"

#include "sim/membrane/initial_mesh.hpp"

#include <cmath>
#include <random>

namespace ghostflow::sim {

namespace {

double normalise(std::vector<Vec3>& a) {
  double s = 0;
  for (const auto& p : a) s += p.squaredNorm();
  s = std::sqrt(s);
  for (auto& p : a) p /= s;
  return s;
}

}  // namespace

StableDtEstimate estimate_stable_dt(CoupledSystem& sys, const Positions& x, int max_iterations) {
  const std::size_t nn = x.size();
  std::vector<Vec3> v(nn), dF, w;
  std::mt19937 rng(12345);
  std::normal_distribution<double> gauss;
  for (auto& p : v) p = Vec3(gauss(rng), gauss(rng), gauss(rng));
  normalise(v);

  StableDtEstimate out;
  double mu_prev = 0;
  for (int it = 0; it < max_iterations; ++it) {
    // dF = -H v; the velocity response to it is -S H v, and we iterate on S H.
    sys.membrane().force_derivative(x, v, dF);
    for (auto& f : dF) f = -f;
    sys.mobility(x, dF, w);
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

StableDtEstimate estimate_stable_dt(const Scene& scene, int max_iterations) {
  Scene sc = scene;
  sc.numerics.planning = FftPlanning::estimate;
  // Stokes: the linearised explicit step is a Stokes one whatever the job's Reynolds number.
  sc.flow.reynolds = 0;
  const auto meshes = build_capsule_meshes(sc);
  WorkCounters work;
  CoupledSystem sys(sc, meshes, work);
  return estimate_stable_dt(sys, concatenate(meshes).nodes, max_iterations);
}

}  // namespace ghostflow::sim
