#include "admission/cost_calibration.hpp"

#include "sim/membrane/initial_mesh.hpp"
#include "sim/coupling/coupled_system.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>

namespace ghostflow::server {
namespace {

using Clock = std::chrono::steady_clock;

// Seconds per step of the engine's velocity evaluation for one small Stokes scene.
double step_seconds(int grid, int mesh_n) {
  sim::Scene sc;
  sc.name = "calibration";
  sc.capsule().mesh.n = mesh_n;
  sc.capsule().membrane.G = 0.05;
  sc.domain.grid = grid;
  sc.time.dt = 0.001;
  sc.numerics.threads = 1;
  sc.numerics.planning = sim::FftPlanning::estimate;
  const auto meshes = sim::build_capsule_meshes(sc);
  const sim::TriMesh mesh = sim::concatenate(meshes);
  sim::WorkCounters work;
  sim::CoupledSystem sys(sc, meshes, work);
  std::vector<sim::Vec3> u, u_mem;
  sys.velocity(mesh.nodes, u, u_mem);  // warm-up
  const int reps = 8;
  const auto t0 = Clock::now();
  for (int r = 0; r < reps; ++r) sys.velocity(mesh.nodes, u, u_mem);
  return std::chrono::duration<double>(Clock::now() - t0).count() / reps;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

CostConstants calibrate_cost_model() {
  // Three scenes that separate the two costs: grid-bound, node-bound and both small.
  const int scenes[3][2] = {{32, 8}, {16, 24}, {24, 16}};
  Eigen::Matrix<double, 3, 2> A;
  Eigen::Vector3d b;
  for (int i = 0; i < 3; ++i) {
    const double N = scenes[i][0];
    const int n = scenes[i][1];
    A(i, 0) = N * N * N * std::log2(N);
    A(i, 1) = 6.0 * n * n + 2;
    b(i) = step_seconds(scenes[i][0], n);
  }
  // Least squares on relative residuals, so the small scene weighs as much as the large ones.
  const Eigen::Vector3d w = b.cwiseInverse();
  const Eigen::Vector2d x = (w.asDiagonal() * A).colPivHouseholderQr().solve(w.asDiagonal() * b);
  CostConstants c;
  if (x(0) > 0 && x(1) > 0 && std::isfinite(x(0)) && std::isfinite(x(1))) {
    c.fluid_s_per_unit = x(0);
    c.node_s = x(1);
    c.source = "calibrated " + utc_now();
  }
  return c;
}

CostConstants load_or_calibrate(const std::filesystem::path& data_dir) {
  const auto path = data_dir / "cost_model.json";
  try {
    std::ifstream in(path);
    if (in) {
      const auto j = nlohmann::json::parse(in);
      CostConstants c;
      c.fluid_s_per_unit = j.at("fluid_s_per_unit").get<double>();
      c.node_s = j.at("node_s").get<double>();
      c.source = j.at("source").get<std::string>();
      if (c.fluid_s_per_unit > 0 && c.node_s > 0) return c;
    }
  } catch (const std::exception& e) {
    spdlog::warn("cost_model.unreadable path={} error={}: calibrating again", path.string(), e.what());
  }
  const auto t0 = Clock::now();
  const CostConstants c = calibrate_cost_model();
  spdlog::info("cost_model.calibrated fluid_s_per_unit={:.3e} node_s={:.3e} seconds={:.2f}", c.fluid_s_per_unit,
               c.node_s, std::chrono::duration<double>(Clock::now() - t0).count());
  std::ofstream out(path);
  out << nlohmann::json{{"fluid_s_per_unit", c.fluid_s_per_unit}, {"node_s", c.node_s}, {"source", c.source}}.dump(2)
      << "\n";
  return c;
}

}  // namespace ghostflow::server
