#pragma once
// Scenes shared by the engine's validation tests: a capsule in the paper's 4a box, Stokes,
// force planes, two threads, the series the checks read.
#include "sim/scene.hpp"

namespace ghostflow::test {

inline sim::Scene sphere_scene(sim::LawType law, double G, int grid, double dt, double end) {
  sim::Scene sc;
  sc.name = "test";
  sc.capsule().membrane.law = law;
  sc.capsule().membrane.G = G;
  sc.capsule().membrane.beta = 10;
  sc.domain.grid = grid;
  sc.time.dt = dt;
  sc.time.end = end;
  sc.numerics.threads = 2;
  sc.numerics.planning = sim::FftPlanning::estimate;
  sc.outputs.every = 0.01;
  sc.outputs.series = {sim::Observable::taylor, sim::Observable::volume};
  return sc;
}

}  // namespace ghostflow::test
