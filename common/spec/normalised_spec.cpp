// The normalised spec a result reports (every default filled in, physical inputs echoed next to
// the dimensionless numbers derived from them), and the scene read back from one.
#include "normalised_spec.hpp"

#include "job_spec.hpp"

#include "enum_names.hpp"
#include "sim/time/integrator_traits.hpp"
#include "sim/diagnostics/observables.hpp"

namespace ghostflow::spec {

using json = nlohmann::json;

namespace {

json capsule_json(const sim::CapsuleSpec& c, const json& original) {
  json shape = {{"type", name_of(c.shape.type)}};
  if (c.shape.type == sim::ShapeType::spheroid) shape["aspect"] = c.shape.aspect;
  if (c.shape.type != sim::ShapeType::sphere) {
    shape["tilt_deg"] = c.shape.tilt_deg;
    shape["reference_radius"] = name_of(c.shape.reference_radius);
  }
  const auto& m = c.membrane;
  json membrane = {{"law", name_of(m.law)}, {"G", m.G}};
  switch (m.law) {
    case sim::LawType::neo_hookean: break;
    case sim::LawType::evans_skalak:
      membrane["beta"] = m.beta;
      if (m.area_discretisation != sim::AreaDiscretisation::element)
        membrane["area_discretisation"] = name_of(m.area_discretisation);
      break;
    case sim::LawType::skalak: membrane["C"] = m.C; break;
    case sim::LawType::quadratic: membrane["alpha"] = m.alpha; break;
  }
  if (m.bending.modulus > 0)
    membrane["bending"] = {{"modulus", m.bending.modulus}, {"spontaneous_curvature", m.bending.spontaneous_curvature}};
  if (m.global_area_modulus > 0) membrane["global_area_modulus"] = m.global_area_modulus;
  if (m.inflation > 0) membrane["inflation"] = m.inflation;
  // Physical inputs are reported next to the G (and beta) derived from them: both forms.
  const json::json_pointer physical("/membrane/physical");
  if (original.is_object() && original.contains(physical)) membrane["physical"] = original.at(physical);
  return {{"shape", shape},
          {"center", c.center},
          {"mesh", {{"type", name_of(c.mesh.type)}, {"n", c.mesh.n}}},
          {"membrane", membrane}};
}

}  // namespace

sim::Scene parse_normalised(const json& normalised) {
  json job = normalised;
  const auto drop_physical = [](json& capsule) {
    if (capsule.is_object() && capsule.contains("membrane") && capsule["membrane"].is_object())
      capsule["membrane"].erase("physical");
  };
  if (job.is_object() && job.contains("capsule")) drop_physical(job["capsule"]);
  if (job.is_object() && job.contains("capsules") && job["capsules"].is_array())
    for (auto& c : job["capsules"]) drop_physical(c);
  return parse_job(job);
}

json normalised_spec(const sim::Scene& s, const json& original) {
  // One capsule keeps the shorthand (every stored one-capsule spec reads as before); several are
  // an array, each with its own physical inputs echoed.
  json capsules;
  if (original.is_object() && original.contains("capsules") && original["capsules"].is_array()) {
    capsules = json::array();
    for (std::size_t i = 0; i < s.capsules.size(); ++i)
      capsules.push_back(capsule_json(s.capsules[i], i < original["capsules"].size() ? original["capsules"][i] : json()));
  } else {
    capsules = capsule_json(s.capsule(), original.is_object() ? original.value("capsule", json()) : json());
  }

  const auto& o = s.outputs;
  json series = json::array();
  for (const sim::Observable ob : o.series) series.push_back(sim::info(ob).name);
  json outputs = {{"every", o.every}, {"series", series}, {"reference", name_of(o.reference)},
                  {"tank_treading", o.tank_treading}};
  if (!o.histogram_times.empty())
    outputs["histograms"] = {{"times", o.histogram_times}, {"bin_width", o.histogram_bin_width}};
  if (!o.profile_times.empty()) outputs["profiles"] = {{"times", o.profile_times}};
  if (!o.snapshot_times.empty()) outputs["snapshots"] = {{"times", o.snapshot_times}};
  if (o.companion != sim::CompanionAxis::none) {
    json e = {{"companion", name_of(o.companion)}, {"quantity", o.tolerance_quantity}};
    if (o.tolerance > 0) e["tolerance"] = o.tolerance;
    outputs["error_estimate"] = e;
  }

  json numerics = {{"symbols", name_of(s.numerics.symbols)},
                   {"kernel", name_of(s.numerics.kernel)},
                   {"integrator", name_of(s.numerics.integrator)},
                   {"fft_planning", name_of(s.numerics.planning)},
                   {"threads", s.numerics.threads}};
  if (sim::linearly_implicit(s.numerics.integrator)) {
    numerics["implicit_tolerance"] = s.numerics.implicit_tolerance;
    numerics["implicit_max_iterations"] = s.numerics.implicit_max_iterations;
  }

  return {
      {"name", s.name},
      {capsules.is_array() ? "capsules" : "capsule", capsules},
      {"flow", {{"type", "simple_shear"}, {"driver", name_of(s.flow.driver)}, {"reynolds", s.flow.reynolds}}},
      {"domain", {{"box", s.domain.box}, {"grid", s.domain.grid}}},
      {"numerics", numerics},
      {"time", {{"dt", s.time.dt_auto ? json("auto") : json(s.time.dt)}, {"end", s.time.end}}},
      {"outputs", outputs},
  };
}

}  // namespace ghostflow::spec
