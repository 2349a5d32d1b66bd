#pragma once
// Where the engine sends what it measures. The engine knows nothing of the destination: SQLite in
// the daemon, stdout in `ghostflowd run`, memory in tests.
#include "sim/diagnostics/strain_histogram.hpp"
#include "sim/types.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ghostflow::sim {

// One sample of the time series: only the fields the job asked for are present. Capsule 0's
// columns have their plain names ("taylor_D"), capsule c's are named capsule_column(name, c)
// ("taylor_D@1", observables.hpp), so that one sample holds every capsule at one time.
struct Sample {
  double t = 0;
  std::map<std::string, double> values;  // e.g. "taylor_D", "inclination_deg", "area_ratio"
};

struct Profile {
  double t = 0;
  std::vector<std::vector<Eigen::Vector2d>> loops;  // shear-plane section, in box coordinates
  int capsule = 0;                                  // which capsule of the run it cuts
};

struct Progress {
  long step = 0;
  long steps_total = 0;
  double t = 0;
  double wall_s = 0;
  // While the job's companion runs (after the job's own steps): the companion's gamma_dot t. The
  // job's `t` then stays at its end, so that progress never goes back.
  std::optional<double> companion_t = std::nullopt;
};

// A run's state at the end of a step, from which run_simulation goes on as if it had never
// stopped (run_checkpoint.hpp says what is in it). Opaque bytes to everyone but the engine.
struct Checkpoint {
  long step = 0;
  double t = 0;
  std::string state;
};

class ResultSink {
 public:
  virtual ~ResultSink() = default;
  virtual void on_sample(const Sample& s) = 0;
  virtual void on_histogram(double t, const StrainHistogram& h) = 0;
  virtual void on_profile(const Profile& p) = 0;
  virtual void on_snapshot(double t, const std::string& vtk) = 0;
  virtual void on_progress(const Progress& p) = 0;
  // Polled once per step: true stops the run (cancellation within one step).
  virtual bool cancel_requested() { return false; }
  // Asked at the end of every step (after its samples and progress) and once more when the run
  // stops on a cancel request (`stopping`): true makes the engine hand its state to
  // on_checkpoint(). Everything the sink received before is part of that state.
  virtual bool checkpoint_due(bool /*stopping*/) { return false; }
  virtual void on_checkpoint(const Checkpoint& /*c*/) {}
};

// A sink that keeps everything in memory (tests, `ghostflowd run`).
class MemorySink : public ResultSink {
 public:
  std::vector<Sample> samples;
  std::vector<std::pair<double, StrainHistogram>> histograms;
  std::vector<Profile> profiles;
  std::vector<std::pair<double, std::string>> snapshots;
  Progress last_progress;
  void on_sample(const Sample& s) override { samples.push_back(s); }
  void on_histogram(double t, const StrainHistogram& h) override { histograms.emplace_back(t, h); }
  void on_profile(const Profile& p) override { profiles.push_back(p); }
  void on_snapshot(double t, const std::string& vtk) override { snapshots.emplace_back(t, vtk); }
  void on_progress(const Progress& p) override { last_progress = p; }
};

}  // namespace ghostflow::sim
