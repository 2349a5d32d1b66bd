#include "job_spec.hpp"

#include "enum_names.hpp"
#include "job_checks.hpp"
#include "job_fields.hpp"
#include "sim/membrane/initial_mesh.hpp"
#include "sim/time/integrator_traits.hpp"
#include "sim/run/companion_run.hpp"
#include "sim/membrane/geometry.hpp"
#include "sim/membrane/mesh.hpp"
#include "sim/diagnostics/observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ghostflow::spec {

namespace {

using json = nlohmann::json;

std::string linearly_implicit_integrators() {
  return sim::integrator_names_where([](const sim::IntegratorTraits& t) { return t.linearly_implicit; });
}
std::string stokes_and_navier_stokes_integrators() {
  return sim::integrator_names_where([](const sim::IntegratorTraits& t) { return !t.stokes_only; });
}

// Counts the errors a block of reading adds, so cross-field checks run only on valid inputs.
struct ErrorMark {
  const FieldReader& r;
  std::size_t before = r.error_count();
  bool clean() const { return r.error_count() == before; }
};

// ---------------------------------------------------------------------------------------------
// One function per block of the job, in the order a reader meets them.

bool read_shape(FieldReader r, sim::ShapeSpec& s) {
  ErrorMark mark{r};
  // The other fields depend on the type: without a valid one, reporting them would be noise.
  if (!read_enum(r, doc::shape_type, s.type)) return false;
  if (s.type == sim::ShapeType::spheroid) s.aspect = r.number(doc::aspect).value_or(s.aspect);
  if (s.type != sim::ShapeType::sphere) {
    s.tilt_deg = r.number(doc::tilt).value_or(s.tilt_deg);
    read_enum(r, doc::reference_radius, s.reference_radius);
  }
  r.finish();
  return mark.clean();
}

void read_mesh(FieldReader r, sim::MeshSpec& m) {
  read_enum(r, doc::mesh_type, m.type);
  m.n = r.integer(doc::mesh_n).value_or(m.n);
  r.finish();
}

// The physical inputs as given: eta in cP, gamma_dot in 1/s, a in cm, moduli in dyn/cm.
struct PhysicalInputs {
  std::optional<double> eta_cP, shear_rate, radius, modulus, area_modulus, bending_erg;
};

PhysicalInputs read_physical(FieldReader r, sim::LawType law) {
  PhysicalInputs p;
  p.eta_cP = r.number(doc::viscosity);
  p.shear_rate = r.number(doc::shear_rate);
  p.radius = r.number(doc::radius);
  p.modulus = r.number(doc::modulus);
  if (law == sim::LawType::evans_skalak) p.area_modulus = r.number(doc::area_modulus);
  p.bending_erg = r.number(doc::bending_erg);
  r.finish();
  return p;
}

void read_quadratic(FieldReader& r, sim::MembraneSpec& m) {
  if (r.has(doc::alpha) && r.has(doc::preset)) {
    r.error(r.path_of(doc::preset), "conflicting_fields", "give either alpha or preset, not both");
    r.numbers(doc::alpha);
    r.string(doc::preset);
    return;
  }
  if (r.has(doc::preset)) {
    if (r.string(doc::preset)) m.alpha = {0.0, 2.0 / 3.0, 1.0 / 3.0};  // eq 23, in units of Eh
    return;
  }
  if (!r.has(doc::alpha)) {
    r.error(r.path_of(doc::alpha), "missing_field", "a quadratic law needs alpha [a1, a2, a3] or \"preset\": \"neo_hookean\"");
    return;
  }
  const auto a = r.numbers(doc::alpha);
  if (!a) return;
  if (a->size() != 3) {
    r.error(r.path_of(doc::alpha), "wrong_type", "must be an array of 3 numbers [a1, a2, a3] (got " + std::to_string(a->size()) + ")");
    return;
  }
  std::copy(a->begin(), a->end(), m.alpha.begin());
  if (m.alpha[2] <= 0)
    r.error(child_path(r.path_of(doc::alpha), "2"), "out_of_range",
            "a3, the shear modulus, must be > 0 (got " + format_number(m.alpha[2]) + ")");
  else if (m.alpha[1] + m.alpha[2] <= 0)
    r.error(child_path(r.path_of(doc::alpha), "1"), "out_of_range",
            "a2 + a3, the area modulus, must be > 0 (got " + format_number(m.alpha[1] + m.alpha[2]) + ")");
}

// The bending block; `kb_physical` is kb derived from physical.bending_modulus_erg, if given.
void read_bending(FieldReader& r, sim::BendingSpec& b, std::optional<double> kb_physical) {
  if (!r.has(doc::bending)) {
    if (kb_physical) b.modulus = *kb_physical;
    return;
  }
  FieldReader br = r.object(doc::bending);
  if (kb_physical) {
    if (br.has(doc::bending_modulus)) {
      br.error(br.path_of(doc::bending_modulus), "conflicting_fields",
               "give either bending.modulus or physical.bending_modulus_erg, not both");
      br.number(doc::bending_modulus);
    }
    b.modulus = *kb_physical;
  } else if (!br.has(doc::bending_modulus)) {
    br.error(br.path_of(doc::bending_modulus), "missing_field",
             "required field 'modulus' is missing: give bending.modulus or physical.bending_modulus_erg");
  } else {
    b.modulus = br.number(doc::bending_modulus).value_or(b.modulus);
  }
  b.spontaneous_curvature = br.number(doc::spontaneous_curvature).value_or(b.spontaneous_curvature);
  br.finish();
}

void read_membrane(FieldReader r, sim::MembraneSpec& m) {
  // Which other fields apply depends on the law: without a valid one, stop here.
  if (!read_enum(r, doc::law, m.law)) return;

  const bool physical = r.has(doc::physical);
  std::optional<double> K_over_M;  // beta derived from physical inputs (Evans-Skalak)
  std::optional<double> kb;        // bending modulus derived from physical inputs
  if (physical) {
    if (r.has(doc::G)) {
      r.error(r.path_of(doc::G), "conflicting_fields", "give either G or physical, not both (G is derived from physical)");
      r.number(doc::G);
    }
    const auto p = read_physical(r.object(doc::physical), m.law);
    if (p.eta_cP && p.shear_rate && p.radius && p.modulus) {
      m.G = capillary_G(*p.eta_cP, *p.shear_rate, *p.radius, *p.modulus);
      if (!(m.G >= doc::min_G))
        r.error(r.path_of(doc::physical), "out_of_range",
                "gives G = eta gamma_dot a / M = " + format_number(m.G) + ", below " + format_number(doc::min_G) +
                    " (a rigid body to nine digits)");
    }
    if (p.area_modulus && p.modulus) {
      K_over_M = *p.area_modulus / *p.modulus;
      if (!(*K_over_M <= doc::max_beta))
        r.error(r.path_of(doc::physical), "out_of_range",
                "gives beta = K / mu = " + format_number(*K_over_M) + ", above " + format_number(doc::max_beta));
    }
    // kappa / (M a^2): erg = dyn cm over (dyn/cm) cm^2, dimensionless.
    if (p.bending_erg && p.modulus && p.radius) kb = *p.bending_erg / (*p.modulus * *p.radius * *p.radius);
  } else {
    m.G = r.number(doc::G).value_or(m.G);
  }
  read_bending(r, m.bending, kb);
  m.global_area_modulus = r.number(doc::global_area_modulus).value_or(m.global_area_modulus);
  m.inflation = r.number(doc::inflation).value_or(m.inflation);

  switch (m.law) {
    case sim::LawType::neo_hookean: break;
    case sim::LawType::evans_skalak:
      if (K_over_M) {
        if (r.has(doc::beta)) {
          r.error(r.path_of(doc::beta), "conflicting_fields", "give either beta or physical.area_modulus_dyn_per_cm, not both");
          r.number(doc::beta);
        }
        m.beta = *K_over_M;
      } else {
        m.beta = r.number(doc::beta).value_or(m.beta);
      }
      read_enum(r, doc::area_discretisation, m.area_discretisation);
      break;
    case sim::LawType::skalak: m.C = r.number(doc::C).value_or(m.C); break;
    case sim::LawType::quadratic: read_quadratic(r, m); break;
  }
  r.finish();
}

bool read_capsule(FieldReader r, sim::CapsuleSpec& c) {
  const bool shape_ok = read_shape(r.object(doc::shape), c.shape);
  if (const auto center = r.numbers(doc::center)) {
    if (center->size() == 3)
      std::copy(center->begin(), center->end(), c.center.begin());
    else
      r.error(r.path_of(doc::center), "wrong_type",
              "must be an array of 3 numbers [x, y, z] (got " + std::to_string(center->size()) + ")");
  }
  read_mesh(r.object(doc::mesh), c.mesh);
  read_membrane(r.object(doc::membrane), c.membrane);
  r.finish();
  return shape_ok;
}

// capsule (one) or capsules (several): exactly one of them. Returns whether every shape is valid.
bool read_capsules(FieldReader& r, sim::Scene& s) {
  const bool one = r.has(doc::capsule), several = r.has(doc::capsules);
  if (one && several) {
    r.error(doc::capsules.path, "conflicting_fields", "give either capsule (one) or capsules (several), not both");
    r.object(doc::capsule);
    r.objects(doc::capsules);
    return false;
  }
  if (!several) {
    if (!one) r.error(doc::capsule.path, "missing_field", "required field 'capsule' is missing: " + doc::capsule.help);
    s.capsules.assign(1, sim::CapsuleSpec{});
    return read_capsule(r.object(doc::capsule), s.capsules[0]) && one;
  }
  auto items = r.objects(doc::capsules);
  if (!items) return false;
  s.capsules.assign(items->size(), sim::CapsuleSpec{});
  bool ok = true;
  for (std::size_t i = 0; i < items->size(); ++i) ok = read_capsule((*items)[i], s.capsules[i]) && ok;
  return ok;
}

// Returns the Reynolds number when it is valid.
std::optional<double> read_flow(FieldReader r, sim::FlowSpec& f) {
  r.string(doc::flow_type);  // one value today; the field reserves the name
  const bool driver_ok = read_enum(r, doc::driver, f.driver);
  const auto re = r.number(doc::reynolds);
  if (re) f.reynolds = *re;
  // The imposed driver sets the velocity at the box walls, which only the Stokes solve supports.
  if (driver_ok && re && f.driver == sim::Driver::imposed && f.reynolds > 0)
    r.error(r.path_of(doc::driver), "incompatible_fields",
            "imposed shear is Stokes-only; use force_planes for reynolds > 0 (got reynolds " + format_number(f.reynolds) + ")");
  r.finish();
  return re;
}

bool read_domain(FieldReader r, sim::DomainSpec& d) {
  ErrorMark mark{r};
  d.box = r.number(doc::box).value_or(d.box);
  d.grid = r.integer(doc::grid).value_or(d.grid);
  const bool sizes_ok = mark.clean();  // an odd grid still says whether the box is big enough
  // The fluid solver's half-cell staggering and the force planes assume an even N.
  if (sizes_ok && d.grid % 2 != 0)
    r.error(r.path_of(doc::grid), "odd_grid", "must be even (got " + std::to_string(d.grid) + ")");
  r.finish();
  return sizes_ok;
}

// `reynolds`: the flow's, when valid (a Navier-Stokes fluid advances once per step).
void read_numerics(FieldReader r, sim::NumericsSpec& n, std::optional<double> reynolds) {
  read_enum(r, doc::symbols, n.symbols);
  read_enum(r, doc::kernel, n.kernel);
  read_enum(r, doc::integrator, n.integrator);
  const sim::IntegratorTraits& traits = sim::integrator_traits(n.integrator);
  const bool implicit = traits.linearly_implicit;
  // Why a Navier-Stokes fluid (it advances once a step) cannot run it.
  if (traits.stokes_only && reynolds && *reynolds > 0)
    r.error(r.path_of(doc::integrator), "incompatible_fields",
            std::string(traits.name) +
                (implicit ? " linearises u = S(X) F(X), which holds for Stokes flow only"
                          : " evaluates the velocity " + std::to_string(traits.evaluations) +
                                " times a step, which a Navier-Stokes fluid (reynolds > 0) does not support") +
                "; use an integrator a Navier-Stokes fluid can run (" + stokes_and_navier_stokes_integrators() +
                "), or reynolds 0 (got reynolds " + format_number(*reynolds) + ")");
  for (const FieldDoc* f : {&doc::implicit_tolerance, &doc::implicit_max_iterations})
    if (r.has(*f) && !implicit)
      r.error(r.path_of(*f), "incompatible_fields",
              "applies to numerics.integrator " + linearly_implicit_integrators() + " only");
  n.implicit_tolerance = r.number(doc::implicit_tolerance).value_or(n.implicit_tolerance);
  n.implicit_max_iterations = r.integer(doc::implicit_max_iterations).value_or(n.implicit_max_iterations);
  read_enum(r, doc::planning, n.planning);
  n.threads = r.integer(doc::threads).value_or(n.threads);
  r.finish();
}

bool read_time(FieldReader r, sim::TimeSpec& t) {
  ErrorMark mark{r};
  t.dt_auto = r.word(doc::dt).has_value();
  if (!t.dt_auto) t.dt = r.number(doc::dt).value_or(t.dt);
  t.end = r.number(doc::end).value_or(t.end);
  // "auto": the step count is checked once the whole job is read (check_auto_time_step).
  if (mark.clean() && !t.dt_auto) {
    const double steps = std::round(t.end / t.dt);  // as the engine counts them
    if (steps > max_steps)
      r.error(r.path_of(doc::dt), "too_many_steps",
              "end/dt = " + format_number(steps) + " steps exceeds the limit of " +
                  format_number(max_steps) + " steps; increase dt or shorten end");
    else if (steps < 1)
      r.error(r.path_of(doc::end), "out_of_range",
              "end = " + format_number(t.end) + " is less than half a step (dt = " + format_number(t.dt) +
                  "): the run would take no step; make end at least dt");
  }
  r.finish();
  return mark.clean();
}

// Output times must lie within the run; `end` is infinite when time.end is itself invalid.
std::vector<double> read_times(FieldReader& r, const FieldDoc& f, double end) {
  auto times = r.numbers(f);
  if (!times) return {};
  for (std::size_t i = 0; i < times->size(); ++i)
    if ((*times)[i] > end)
      r.error(child_path(f.path, std::to_string(i)), "out_of_range",
              "must be <= time.end = " + format_number(end) + " (got " + format_given((*times)[i]) + ")");
  std::sort(times->begin(), times->end());
  times->erase(std::unique(times->begin(), times->end()), times->end());
  return *times;
}

// False when outputs.series is given but invalid (its error reported): the checks that ask
// whether a series was requested then say nothing, rather than ask for one the job did list.
bool read_series(FieldReader& r, sim::OutputSpec& o) {
  const auto names = r.strings(doc::series);
  if (!names) return !r.has(doc::series);
  // In the registry's order, each once, whatever order the job lists them in.
  for (const auto& info : sim::observables())
    if (std::find(names->begin(), names->end(), info.name) != names->end()) o.add(info.id);
  return true;
}

// Whether a job's outputs give the final value `key` (sim/observables.hpp, wire/final_values.hpp).
bool produces_final(const sim::OutputSpec& o, const std::string& key) {
  if (key == "tank_treading_period") return o.tank_treading;
  if (key == "strain_fraction_within_0.75pct") return !o.histogram_times.empty();
  for (const auto& info : sim::observables())
    for (const auto& f : info.finals)
      if (f.key == key) return o.wants(info.id);
  return false;
}

// outputs.error_estimate: "companion" (the grid axis) or the object.
void read_error_estimate(FieldReader& r, sim::OutputSpec& o, bool series_ok) {
  if (!r.has(doc::error_estimate)) return;
  if (r.word(doc::error_estimate)) {
    o.companion = sim::CompanionAxis::grid;
    return;
  }
  FieldReader e = r.object(doc::error_estimate);
  o.companion = sim::CompanionAxis::grid;
  read_enum(e, doc::companion, o.companion);
  o.tolerance = e.number(doc::tolerance).value_or(0.0);
  if (const auto q = e.string(doc::tolerance_quantity)) {
    o.tolerance_quantity = *q;
    if (series_ok && !produces_final(o, *q))
      e.error(e.path_of(doc::tolerance_quantity), "incompatible_fields",
              "this job's outputs give no final " + *q + " (add its series, tank_treading or histograms)");
  }
  e.finish();
}

// The companion of outputs.error_estimate needs a coarser level of its axis.
void check_companion(FieldReader& r, const sim::Scene& s) {
  std::string why_not;
  if (!sim::companion_sibling(s, &why_not))
    r.error(child_path(doc::error_estimate.path, "companion"), "incompatible_fields", why_not);
}

// `time_ok`: dt and end are valid, so the checks against them mean something.
void read_outputs(FieldReader r, sim::Scene& s, bool time_ok, bool shape_ok) {
  sim::OutputSpec& o = s.outputs;
  const double end = time_ok ? s.time.end : std::numeric_limits<double>::infinity();

  const bool every_given = r.has(doc::every);
  if (const auto every = r.number(doc::every)) {
    o.every = *every;
    if (time_ok && !s.time.dt_auto && o.every < s.time.dt)
      r.error(r.path_of(doc::every), "out_of_range",
              "must be >= time.dt = " + format_number(s.time.dt) + " (got " + format_given(o.every) +
                  (every_given ? ")" : ", the default; set outputs.every)"));
    else if (time_ok && s.time.end / o.every > max_samples)
      r.error(r.path_of(doc::every), "too_many_samples",
              "end/every = " + format_number(s.time.end / o.every) + " samples exceeds the limit of " +
                  format_number(max_samples) + (every_given ? "" : " (every is the default 0.01)") +
                  "; raise outputs.every to at least " + format_number(s.time.end / max_samples));
  }
  const bool series_ok = read_series(r, o);

  const bool reference_ok = read_enum(r, doc::reference, o.reference);
  if (reference_ok && o.reference == sim::Reference::linear_theory) {
    // Barthes-Biesel & Rallison's theory is a perturbation of one sphere, and compares taylor_D.
    if (s.capsules.size() > 1)
      r.error(r.path_of(doc::reference), "incompatible_fields",
              "linear_theory describes one capsule alone (this job has " + std::to_string(s.capsules.size()) + ")");
    else if (shape_ok && s.capsule().shape.type != sim::ShapeType::sphere)
      r.error(r.path_of(doc::reference), "incompatible_fields",
              std::string("linear_theory applies to an initially spherical capsule only (shape is ") +
                  name_of(s.capsule().shape.type) + ")");
    else if (series_ok && !o.wants(sim::Observable::taylor))
      r.error(r.path_of(doc::reference), "incompatible_fields",
              "linear_theory compares taylor_D: add \"taylor\" to outputs.series");
    else if (s.capsule().membrane.inflation > 0)
      r.error(r.path_of(doc::reference), "incompatible_fields",
              "linear_theory perturbs a stress-free sphere; this membrane is inflated (capsule.membrane.inflation " +
                  format_number(s.capsule().membrane.inflation) + ")");
  }

  if (r.has(doc::histograms)) {
    FieldReader h = r.object(doc::histograms);
    if (h.has(doc::histogram_times))
      o.histogram_times = read_times(h, doc::histogram_times, end);
    else
      o.histogram_times = {s.time.end};
    o.histogram_bin_width = h.number(doc::bin_width).value_or(o.histogram_bin_width);
    h.finish();
  }
  if (r.has(doc::profiles)) {
    FieldReader p = r.object(doc::profiles);
    o.profile_times = read_times(p, doc::profile_times, end);
    p.finish();
  }
  if (r.has(doc::snapshots)) {
    FieldReader p = r.object(doc::snapshots);
    o.snapshot_times = read_times(p, doc::snapshot_times, end);
    p.finish();
  }
  o.tank_treading = r.boolean(doc::tank_treading).value_or(o.tank_treading);
  read_error_estimate(r, o, series_ok);
  r.finish();
}

// Volume of the rim-radius-1 Evans-Fung discoid, on the same mesh as sim::build_initial_mesh uses
// (computed once: the mesh is not free).
double biconcave_unit_rim_volume() {
  static const double v = [] {
    const auto m = sim::make_biconcave(48, 1.0, 0.0);
    return sim::enclosed_volume(m.nodes, m.tris);
  }();
  return v;
}

}  // namespace

double capillary_G(double viscosity_cP, double shear_rate_per_s, double radius_cm,
                   double modulus_dyn_per_cm) {
  const double eta_poise = 0.01 * viscosity_cP;  // 1 cP = 0.01 P = 0.01 g/(cm s)
  return eta_poise * shear_rate_per_s * radius_cm / modulus_dyn_per_cm;
}

double capsule_extent(const sim::ShapeSpec& shape) {
  const double pi = std::numbers::pi;
  const bool by_area = shape.reference_radius == sim::ReferenceRadius::equal_area;
  switch (shape.type) {
    case sim::ShapeType::sphere: return 2.0;
    case sim::ShapeType::spheroid: {
      // Scale the unit-long-axis spheroid so that its equivalent sphere has radius 1.
      const double r = by_area ? sim::spheroid_equal_area_radius(shape.aspect)
                               : sim::spheroid_equal_volume_radius(shape.aspect);
      return 2.0 / r;
    }
    case sim::ShapeType::biconcave: {
      const double r_rim = by_area ? std::sqrt(4 * pi / sim::biconcave_unit_rim_area())
                                   : std::cbrt(4 * pi / 3 / biconcave_unit_rim_volume());
      return 2.0 * r_rim;
    }
  }
  return 2.0;
}

sim::Scene parse_job(const json& job) {
  if (!job.is_object())
    throw SpecException({{"", "wrong_type", std::string("a job must be a JSON object (got ") + job.type_name() + ")"}});

  std::vector<SpecError> errors;
  FieldReader r(job, "", errors);
  sim::Scene s;
  const bool name_given = r.has(doc::name);
  s.name = r.string(doc::name).value_or("job");
  r.integer(doc::priority);  // the queue's: checked here, taken by take_priority
  if (name_given) check_name(r, s.name);
  const bool several = r.has(doc::capsules);
  const bool shape_ok = read_capsules(r, s);
  const auto reynolds = read_flow(r.object(doc::flow), s.flow);
  const bool domain_ok = read_domain(r.object(doc::domain), s.domain);
  read_numerics(r.object(doc::numerics), s.numerics, reynolds);
  const bool time_ok = read_time(r.object(doc::time), s.time);
  read_outputs(r.object(doc::outputs), s, time_ok, shape_ok);
  if (shape_ok && domain_ok) {
    check_box(r, s);
    check_placement(r, s, several);
  }
  const bool membranes_ok = shape_ok && errors.empty();  // moduli valid: the auto rule divides by them
  if (domain_ok && time_ok && s.time.dt_auto && membranes_ok) check_auto_time_step(r, s);
  if (domain_ok && time_ok && !s.time.dt_auto && reynolds && *reynolds > 0) check_inertia(r, s);
  check_snapshot_volume(r, s);
  if (s.outputs.companion != sim::CompanionAxis::none && errors.empty()) check_companion(r, s);
  r.finish();

  if (!errors.empty()) throw SpecException(std::move(errors));
  return s;
}

std::optional<int> take_priority(json& job, std::vector<SpecError>& errors) {
  if (!job.is_object() || !job.contains("priority")) return std::nullopt;
  // Read as the declaration says, on an object of that field alone (its other fields are the
  // job's, read by parse_job).
  const json alone = {{"priority", job["priority"]}};
  job.erase("priority");
  FieldReader r(alone, "", errors);
  return r.integer(doc::priority);
}

}  // namespace ghostflow::spec
