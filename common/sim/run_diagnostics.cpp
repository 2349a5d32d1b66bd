#include "run_diagnostics.hpp"

#include "cross_section.hpp"
#include "geometry.hpp"
#include "strain_histogram.hpp"
#include "vtk_writer.hpp"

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

RunDiagnostics::RunDiagnostics(const Scene& sc, const MembraneForces& membrane, const Positions& x0,
                               long steps, WorkCounters& work)
    : sc_(sc), membrane_(membrane), elastic_(membrane.elastic()), work_(work), steps_(steps) {
  const double dt = sc.time.dt;
  stride_ = std::max(1L, std::lround(sc.outputs.every / dt));
  histogram_steps_ = steps_of(sc.outputs.histogram_times, dt, steps);
  profile_steps_ = steps_of(sc.outputs.profile_times, dt, steps);
  snapshot_steps_ = steps_of(sc.outputs.snapshot_times, dt, steps);
  // Elements must still cross the plane of shear in both configurations: a lag of ~0.005/gamma_dot
  // turns the membrane by ~0.003 rad, a fraction of one element.
  if (sc.outputs.tank_treading) tank_lag_ = std::min(steps, std::max(1L, std::lround(0.005 / dt)));
  V0_ = enclosed_volume(x0, elastic_.triangles());
  A0_ = elastic_.reference_area();
}

// A tank-treading period needs a steady shape, so a job asking for one also follows the
// inclination (one section per sample) to know whether the capsule tumbles.
bool RunDiagnostics::wants_section() const {
  return sc_.outputs.taylor || sc_.outputs.inclination || sc_.outputs.reference != Reference::none ||
         sc_.outputs.tank_treading;
}

std::optional<std::string> RunDiagnostics::at_step(long step, double t, const Positions& x,
                                                   ResultSink& sink) {
  const auto& tris = elastic_.triangles();
  const OutputSpec& o = sc_.outputs;
  if (tank_lag_ > 0 && step == steps_ - tank_lag_) x_tank_ = x;

  const bool series_due = (step % stride_ == 0) || step == steps_;
  const bool any_series = wants_section() || o.area || o.volume || o.element_area || o.energy;
  if (series_due && any_series) {
    Sample s;
    s.t = t;
    if (wants_section()) {
      const double zc = volume_centroid(x, tris).z();
      const SectionShape shape = section_shape(cut_section(x, tris, zc));
      ++work_.section_cuts;
      if (o.taylor || o.reference != Reference::none) s.values["taylor_D"] = shape.taylor_D;
      if (o.inclination) s.values["inclination_deg"] = shape.inclination_deg;
      sample_times_.push_back(t);
      sample_D_.push_back(shape.taylor_D);
      orientation_.add(t, shape.inclination_deg, shape.taylor_D);
    }
    if (o.area) s.values["area_ratio"] = surface_area(x, tris) / A0_;
    if (o.volume) s.values["volume_ratio"] = enclosed_volume(x, tris) / V0_;
    if (o.element_area) {
      element_areas(x, tris, areas_);
      double lo = 1e300, hi = 0;
      const auto& A0 = elastic_.reference_areas();
      for (std::size_t e = 0; e < areas_.size(); ++e) {
        lo = std::min(lo, areas_[e] / A0[e]);
        hi = std::max(hi, areas_[e] / A0[e]);
      }
      s.values["element_area_min"] = lo;
      s.values["element_area_max"] = hi;
    }
    if (o.energy) {
      s.values["energy"] = elastic_.energy(x);
      if (const auto* b = membrane_.bending()) s.values["bending_energy"] = b->energy(x);
    }
    for (const auto& [k, v] : s.values)
      if (!std::isfinite(v)) return "non-finite " + k;
    if (!s.values.empty()) sink.on_sample(s);
  }
  if (histogram_steps_.count(step)) {
    element_areas(x, tris, areas_);
    sink.on_histogram(t, strain_histogram(areas_, elastic_.reference_areas(), o.histogram_bin_width));
    ++work_.histograms;
  }
  if (profile_steps_.count(step)) {
    const double zc = volume_centroid(x, tris).z();
    sink.on_profile(Profile{t, section_loops(x, tris, zc)});
    ++work_.profiles;
    ++work_.section_cuts;
  }
  if (snapshot_steps_.count(step)) {
    element_areas(x, tris, areas_);
    std::vector<double> ratio(areas_.size());
    const auto& A0 = elastic_.reference_areas();
    for (std::size_t e = 0; e < ratio.size(); ++e) ratio[e] = areas_[e] / A0[e];
    std::ostringstream title;
    title << sc_.name << " t=" << t;
    sink.on_snapshot(t, membrane_vtk(x, tris, ratio, title.str()));
    ++work_.snapshots;
  }
  return std::nullopt;
}

std::optional<TankTreading> RunDiagnostics::tank_treading(const Positions& x_end, double dt) const {
  if (!x_tank_) return std::nullopt;
  return tank_treading_period(*x_tank_, x_end, elastic_.triangles(), double(tank_lag_) * dt);
}

}  // namespace ghostflow::sim
