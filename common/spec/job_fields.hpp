#pragma once
// The fields of a job, each declared once: name, type, bounds, default and help. The help line is
// what a user reads in an error message, the field table of docs/jobs.md and GET /v1/schema, so it says
// what the field means and when it applies. The reader (job_spec.cpp) and the cross-field checks
// (job_checks.cpp) name their paths through these. Inline variables: one object each, registered
// with documented_fields() once, in this order.
#include "field_reader.hpp"
#include "job_spec.hpp"
#include "sim/time/integrator_traits.hpp"
#include "sim/diagnostics/observables.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ghostflow::spec::doc {

using F = FieldType;
using json = nlohmann::json;

inline std::vector<std::string> observable_names() {
  std::vector<std::string> names;
  for (const auto& o : sim::observables()) names.push_back(o.name);
  return names;
}

// The time integrators' names, as their table lists them (sim/integrator_traits.hpp).
inline std::vector<std::string> integrator_names() {
  std::vector<std::string> names;
  for (const auto& row : sim::integrator_table()) names.push_back(row.name);
  return names;
}

inline const FieldDoc name = declare(field("/name", F::string, "label of the job; names its output files: letters, digits, space and . _ - + = , : ( )")
                                  .at_most_chars(max_name_length).by_default("job"));
// The queue's, not the engine's: the daemon takes it out of the job (take_priority) before it is
// stored; a job that still carries it is read all the same.
inline const FieldDoc priority = declare(field("/priority", F::integer, "queue priority: higher runs first, FIFO among equals; or ?priority=N on POST /v1/jobs; one for a whole sweep, which may not vary it")
                                      .ge(min_priority).le(max_priority).by_default(0));
inline const FieldDoc capsule = declare(field("/capsule", F::object, "one capsule: shape, mesh, membrane and center; required unless capsules is given")
                                     .or_instead("/capsules"));
inline const FieldDoc capsules = declare(field("/capsules", F::array, "several capsules, each an object like capsule; instead of capsule")
                                      .of(F::object).items_declared_by(capsule).at_most_items(max_capsules));
inline const FieldDoc flow = declare(field("/flow", F::object, "the imposed flow"));
inline const FieldDoc domain = declare(field("/domain", F::object, "the periodic box and its grid"));
inline const FieldDoc numerics = declare(field("/numerics", F::object, "discretisation choices"));
inline const FieldDoc time = declare(field("/time", F::object, "time step and duration, in units of 1/gamma_dot").mandatory());
inline const FieldDoc outputs = declare(field("/outputs", F::object, "what to compute and keep; nothing else is computed"));
// Read by expand_sweep (sweep.hpp), never by parse_job: one Scene is one job, so a job that still
// carries "sweep" is refused here with this help as the reason.
inline const FieldDoc sweep = declare(field("/sweep", F::object, "dotted paths to arrays of values, e.g. {\"domain.grid\": [32, 64]}: the daemon runs one child job per combination; not for `ghostflowd run`"));

inline const FieldDoc shape = declare(field("/capsule/shape", F::object, "undeformed shape").mandatory());
inline const FieldDoc shape_type = declare(field("/capsule/shape/type", F::string, "sphere, oblate spheroid or Evans-Fung biconcave discoid")
                                        .one_of({"sphere", "spheroid", "biconcave"}).mandatory());
inline const FieldDoc aspect = declare(field("/capsule/shape/aspect", F::number, "short/long axis ratio; spheroid only")
                                    .gt(0).le(1).mandatory().only_for(shape_type, {"spheroid"}));
inline const FieldDoc tilt = declare(field("/capsule/shape/tilt_deg", F::number, "initial angle of the long axis to the flow, about the vorticity axis; spheroid and biconcave only")
                                  .by_default(0.0).in_unit("deg").only_for(shape_type, {"spheroid", "biconcave"}));
inline const FieldDoc reference_radius = declare(field("/capsule/shape/reference_radius", F::string, "sphere that defines the length unit a; spheroid and biconcave only")
                                              .one_of({"equal_volume", "equal_area"}).mandatory().only_for(shape_type, {"spheroid", "biconcave"}));

inline const FieldDoc center = declare(field("/capsule/center", F::array, "[x, y, z] of the capsule's centre relative to the placement point (the box centre on the flow's zero-velocity plane)")
                                    .of(F::number).at_most_items(3).by_default(json::array({0.0, 0.0, 0.0})).in_unit("a"));
inline const FieldDoc mesh = declare(field("/capsule/mesh", F::object, "membrane triangulation"));
inline const FieldDoc mesh_type = declare(field("/capsule/mesh/type", F::string, "mesh generator").one_of({"cubed_sphere"}).by_default("cubed_sphere"));
inline const FieldDoc mesh_n = declare(field("/capsule/mesh/n", F::integer, "cubed-sphere subdivision: 6 n^2 + 2 nodes, 12 n^2 triangles (36: the paper's 7,778 nodes)")
                                    .ge(2).le(160).by_default(36));

inline const FieldDoc membrane = declare(field("/capsule/membrane", F::object, "strain-energy law and its moduli").mandatory());
inline const FieldDoc law = declare(field("/capsule/membrane/law", F::string, "strain-energy law")
                                 .one_of({"neo_hookean", "evans_skalak", "skalak", "quadratic"}).mandatory());
// G below 1e-9 is a rigid body to nine digits, and 1/G (the moduli in units of eta gamma_dot a)
// must stay a finite number: the same bounds hold for a G or beta derived from physical inputs.
inline constexpr double min_G = 1e-9, max_beta = 1e9;
inline const FieldDoc G = declare(field("/capsule/membrane/G", F::number, "eta*gamma_dot*a/M with M the law's modulus (Eh, mu, G_s); required unless physical is given")
                               .ge(min_G).mandatory().or_instead("/capsule/membrane/physical"));
inline const FieldDoc beta = declare(field("/capsule/membrane/beta", F::number, "K/mu, area over shear modulus; evans_skalak only, required unless physical.area_modulus_dyn_per_cm is given")
                                  .gt(0).le(max_beta).mandatory().only_for(law, {"evans_skalak"})
                                  .or_instead("/capsule/membrane/physical/area_modulus_dyn_per_cm"));
inline const FieldDoc C = declare(field("/capsule/membrane/C", F::number, "Skalak area constant (area modulus G_s (1 + 2C)); skalak only").gt(0).by_default(1.0)
                               .only_for(law, {"skalak"}));
inline const FieldDoc alpha = declare(field("/capsule/membrane/alpha", F::array, "[a1, a2, a3] in units of the modulus G uses, a3 > 0 the shear modulus; quadratic only, or give preset")
                                   .of(F::number).at_most_items(3).only_for(law, {"quadratic"})
                                   .or_instead("/capsule/membrane/preset"));
inline const FieldDoc preset = declare(field("/capsule/membrane/preset", F::string, "named alpha: neo_hookean = [0, 2/3, 1/3] (eq 23); quadratic only, or give alpha")
                                    .one_of({"neo_hookean"}).only_for(law, {"quadratic"}));
inline const FieldDoc bending = declare(field("/capsule/membrane/bending", F::object, "Helfrich bending, E = (kappa/2) integral of (2H - c0)^2 dA"));
inline const FieldDoc bending_modulus = declare(field("/capsule/membrane/bending/modulus", F::number, "kb = kappa/(M a^2), M the law's modulus (dimensionless like G; red cell: about 0.003 with mu = 6e-3 dyn/cm, a = 3.3 um); 0: no bending. Required unless physical.bending_modulus_erg is given")
                                             .ge(0).or_instead("/capsule/membrane/physical/bending_modulus_erg"));
inline const FieldDoc spontaneous_curvature = declare(field("/capsule/membrane/bending/spontaneous_curvature", F::number, "c0, in units of 1/a (a sphere of radius R has 2H = 2/R)")
                                                   .by_default(0.0).in_unit("1/a"));
inline const FieldDoc global_area_modulus = declare(field("/capsule/membrane/global_area_modulus", F::number, "k_A/M, M the law's modulus: a penalty (k_A/2)(A - A0)^2/A0 on the capsule's total area, A0 its stress-free area (an inflated capsule's is smaller than its start's), which holds it without locking the triangles as a stiff local area modulus does; 0: none")
                                                 .ge(0).by_default(0.0));
inline const FieldDoc inflation = declare(field("/capsule/membrane/inflation", F::number, "alpha: the capsule starts (1 + alpha) times the size of its stress-free membrane, which is then under isotropic tension (prestress; inflated capsules do not buckle at low capillary numbers); area changes and strains are measured from the stress-free shape; 0: none")
                                             .ge(0).le(0.25).by_default(0.0));
inline const FieldDoc area_discretisation = declare(field("/capsule/membrane/area_discretisation", F::string, "where the area-dilation term K/2 (J - 1)^2 is evaluated: element (per triangle, the law as written) or node (on each node's patch of triangles, which does not lock a stiff membrane); evans_skalak only")
                                                 .one_of({"element", "node"}).by_default("element").only_for(law, {"evans_skalak"}));
inline const FieldDoc physical = declare(field("/capsule/membrane/physical", F::object, "physical inputs from which G (and beta) are derived; instead of G"));
inline const FieldDoc viscosity = declare(field("/capsule/membrane/physical/viscosity_cP", F::number, "suspending-fluid viscosity eta").gt(0).in_unit("cP").mandatory());
inline const FieldDoc shear_rate = declare(field("/capsule/membrane/physical/shear_rate_per_s", F::number, "shear rate gamma_dot").gt(0).in_unit("1/s").mandatory());
inline const FieldDoc radius = declare(field("/capsule/membrane/physical/radius_cm", F::number, "reference radius a").gt(0).in_unit("cm").mandatory());
inline const FieldDoc modulus = declare(field("/capsule/membrane/physical/modulus_dyn_per_cm", F::number, "the law's modulus M: Eh (neo_hookean, quadratic), mu (evans_skalak), G_s (skalak)")
                                     .gt(0).in_unit("dyn/cm").mandatory());
inline const FieldDoc area_modulus = declare(field("/capsule/membrane/physical/area_modulus_dyn_per_cm", F::number, "area-dilation modulus K, gives beta = K/mu; evans_skalak only")
                                          .gt(0).in_unit("dyn/cm").only_for(law, {"evans_skalak"}));
inline const FieldDoc bending_erg = declare(field("/capsule/membrane/physical/bending_modulus_erg", F::number, "bending modulus kappa (red cell: about 1.8e-12 erg), gives bending.modulus = kappa/(M a^2)")
                                         .gt(0).in_unit("erg"));

inline const FieldDoc flow_type = declare(field("/flow/type", F::string, "kind of flow").one_of({"simple_shear"}).by_default("simple_shear"));
inline const FieldDoc driver = declare(field("/flow/driver", F::string, "force_planes: body forces on two grid planes (eq 24); imposed: exact shear boundary condition, Stokes only")
                                    .one_of({"force_planes", "imposed"}).by_default("force_planes"));
inline const FieldDoc reynolds = declare(field("/flow/reynolds", F::number, "rho*gamma_dot*a^2/eta; 0 solves Stokes").ge(0).by_default(0.0));

inline const FieldDoc box = declare(field("/domain/box", F::number, "side of the periodic cube, in units of a").gt(0).by_default(4.0));
inline const FieldDoc grid = declare(field("/domain/grid", F::integer, "N: N^3 fluid nodes, even").ge(8).le(512).by_default(32));

inline const FieldDoc symbols = declare(field("/numerics/symbols", F::string, "Fourier symbols of the derivatives")
                                     .one_of({"finite_difference", "spectral"}).by_default("finite_difference"));
inline const FieldDoc kernel = declare(field("/numerics/kernel", F::string, "delta kernel (support 4h)").one_of({"cosine", "peskin4"}).by_default("cosine"));
inline const FieldDoc integrator = declare(field("/numerics/integrator", F::string, "membrane time stepping; semi_implicit (linearly implicit Euler) and ros2 (second-order Rosenbrock) for stiff membranes, Stokes only")
                                        .one_of(integrator_names()).by_default("euler"));
inline const FieldDoc implicit_tolerance = declare(field("/numerics/implicit_tolerance", F::number, "semi_implicit and ros2 only: relative residual each GMRES solve must reach")
                                                .gt(0).le(0.01).by_default(1e-4));
inline const FieldDoc implicit_max_iterations = declare(field("/numerics/implicit_max_iterations", F::integer, "semi_implicit and ros2 only: GMRES iterations after which a step counts as failed")
                                                     .ge(1).le(5000).by_default(500));
inline const FieldDoc planning = declare(field("/numerics/fft_planning", F::string, "FFTW planner effort").one_of({"estimate", "measure", "patient"}).by_default("measure"));
inline const FieldDoc threads = declare(field("/numerics/threads", F::integer, "FFTW and loop threads of this job").ge(1).le(64).by_default(1));

inline const FieldDoc dt = declare(field("/time/dt", F::number, "time step, in units of 1/gamma_dot; \"auto\": the engine picks it from stability, accuracy and the integrator (the result's runtime.time_step says which)")
                               .gt(0).or_word("auto").mandatory());
inline const FieldDoc end = declare(field("/time/end", F::number, "duration gamma_dot*t_end").gt(0).mandatory());

inline const FieldDoc every = declare(field("/outputs/every", F::number, "interval of the time series; at least time.dt, and end/every at most 1e5 samples").gt(0).by_default(0.01));
inline const FieldDoc series = declare(field("/outputs/series", F::array, "time series to record (sim/observables.cpp lists their columns)")
                                    .of(F::string).one_of(observable_names())
                                    .by_default(json::array()));
inline const FieldDoc reference = declare(field("/outputs/reference", F::string, "theory to compare taylor_D with; linear_theory: spheres only")
                                       .one_of({"none", "linear_theory"}).by_default("none"));
inline const FieldDoc histograms = declare(field("/outputs/histograms", F::object, "strain histograms of E/E0 - 1 (Fig 8)"));
inline const FieldDoc histogram_times = declare(field("/outputs/histograms/times", F::array, "times in [0, end]; default: the end")
                                            .of(F::number).ge(0).at_most_items(max_output_times));
inline const FieldDoc bin_width = declare(field("/outputs/histograms/bin_width", F::number, "bin width of E/E0 - 1 (a stable run keeps E/E0 in (0.02, 50), so at most 50,000 bins)")
                                      .ge(0.001).by_default(0.005));
inline const FieldDoc profiles = declare(field("/outputs/profiles", F::object, "shear-plane sections of the membrane"));
inline const FieldDoc profile_times = declare(field("/outputs/profiles/times", F::array, "times in [0, end]")
                                          .of(F::number).ge(0).at_most_items(max_output_times).mandatory());
inline const FieldDoc snapshots = declare(field("/outputs/snapshots", F::object, "VTK snapshots of the membrane"));
inline const FieldDoc snapshot_times = declare(field("/outputs/snapshots/times", F::array, "times in [0, end]; times x mesh nodes at most 2e6")
                                           .of(F::number).ge(0).at_most_items(max_output_times).mandatory());
inline const FieldDoc tank_treading = declare(field("/outputs/tank_treading", F::boolean, "tank-treading period at the end of the run (eqs 35-37); none if the capsule tumbled (see the result's motion block)").by_default(false));
inline const FieldDoc error_estimate = declare(field("/outputs/error_estimate", F::object, "\"companion\" or {companion, tolerance, quantity}: after the job, one coarser companion run estimates the error of every final value (the result's accuracy.companion), at the companion's cost")
                                        .or_word("companion"));
inline const FieldDoc companion = declare(field("/outputs/error_estimate/companion", F::string, "the axis the companion is coarser along: grid (N/2), dt (x2, or /2 past the explicit limit) or mesh (n x 2/3)")
                                       .one_of({"grid", "dt", "mesh"}).by_default("grid"));
inline const FieldDoc tolerance = declare(field("/outputs/error_estimate/tolerance", F::number, "relative error of quantity the result checks itself against (accuracy.tolerance_met), by its reference or its companion")
                                       .gt(0).lt(1));
inline const FieldDoc tolerance_quantity = declare(field("/outputs/error_estimate/quantity", F::string, "the final value the tolerance applies to")
                                                .one_of(sim::final_value_keys()).by_default("taylor_D"));

}  // namespace ghostflow::spec::doc
