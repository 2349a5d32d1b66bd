#include "sim/diagnostics/run_diagnostics.hpp"

#include "sim/diagnostics/cross_section.hpp"
#include "sim/membrane/geometry.hpp"
#include "sim/diagnostics/observables.hpp"
#include "sim/diagnostics/strain_histogram.hpp"
#include "sim/diagnostics/vtk_writer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ghostflow::sim {
namespace {

std::set<long> steps_of(const std::vector<double>& times, double dt, long steps) {
  std::set<long> out;
  for (double t : times) out.insert(t < 0 ? steps : std::clamp(std::lround(t / dt), 0L, steps));
  return out;
}

}  // namespace

RunDiagnostics::RunDiagnostics(const Scene& sc, std::size_t capsule, const MembraneForces& membrane,
                               const Positions& x0, long steps, WorkCounters& work)
    : sc_(sc), capsule_(capsule), capsule_of_(membrane.capsule(capsule)), work_(work), steps_(steps) {
  const double dt = sc.time.dt;
  stride_ = std::max(1L, std::lround(sc.outputs.every / dt));
  histogram_steps_ = steps_of(sc.outputs.histogram_times, dt, steps);
  profile_steps_ = steps_of(sc.outputs.profile_times, dt, steps);
  // Elements must still cross the plane of shear in both configurations: a lag of ~0.005/gamma_dot
  // turns the membrane by ~0.003 rad, a fraction of one element.
  if (sc.outputs.tank_treading) tank_lag_ = std::min(steps, std::max(1L, std::lround(0.005 / dt)));
  V0_ = enclosed_volume(x0, capsule_of_.triangles());
  A0_ = capsule_of_.reference_area();
  if (wants_section()) {
    std::set<int> nodes;
    for (const auto& tri : capsule_of_.triangles())
      for (const int v : tri) nodes.insert(v);
    phase_.emplace(x0, std::vector<int>(nodes.begin(), nodes.end()), volume_centroid(x0, capsule_of_.triangles()).z());
  }
}

std::optional<MotionSummary> RunDiagnostics::motion() const {
  if (!phase_) return std::nullopt;
  auto m = orientation_.summary();
  const MembranePhaseSummary p = phase_->summary();
  if (!m && p.samples < 2) return m;  // nothing followed yet
  if (!m) {
    m.emplace();
    m->regime = "undetermined";
    m->round_section = true;
  }
  m->membrane_rotation_deg = p.rotation_deg;
  m->membrane_half_turns = p.half_turns;
  m->membrane_period = p.period;
  m->grid = sc_.domain.grid;
  if (last_volume_ratio_) m->volume_change = *last_volume_ratio_ - 1;
  classify_motion(*m);
  return m;
}

void RunDiagnostics::save(StateWriter& w) const {
  w.integer(x_tank_ ? 1 : 0);
  if (x_tank_) w.positions(*x_tank_);
  w.reals(sample_times_);
  w.reals(sample_D_);
  orientation_.save(w);
  if (phase_) phase_->save(w);
  w.optional_real(last_volume_ratio_);
}

void RunDiagnostics::load(StateReader& r) {
  x_tank_.reset();
  if (r.integer() != 0) x_tank_ = r.positions();
  sample_times_ = r.reals();
  sample_D_ = r.reals();
  orientation_.load(r);
  if (phase_) phase_->load(r);
  last_volume_ratio_ = r.optional_real();
}

// A tank-treading period needs a steady shape, so a job asking for one also follows the
// inclination (one section per sample) to know whether the capsule tumbles; so does a job compared
// with linear theory.
bool RunDiagnostics::wants_section() const {
  for (const Observable o : sc_.outputs.series)
    if (info(o).needs_section) return true;
  return sc_.outputs.reference != Reference::none || sc_.outputs.tank_treading;
}

std::optional<std::string> RunDiagnostics::at_step(long step, double t, const Positions& x, Sample& sample,
                                                   ResultSink& sink) {
  const auto& tris = capsule_of_.triangles();
  const OutputSpec& o = sc_.outputs;
  if (tank_lag_ > 0 && step == steps_ - tank_lag_) x_tank_ = x;

  const bool series_due = (step % stride_ == 0) || step == steps_;
  if (series_due && (wants_section() || !o.series.empty())) {
    Sample s;
    s.t = t;
    std::optional<SectionShape> section;
    if (wants_section()) {
      const double zc = volume_centroid(x, tris).z();
      section = section_shape(cut_section(x, tris, zc));
      ++work_.section_cuts;
      sample_times_.push_back(t);
      sample_D_.push_back(section->taylor_D);
      orientation_.add(t, section->inclination_deg, section->taylor_D);
      phase_->add(t, x);
    }
    SampleContext context{x, capsule_of_, V0_, A0_, section ? &*section : nullptr, &areas_};
    if (phase_) context.membrane_phase_deg = phase_->last_deg();
    for (const Observable ob : o.series) record_observable(ob, context, s);
    // The motion block's volume drift, at the last sample only (from the volume series if it has one).
    if (phase_ && step == steps_) {
      const auto v = s.values.find("volume_ratio");
      last_volume_ratio_ = v != s.values.end() ? v->second : enclosed_volume(x, tris) / V0_;
    }
    for (const auto& [k, v] : s.values) {
      if (!std::isfinite(v)) return "non-finite " + k;
      sample.values[capsule_column(k, capsule_)] = v;
    }
  }
  if (histogram_steps_.count(step)) {
    element_areas(x, tris, areas_);
    StrainHistogram h = strain_histogram(areas_, capsule_of_.reference_areas(), o.histogram_bin_width);
    h.capsule = int(capsule_);
    sink.on_histogram(t, h);
    ++work_.histograms;
  }
  if (profile_steps_.count(step)) {
    const double zc = volume_centroid(x, tris).z();
    sink.on_profile(Profile{t, section_loops(x, tris, zc), int(capsule_)});
    ++work_.profiles;
    ++work_.section_cuts;
  }
  return std::nullopt;
}

RunSnapshots::RunSnapshots(const Scene& sc, const MembraneForces& membrane, long steps, WorkCounters& work)
    : sc_(sc), work_(work), steps_(steps_of(sc.outputs.snapshot_times, sc.time.dt, steps)) {
  for (const Capsule& e : membrane.capsules()) {
    tris_.insert(tris_.end(), e.triangles().begin(), e.triangles().end());
    reference_.insert(reference_.end(), e.reference_areas().begin(), e.reference_areas().end());
  }
}

void RunSnapshots::at_step(long step, double t, const Positions& x, ResultSink& sink) {
  if (steps_.count(step)) write(t, x, sink, "");
}

void RunSnapshots::write(double t, const Positions& x, ResultSink& sink, const std::string& what) {
  element_areas(x, tris_, areas_);
  std::vector<double> ratio(areas_.size());
  for (std::size_t e = 0; e < ratio.size(); ++e) ratio[e] = areas_[e] / reference_[e];
  std::ostringstream title;
  title << sc_.name << " t=" << t << (what.empty() ? "" : ", " + what);
  sink.on_snapshot(t, membrane_vtk(x, tris_, ratio, title.str()));
  ++work_.snapshots;
}

std::optional<TankTreading> RunDiagnostics::tank_treading(const Positions& x_end, double dt) const {
  if (!x_tank_) return std::nullopt;
  return tank_treading_period(*x_tank_, x_end, capsule_of_.triangles(), double(tank_lag_) * dt);
}

}  // namespace ghostflow::sim
