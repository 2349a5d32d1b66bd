#include "job_spec.hpp"

#include "sim/companion_run.hpp"
#include "sim/geometry.hpp"
#include "sim/inertia_limits.hpp"
#include "sim/mesh.hpp"
#include "sim/observables.hpp"
#include "sim/time_step_choice.hpp"
#include "json_input.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

namespace ghostflow::spec {

namespace {

using json = nlohmann::json;
using F = FieldType;

std::vector<std::string> observable_names() {
  std::vector<std::string> names;
  for (const auto& o : sim::observables()) names.push_back(o.name);
  return names;
}

// ---------------------------------------------------------------------------------------------
// The fields of a job, each declared once. The help line is what a user reads in an error message,
// the README's field table and GET /v1/schema, so it says what the field means and when it applies.
namespace doc {

const FieldDoc name = declare(field("/name", F::string, "label of the job; names its output files: letters, digits, space and . _ - + = , : ( )")
                                  .at_most_chars(max_name_length).by_default("job"));
const FieldDoc capsule = declare(field("/capsule", F::object, "one capsule: shape, mesh, membrane and center; required unless capsules is given"));
const FieldDoc capsules = declare(field("/capsules", F::array, "several capsules, each an object like capsule; instead of capsule")
                                      .of(F::object).at_most_items(max_capsules));
const FieldDoc flow = declare(field("/flow", F::object, "the imposed flow"));
const FieldDoc domain = declare(field("/domain", F::object, "the periodic box and its grid"));
const FieldDoc numerics = declare(field("/numerics", F::object, "discretisation choices"));
const FieldDoc time = declare(field("/time", F::object, "time step and duration, in units of 1/gamma_dot").mandatory());
const FieldDoc outputs = declare(field("/outputs", F::object, "what to compute and keep; nothing else is computed"));
// Read by expand_sweep (sweep.hpp), never by parse_job: one Scene is one job, so a job that still
// carries "sweep" is refused here with this help as the reason.
const FieldDoc sweep = declare(field("/sweep", F::object, "dotted paths to arrays of values, e.g. {\"domain.grid\": [32, 64]}: the daemon runs one child job per combination; not for `ghostflowd run`"));

const FieldDoc shape = declare(field("/capsule/shape", F::object, "undeformed shape").mandatory());
const FieldDoc shape_type = declare(field("/capsule/shape/type", F::string, "sphere, oblate spheroid or Evans-Fung biconcave discoid")
                                        .one_of({"sphere", "spheroid", "biconcave"}).mandatory());
const FieldDoc aspect = declare(field("/capsule/shape/aspect", F::number, "short/long axis ratio; spheroid only")
                                    .gt(0).le(1).mandatory());
const FieldDoc tilt = declare(field("/capsule/shape/tilt_deg", F::number, "initial angle of the long axis to the flow, about the vorticity axis; spheroid and biconcave only")
                                  .by_default(0.0).in_unit("deg"));
const FieldDoc reference_radius = declare(field("/capsule/shape/reference_radius", F::string, "sphere that defines the length unit a; spheroid and biconcave only")
                                              .one_of({"equal_volume", "equal_area"}).mandatory());

const FieldDoc center = declare(field("/capsule/center", F::array, "[x, y, z] of the capsule's centre relative to the placement point (the box centre on the flow's zero-velocity plane)")
                                    .of(F::number).at_most_items(3).by_default(json::array({0.0, 0.0, 0.0})).in_unit("a"));
const FieldDoc mesh = declare(field("/capsule/mesh", F::object, "membrane triangulation"));
const FieldDoc mesh_type = declare(field("/capsule/mesh/type", F::string, "mesh generator").one_of({"cubed_sphere"}).by_default("cubed_sphere"));
const FieldDoc mesh_n = declare(field("/capsule/mesh/n", F::integer, "cubed-sphere subdivision: 6 n^2 + 2 nodes, 12 n^2 triangles (36: the paper's 7,778 nodes)")
                                    .ge(2).le(160).by_default(36));

const FieldDoc membrane = declare(field("/capsule/membrane", F::object, "strain-energy law and its moduli").mandatory());
const FieldDoc law = declare(field("/capsule/membrane/law", F::string, "strain-energy law")
                                 .one_of({"neo_hookean", "evans_skalak", "skalak", "quadratic"}).mandatory());
const FieldDoc G = declare(field("/capsule/membrane/G", F::number, "eta*gamma_dot*a/M with M the law's modulus (Eh, mu, G_s); required unless physical is given")
                               .gt(0).mandatory());
const FieldDoc beta = declare(field("/capsule/membrane/beta", F::number, "K/mu, area over shear modulus; evans_skalak only, required unless physical.area_modulus_dyn_per_cm is given")
                                  .gt(0).mandatory());
const FieldDoc C = declare(field("/capsule/membrane/C", F::number, "Skalak area constant (area modulus G_s (1 + 2C)); skalak only").gt(0).by_default(1.0));
const FieldDoc alpha = declare(field("/capsule/membrane/alpha", F::array, "[a1, a2, a3] in units of the modulus G uses, a3 > 0 the shear modulus; quadratic only, or give preset")
                                   .of(F::number).at_most_items(3));
const FieldDoc preset = declare(field("/capsule/membrane/preset", F::string, "named alpha: neo_hookean = [0, 2/3, 1/3] (eq 23); quadratic only, or give alpha")
                                    .one_of({"neo_hookean"}));
const FieldDoc bending = declare(field("/capsule/membrane/bending", F::object, "Helfrich bending, E = (kappa/2) integral of (2H - c0)^2 dA"));
const FieldDoc bending_modulus = declare(field("/capsule/membrane/bending/modulus", F::number, "kb = kappa/(M a^2), M the law's modulus (dimensionless like G; red cell: about 0.003 with mu = 6e-3 dyn/cm, a = 3.3 um); 0: no bending. Required unless physical.bending_modulus_erg is given")
                                             .ge(0));
const FieldDoc spontaneous_curvature = declare(field("/capsule/membrane/bending/spontaneous_curvature", F::number, "c0, in units of 1/a (a sphere of radius R has 2H = 2/R)")
                                                   .by_default(0.0).in_unit("1/a"));
const FieldDoc global_area_modulus = declare(field("/capsule/membrane/global_area_modulus", F::number, "k_A/M, M the law's modulus: a penalty (k_A/2)(A - A0)^2/A0 on the capsule's total area, which holds it without locking the triangles as a stiff local area modulus does; 0: none")
                                                 .ge(0).by_default(0.0));
const FieldDoc area_discretisation = declare(field("/capsule/membrane/area_discretisation", F::string, "where the area-dilation term K/2 (J - 1)^2 is evaluated: element (per triangle, the law as written) or node (on each node's patch of triangles, which does not lock a stiff membrane); evans_skalak only")
                                                 .one_of({"element", "node"}).by_default("element"));
const FieldDoc physical = declare(field("/capsule/membrane/physical", F::object, "physical inputs from which G (and beta) are derived; instead of G"));
const FieldDoc viscosity = declare(field("/capsule/membrane/physical/viscosity_cP", F::number, "suspending-fluid viscosity eta").gt(0).in_unit("cP").mandatory());
const FieldDoc shear_rate = declare(field("/capsule/membrane/physical/shear_rate_per_s", F::number, "shear rate gamma_dot").gt(0).in_unit("1/s").mandatory());
const FieldDoc radius = declare(field("/capsule/membrane/physical/radius_cm", F::number, "reference radius a").gt(0).in_unit("cm").mandatory());
const FieldDoc modulus = declare(field("/capsule/membrane/physical/modulus_dyn_per_cm", F::number, "the law's modulus M: Eh (neo_hookean, quadratic), mu (evans_skalak), G_s (skalak)")
                                     .gt(0).in_unit("dyn/cm").mandatory());
const FieldDoc area_modulus = declare(field("/capsule/membrane/physical/area_modulus_dyn_per_cm", F::number, "area-dilation modulus K, gives beta = K/mu; evans_skalak only")
                                          .gt(0).in_unit("dyn/cm"));
const FieldDoc bending_erg = declare(field("/capsule/membrane/physical/bending_modulus_erg", F::number, "bending modulus kappa (red cell: about 1.8e-12 erg), gives bending.modulus = kappa/(M a^2)")
                                         .gt(0).in_unit("erg"));

const FieldDoc flow_type = declare(field("/flow/type", F::string, "kind of flow").one_of({"simple_shear"}).by_default("simple_shear"));
const FieldDoc driver = declare(field("/flow/driver", F::string, "force_planes: body forces on two grid planes (eq 24); imposed: exact shear boundary condition, Stokes only")
                                    .one_of({"force_planes", "imposed"}).by_default("force_planes"));
const FieldDoc reynolds = declare(field("/flow/reynolds", F::number, "rho*gamma_dot*a^2/eta; 0 solves Stokes").ge(0).by_default(0.0));

const FieldDoc box = declare(field("/domain/box", F::number, "side of the periodic cube, in units of a").gt(0).by_default(4.0));
const FieldDoc grid = declare(field("/domain/grid", F::integer, "N: N^3 fluid nodes, even").ge(8).le(512).by_default(32));

const FieldDoc symbols = declare(field("/numerics/symbols", F::string, "Fourier symbols of the derivatives")
                                     .one_of({"finite_difference", "spectral"}).by_default("finite_difference"));
const FieldDoc kernel = declare(field("/numerics/kernel", F::string, "delta kernel (support 4h)").one_of({"cosine", "peskin4"}).by_default("cosine"));
const FieldDoc integrator = declare(field("/numerics/integrator", F::string, "membrane time stepping; semi_implicit (linearly implicit Euler) and ros2 (second-order Rosenbrock) for stiff membranes, Stokes only")
                                        .one_of({"euler", "rk2", "semi_implicit", "ros2"}).by_default("euler"));
const FieldDoc implicit_tolerance = declare(field("/numerics/implicit_tolerance", F::number, "semi_implicit and ros2 only: relative residual each GMRES solve must reach")
                                                .gt(0).le(0.01).by_default(1e-4));
const FieldDoc implicit_max_iterations = declare(field("/numerics/implicit_max_iterations", F::integer, "semi_implicit and ros2 only: GMRES iterations after which a step counts as failed")
                                                     .ge(1).le(5000).by_default(500));
const FieldDoc planning = declare(field("/numerics/fft_planning", F::string, "FFTW planner effort").one_of({"estimate", "measure", "patient"}).by_default("measure"));
const FieldDoc threads = declare(field("/numerics/threads", F::integer, "FFTW and loop threads of this job").ge(1).le(64).by_default(1));

const FieldDoc dt = declare(field("/time/dt", F::number, "time step, in units of 1/gamma_dot; \"auto\": the engine picks it from stability, accuracy and the integrator (the result's runtime.time_step says which)")
                               .gt(0).or_word("auto").mandatory());
const FieldDoc end = declare(field("/time/end", F::number, "duration gamma_dot*t_end").gt(0).mandatory());

const FieldDoc every = declare(field("/outputs/every", F::number, "interval of the time series; at least time.dt, and end/every at most 1e5 samples").gt(0).by_default(0.01));
const FieldDoc series = declare(field("/outputs/series", F::array, "time series to record (sim/observables.cpp lists their columns)")
                                    .of(F::string).one_of(observable_names())
                                    .by_default(json::array()));
const FieldDoc reference = declare(field("/outputs/reference", F::string, "theory to compare taylor_D with; linear_theory: spheres only")
                                       .one_of({"none", "linear_theory"}).by_default("none"));
const FieldDoc histograms = declare(field("/outputs/histograms", F::object, "strain histograms of E/E0 - 1 (Fig 8)"));
const FieldDoc histogram_times = declare(field("/outputs/histograms/times", F::array, "times in [0, end]; default: the end")
                                            .of(F::number).ge(0).at_most_items(max_output_times));
const FieldDoc bin_width = declare(field("/outputs/histograms/bin_width", F::number, "bin width of E/E0 - 1 (a stable run keeps E/E0 in (0.02, 50), so at most 50,000 bins)")
                                      .ge(0.001).by_default(0.005));
const FieldDoc profiles = declare(field("/outputs/profiles", F::object, "shear-plane sections of the membrane"));
const FieldDoc profile_times = declare(field("/outputs/profiles/times", F::array, "times in [0, end]")
                                          .of(F::number).ge(0).at_most_items(max_output_times).mandatory());
const FieldDoc snapshots = declare(field("/outputs/snapshots", F::object, "VTK snapshots of the membrane"));
const FieldDoc snapshot_times = declare(field("/outputs/snapshots/times", F::array, "times in [0, end]; times x mesh nodes at most 2e6")
                                           .of(F::number).ge(0).at_most_items(max_output_times).mandatory());
const FieldDoc tank_treading = declare(field("/outputs/tank_treading", F::boolean, "tank-treading period at the end of the run (eqs 35-37); none if the capsule tumbled (see the result's motion block)").by_default(false));
const FieldDoc error_estimate = declare(field("/outputs/error_estimate", F::object, "\"companion\" or {companion, tolerance, quantity}: after the job, one coarser companion run estimates the error of every final value (the result's accuracy.companion), at the companion's cost")
                                        .or_word("companion"));
const FieldDoc companion = declare(field("/outputs/error_estimate/companion", F::string, "the axis the companion is coarser along: grid (N/2), dt (x2, or /2 past the explicit limit) or mesh (n x 2/3)")
                                       .one_of({"grid", "dt", "mesh"}).by_default("grid"));
const FieldDoc tolerance = declare(field("/outputs/error_estimate/tolerance", F::number, "relative error of quantity the result checks itself against (accuracy.tolerance_met), by its reference or its companion")
                                       .gt(0).lt(1));
const FieldDoc tolerance_quantity = declare(field("/outputs/error_estimate/quantity", F::string, "the final value the tolerance applies to")
                                                .one_of(sim::final_value_keys()).by_default("taylor_D"));

}  // namespace doc

// ---------------------------------------------------------------------------------------------
// Enum names, in one place for parsing and for writing the normalised spec.
template <class E>
struct Names;
#define GHOSTFLOW_NAMES(E, ...)                                        \
  template <>                                                          \
  struct Names<E> {                                                    \
    static constexpr std::pair<E, const char*> list[] = {__VA_ARGS__}; \
  }
GHOSTFLOW_NAMES(sim::ShapeType, {sim::ShapeType::sphere, "sphere"}, {sim::ShapeType::spheroid, "spheroid"},
                {sim::ShapeType::biconcave, "biconcave"});
GHOSTFLOW_NAMES(sim::ReferenceRadius, {sim::ReferenceRadius::equal_volume, "equal_volume"},
                {sim::ReferenceRadius::equal_area, "equal_area"});
GHOSTFLOW_NAMES(sim::MeshType, {sim::MeshType::cubed_sphere, "cubed_sphere"});
GHOSTFLOW_NAMES(sim::LawType, {sim::LawType::neo_hookean, "neo_hookean"}, {sim::LawType::evans_skalak, "evans_skalak"},
                {sim::LawType::skalak, "skalak"}, {sim::LawType::quadratic, "quadratic"});
GHOSTFLOW_NAMES(sim::AreaDiscretisation, {sim::AreaDiscretisation::element, "element"},
                {sim::AreaDiscretisation::node, "node"});
GHOSTFLOW_NAMES(sim::Driver, {sim::Driver::force_planes, "force_planes"}, {sim::Driver::imposed, "imposed"});
GHOSTFLOW_NAMES(sim::Symbols, {sim::Symbols::finite_difference, "finite_difference"}, {sim::Symbols::spectral, "spectral"});
GHOSTFLOW_NAMES(sim::KernelType, {sim::KernelType::cosine, "cosine"}, {sim::KernelType::peskin4, "peskin4"});
GHOSTFLOW_NAMES(sim::Integrator, {sim::Integrator::euler, "euler"}, {sim::Integrator::rk2, "rk2"},
                {sim::Integrator::semi_implicit, "semi_implicit"}, {sim::Integrator::ros2, "ros2"});
GHOSTFLOW_NAMES(sim::FftPlanning, {sim::FftPlanning::estimate, "estimate"}, {sim::FftPlanning::measure, "measure"},
                {sim::FftPlanning::patient, "patient"});
GHOSTFLOW_NAMES(sim::Reference, {sim::Reference::none, "none"}, {sim::Reference::linear_theory, "linear_theory"});
GHOSTFLOW_NAMES(sim::CompanionAxis, {sim::CompanionAxis::grid, "grid"}, {sim::CompanionAxis::dt, "dt"},
                {sim::CompanionAxis::mesh, "mesh"});
#undef GHOSTFLOW_NAMES

template <class E>
const char* name_of(E e) {
  for (const auto& [value, name] : Names<E>::list)
    if (value == e) return name;
  return "?";
}

// Reads an enum-valued field into `out`; leaves `out` (the default) alone when absent or invalid,
// and returns whether a valid value is there.
template <class E>
bool read_enum(FieldReader& r, const FieldDoc& f, E& out) {
  const auto s = r.string(f);
  if (!s) return false;
  for (const auto& [value, name] : Names<E>::list)
    if (*s == name) {
      out = value;
      return true;
    }
  return false;  // unreachable: the reader checked the choices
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
    if (p.eta_cP && p.shear_rate && p.radius && p.modulus)
      m.G = capillary_G(*p.eta_cP, *p.shear_rate, *p.radius, *p.modulus);
    if (p.area_modulus && p.modulus) K_over_M = *p.area_modulus / *p.modulus;
    // kappa / (M a^2): erg = dyn cm over (dyn/cm) cm^2, dimensionless.
    if (p.bending_erg && p.modulus && p.radius) kb = *p.bending_erg / (*p.modulus * *p.radius * *p.radius);
  } else {
    m.G = r.number(doc::G).value_or(m.G);
  }
  read_bending(r, m.bending, kb);
  m.global_area_modulus = r.number(doc::global_area_modulus).value_or(m.global_area_modulus);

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
    r.objects(doc::capsules, doc::capsule.path);
    return false;
  }
  if (!several) {
    if (!one) r.error(doc::capsule.path, "missing_field", "required field 'capsule' is missing: " + doc::capsule.help);
    s.capsules.assign(1, sim::CapsuleSpec{});
    return read_capsule(r.object(doc::capsule), s.capsules[0]) && one;
  }
  auto items = r.objects(doc::capsules, doc::capsule.path);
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
  if (read_enum(r, doc::integrator, n.integrator) && n.integrator == sim::Integrator::rk2 && reynolds &&
      *reynolds > 0)
    r.error(r.path_of(doc::integrator), "incompatible_fields",
            "rk2 evaluates the velocity twice a step, which a Navier-Stokes fluid (reynolds > 0) does not support; "
            "use euler, or reynolds 0 (got reynolds " + format_number(*reynolds) + ")");
  const bool implicit = sim::linearly_implicit(n.integrator);
  if (implicit && reynolds && *reynolds > 0)
    r.error(r.path_of(doc::integrator), "incompatible_fields",
            std::string(name_of(n.integrator)) + " linearises u = S(X) F(X), which holds for Stokes flow only; use euler for "
            "reynolds > 0 (got reynolds " + format_number(*reynolds) + ")");
  for (const FieldDoc* f : {&doc::implicit_tolerance, &doc::implicit_max_iterations})
    if (r.has(*f) && !implicit)
      r.error(r.path_of(*f), "incompatible_fields", "applies to numerics.integrator semi_implicit and ros2 only");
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
              "must be <= time.end = " + format_number(end) + " (got " + format_number((*times)[i]) + ")");
  std::sort(times->begin(), times->end());
  times->erase(std::unique(times->begin(), times->end()), times->end());
  return *times;
}

void read_series(FieldReader& r, sim::OutputSpec& o) {
  const auto names = r.strings(doc::series);
  if (!names) return;
  // In the registry's order, each once, whatever order the job lists them in.
  for (const auto& info : sim::observables())
    if (std::find(names->begin(), names->end(), info.name) != names->end()) o.add(info.id);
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
void read_error_estimate(FieldReader& r, sim::OutputSpec& o) {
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
    if (!produces_final(o, *q))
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
              "must be >= time.dt = " + format_number(s.time.dt) + " (got " + format_number(o.every) +
                  (every_given ? ")" : ", the default; set outputs.every)"));
    else if (time_ok && s.time.end / o.every > max_samples)
      r.error(r.path_of(doc::every), "too_many_samples",
              "end/every = " + format_number(s.time.end / o.every) + " samples exceeds the limit of " +
                  format_number(max_samples) + (every_given ? "" : " (every is the default 0.01)") +
                  "; raise outputs.every to at least " + format_number(s.time.end / max_samples));
  }
  read_series(r, o);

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
    else if (!o.wants(sim::Observable::taylor))
      r.error(r.path_of(doc::reference), "incompatible_fields",
              "linear_theory compares taylor_D: add \"taylor\" to outputs.series");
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
  read_error_estimate(r, o);
  r.finish();
}

// The explicit advection of a Navier-Stokes run is stable only below a time step that falls with
// the Reynolds number (sim/inertia_limits.hpp): refuse what cannot be stable.
void check_inertia(FieldReader& r, const sim::Scene& s) {
  const sim::InertiaLimits in = sim::inertia_limits(s);
  if (s.time.dt > in.dt_max())
    r.error(doc::dt.path, "unstable_time_step",
            "with reynolds " + format_number(s.flow.reynolds) + " and a shear of speed up to " + format_number(in.speed) +
                " the explicit advection is stable only for dt <= " + format_number(in.dt_max()) +
                " (2/(reynolds U^2) = " + format_number(in.dt_advective) + ", h/U = " + format_number(in.dt_cfl) +
                "; got " + format_number(s.time.dt) + "): reduce dt or reynolds");
}

// "dt": "auto" is resolved by the run (sim/time_step_choice.hpp); the job is admitted on the
// prediction of the same rule with the explicit limit's rule of thumb, which the dry run reports
// and the step limit is checked against.
void check_auto_time_step(FieldReader& r, sim::Scene& s) {
  const sim::TimeStepChoice c = sim::predict_time_step(s);
  s.time.dt = c.dt;
  const double steps = std::ceil(s.time.end / c.dt);
  if (steps <= max_steps) return;
  r.error(doc::dt.path, "too_many_steps",
          "\"auto\" picks dt = " + format_number(c.dt) + " (" + c.limited_by + "; the explicit limit is about " +
              format_number(c.explicit_limit) + "), so end/dt = " + format_number(steps) + " steps exceeds the limit of " +
              format_number(max_steps) +
              (sim::linearly_implicit(s.numerics.integrator) ? "; shorten end"
                                                             : "; use numerics.integrator semi_implicit (stiff membranes), or shorten end"));
}

// Where capsule i's paths are in the job: "/capsule" for the one-capsule shorthand.
std::string capsule_path(std::size_t i, bool several) {
  return several ? "/capsules/" + std::to_string(i) : std::string("/capsule");
}

// Each capsule plus the delta kernel's reach (4 grid spacings) must fit in one period, or the
// membrane would feel its own periodic image through the kernel.
void check_box(FieldReader& r, const sim::Scene& s) {
  const double h = s.domain.box / s.domain.grid;
  for (const auto& c : s.capsules) {
    const double extent = capsule_extent(c.shape);
    const double needed = extent + 4 * h;
    if (!(needed < s.domain.box)) {
      r.error(doc::box.path, "box_too_small",
              "box " + format_number(s.domain.box) + " must exceed the capsule extent " + format_number(extent) +
                  " plus 4 grid spacings (" + format_number(4 * h) + "): " + format_number(needed) +
                  "; enlarge box or refine grid");
      return;
    }
  }
}

// Capsules moved off the placement point must not overlap at t = 0 (periodic images included),
// nor reach the force planes (near y = 0, where the shear is driven): checked with each capsule's
// bounding sphere (radius extent/2) plus the kernel's half-width 2h, so conservative for
// non-spherical shapes.
void check_placement(FieldReader& r, const sim::Scene& s, bool several) {
  const double L = s.domain.box, h = L / s.domain.grid;
  const double y0 = 0.5 * L + 0.5 * h;  // about the placement point's y (the driver puts it there)
  for (std::size_t i = 0; i < s.capsules.size(); ++i) {
    const auto& a = s.capsules[i];
    const double ra = 0.5 * capsule_extent(a.shape);
    const std::string where = child_path(capsule_path(i, several), "center");
    if (a.center != std::array<double, 3>{0, 0, 0}) {
      const double lo = y0 + a.center[1] - ra - 2 * h, hi = y0 + a.center[1] + ra + 2 * h;
      if (!(lo > h && hi < L))
        r.error(where, "out_of_range",
                "the capsule reaches y in [" + format_number(lo) + ", " + format_number(hi) + "], across the force planes at "
                "y = 0 and " + format_number(h) + " (the box is [0, " + format_number(L) + "]): keep |center y| + " +
                format_number(ra + 2 * h) + " within the half box");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const auto& b = s.capsules[j];
      const double rb = 0.5 * capsule_extent(b.shape);
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = a.center[k] - b.center[k];
        d -= L * std::round(d / L);  // nearest periodic image
        d2 += d * d;
      }
      const double needed = ra + rb + 2 * h;
      if (std::sqrt(d2) < needed) {
        r.error(where, "overlapping_capsules",
                "capsule " + std::to_string(i) + " starts " + format_number(std::sqrt(d2)) + " from capsule " +
                    std::to_string(j) + " (nearest periodic image); their bounding spheres and the kernel need " +
                    format_number(needed));
        break;
      }
    }
  }
}

// A name shows up in file names, log lines and web pages: a small safe alphabet keeps it inert in
// all of them (no path separators, quotes, control characters or markup).
void check_name(FieldReader& r, const std::string& name) {
  const auto allowed = [](unsigned char c) {
    return std::isalnum(c) || c == ' ' || std::string_view("._-+=,:()").find(char(c)) != std::string_view::npos;
  };
  if (name.empty()) {
    r.error(r.path_of(doc::name), "invalid_name", "must not be empty");
    return;
  }
  for (std::size_t i = 0; i < name.size(); ++i)
    if (!allowed(static_cast<unsigned char>(name[i]))) {
      r.error(r.path_of(doc::name), "invalid_name",
              "byte " + std::to_string(i) + " ('" + quote_excerpt(name, i, 1) +
                  "') is not allowed: use letters, digits, space and . _ - + = , : ( )");
      return;
    }
}

// Snapshots are whole meshes: their count times the node count bounds what a job writes to disk.
void check_snapshot_volume(FieldReader& r, const sim::Scene& s) {
  double nodes = 0;
  for (const auto& c : s.capsules) nodes += 6.0 * c.mesh.n * c.mesh.n + 2;
  const double volume = nodes * double(s.outputs.snapshot_times.size());
  if (volume > max_snapshot_nodes)
    r.error(doc::snapshot_times.path, "too_much_output",
            std::to_string(s.outputs.snapshot_times.size()) + " snapshots of " + format_number(nodes) +
                " nodes exceed the limit of " + format_number(max_snapshot_nodes) +
                " snapshot nodes; ask for at most " + std::to_string(std::size_t(max_snapshot_nodes / nodes)) +
                " snapshots");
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
