#include "sim/run/companion_run.hpp"

#include "sim/membrane/initial_mesh.hpp"
#include "sim/time/integrator_traits.hpp"
#include "sim/fluid/periodic_grid.hpp"

#include <algorithm>
#include <cmath>

namespace ghostflow::sim {

namespace {

constexpr int min_grid = 8;
// A companion dt must stay this far inside the explicit limit (the auto rule's own margin).
constexpr double stability_margin = 0.8;

// Largest extent of any capsule along x, y or z, from its initial mesh.
double largest_extent(const Scene& sc) {
  double extent = 0;
  for (const TriMesh& m : build_capsule_meshes(sc)) {
    Vec3 lo = m.nodes.front(), hi = m.nodes.front();
    for (const Vec3& p : m.nodes) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    extent = std::max(extent, (hi - lo).maxCoeff());
  }
  return extent;
}

int even(double n) { return 2 * int(std::lround(n / 2)); }

// The coarser grid: N/2, else 2N/3, as long as the capsule plus the kernel's reach (4h) fits and
// h stays within what a job may have.
std::optional<int> coarser_grid(const Scene& sc, std::string* why_not) {
  const double extent = largest_extent(sc);
  for (const double ratio : {2.0, 1.5}) {
    const int n = even(sc.domain.grid / ratio);
    if (n >= min_grid && n < sc.domain.grid && extent + 4 * sc.domain.box / n < sc.domain.box &&
        sc.domain.box / n <= max_grid_spacing)
      return n;
  }
  if (why_not)
    *why_not = "no coarser grid than " + std::to_string(sc.domain.grid) +
               " is even, at least 8, no coarser than a and leaves room in the box for the capsule plus 4 grid "
               "spacings: use "
               "{\"companion\": \"dt\"} or \"mesh\", or refine the grid";
  return std::nullopt;
}

bool whole_steps(double end, double dt) {
  const double steps = std::round(end / dt);
  return steps >= 1 && std::abs(steps * dt - end) <= 1e-9 * end;
}

}  // namespace

double formal_order(CompanionAxis axis, Integrator integrator) {
  switch (axis) {
    case CompanionAxis::mesh: return 2;  // flat-triangle forces: second order in element size
    case CompanionAxis::dt: return integrator_traits(integrator).order;
    default: return 1;  // the immersed boundary grid: first order in h
  }
}

const char* to_string(CompanionAxis axis) {
  switch (axis) {
    case CompanionAxis::grid: return "grid";
    case CompanionAxis::dt: return "dt";
    case CompanionAxis::mesh: return "mesh";
    case CompanionAxis::none: break;
  }
  return "none";
}

double CompanionSibling::error_factor() const {
  const double rp = std::pow(ratio, order);
  return finer ? rp / (rp - 1) : 1 / (rp - 1);
}

std::optional<CompanionSibling> companion_sibling(const Scene& job, std::string* why_not) {
  CompanionSibling s;
  s.axis = job.outputs.companion;
  if (s.axis == CompanionAxis::none) return std::nullopt;
  s.order = formal_order(s.axis, job.numerics.integrator);
  Scene& c = s.scene;
  c = job;
  // A companion keeps what the final values are read from and nothing else.
  c.name = job.name + " (companion)";
  c.outputs.companion = CompanionAxis::none;
  c.outputs.tolerance = 0;
  c.outputs.reference = Reference::none;
  c.outputs.profile_times.clear();
  c.outputs.snapshot_times.clear();
  switch (s.axis) {
    case CompanionAxis::grid: {
      const auto n = coarser_grid(job, why_not);
      if (!n) return std::nullopt;
      s.ratio = double(job.domain.grid) / *n;
      c.domain.grid = *n;
      break;
    }
    case CompanionAxis::mesh: {
      for (auto& capsule : c.capsules) capsule.mesh.n = std::max(2, int(std::lround(capsule.mesh.n * 2.0 / 3.0)));
      if (c.capsule().mesh.n >= job.capsule().mesh.n) {
        if (why_not) *why_not = "mesh n = " + std::to_string(job.capsule().mesh.n) + " has no coarser mesh";
        return std::nullopt;
      }
      s.ratio = double(job.capsule().mesh.n) / c.capsule().mesh.n;
      break;
    }
    case CompanionAxis::dt: {
      // Twice the step where it stays stable and divides the run; else half of it.
      const TimeStepChoice predicted = predict_time_step(job);
      const double limit = linearly_implicit(job.numerics.integrator) ? 0.0
                           : predicted.explicit_limit > 0            ? predicted.explicit_limit
                                                                     : rule_of_thumb_explicit_limit(job);
      const bool coarser_ok =
          (limit <= 0 || 2 * predicted.dt <= stability_margin * limit) && whole_steps(job.time.end, 2 * predicted.dt);
      s.ratio = 2;
      s.finer = !coarser_ok;
      s.dt_factor = coarser_ok ? 2.0 : 0.5;
      break;
    }
    case CompanionAxis::none: return std::nullopt;
  }
  // The companion's dt is the job's (times dt_factor), fixed: for dt auto it is set once the job
  // has resolved its own, so that only the companion's axis differs.
  c.time.dt_auto = false;
  c.time.dt = job.time.dt * s.dt_factor;
  return s;
}

namespace {

// The companion's outputs: its last sample and its histograms, for the final values; progress and
// cancellation go to the job's sink, its steps counted after the job's own.
class CompanionSink : public MemorySink {
 public:
  // `job_end`: the job's gamma_dot t at its end, `job_wall_s` the wall time its own steps took.
  CompanionSink(ResultSink& job, long job_steps, double job_end, double job_wall_s)
      : job_(job), job_steps_(job_steps), job_end_(job_end), job_wall_s_(job_wall_s) {}
  void on_sample(const Sample& s) override { samples.assign(1, s); }
  void on_profile(const Profile&) override {}
  void on_snapshot(double, const std::string&) override {}
  void on_progress(const Progress& p) override {
    job_.on_progress(Progress{job_steps_ + p.step, job_steps_ + p.steps_total, job_end_, job_wall_s_ + p.wall_s, p.t});
  }
  bool cancel_requested() override { return job_.cancel_requested(); }

 private:
  ResultSink& job_;
  long job_steps_;
  double job_end_, job_wall_s_;
};

// The job's own sink, with the companion's steps added to every progress report's total, so that
// the job's progress and ETA count both runs from the start.
class SharedProgressSink : public ResultSink {
 public:
  SharedProgressSink(ResultSink& sink, double companion_steps_per_step)
      : sink_(sink), share_(companion_steps_per_step) {}
  void on_sample(const Sample& s) override { sink_.on_sample(s); }
  void on_histogram(double t, const StrainHistogram& h) override { sink_.on_histogram(t, h); }
  void on_profile(const Profile& p) override { sink_.on_profile(p); }
  void on_snapshot(double t, const std::string& vtk) override { sink_.on_snapshot(t, vtk); }
  void on_progress(const Progress& p) override {
    Progress shared = p;
    shared.steps_total = p.steps_total + std::lround(double(p.steps_total) * share_);
    sink_.on_progress(shared);
  }
  bool cancel_requested() override { return sink_.cancel_requested(); }
  bool checkpoint_due(bool stopping) override { return sink_.checkpoint_due(stopping); }
  void on_checkpoint(const Checkpoint& c) override { sink_.on_checkpoint(c); }

 private:
  ResultSink& sink_;
  double share_;
};

}  // namespace

std::shared_ptr<const CompanionRun> run_companion(const CompanionSibling& sibling, double job_dt, long job_steps,
                                                  ResultSink& job_sink, double job_end, double job_wall_s) {
  auto run = std::make_shared<CompanionRun>();
  run->sibling = sibling;
  run->sibling.scene.time.dt = job_dt * sibling.dt_factor;
  CompanionSink sink(job_sink, job_steps, job_end, job_wall_s);
  run->summary = run_simulation_reporting_errors(run->sibling.scene, sink);
  run->sink.samples = std::move(sink.samples);
  run->sink.histograms = std::move(sink.histograms);
  return run;
}

RunSummary run_with_companion(const Scene& scene, ResultSink& sink, const Checkpoint* resume) {
  std::string why_not;
  const auto sibling = companion_sibling(scene, &why_not);
  if (!sibling) return run_simulation(scene, sink, resume);
  SharedProgressSink shared(sink, 1.0 / sibling->dt_factor);
  RunSummary r = run_simulation(scene, shared, resume);
  if (r.status != RunSummary::Status::succeeded) return r;
  r.companion = run_companion(*sibling, r.time_step.dt, r.steps, sink, r.final_t, r.wall_s);
  if (r.companion->summary.status == RunSummary::Status::cancelled) {
    // Asked to stop while the companion ran: the job as asked did not finish (a daemon shutting
    // down requeues it); what the job itself recorded is kept.
    r.status = RunSummary::Status::cancelled;
    r.error_code = "cancelled";
    r.error_message = "cancelled during the companion run (after the job's own " + std::to_string(r.steps) + " steps)";
  }
  return r;
}

}  // namespace ghostflow::sim
