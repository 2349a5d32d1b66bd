#pragma once
// Scenes shared by the engine's validation tests: a capsule in the paper's 4a box, Stokes,
// force planes, two threads, the series the checks read.
#include "sim/run/result_sink.hpp"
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

// A sink that asks the run to stop once its progress reaches step `n`.
struct CancelAfter : sim::MemorySink {
  long n;
  explicit CancelAfter(long k) : n(k) {}
  bool cancel_requested() override { return last_progress.step >= n; }
};

}  // namespace ghostflow::test
