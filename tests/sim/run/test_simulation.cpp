// Validation of the coupled engine against linear theory and the paper's checkpoints, plus the
// guarantees a user relies on: blow-ups are diagnosed, cancellation is prompt, and a job computes
// only what it asked for.
#include "sim/run/simulation.hpp"

#include "sim/membrane/initial_mesh.hpp"
#include "sim/time/stable_dt_estimate.hpp"
#include "sim/membrane/strain_energy.hpp"
#include "test_scenes.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

using namespace ghostflow::sim;

namespace {

Scene sphere(LawType law, double G, int grid, double dt, double end) {
  Scene sc = ghostflow::test::sphere_scene(law, G, grid, dt, end);
  sc.outputs.reference = Reference::linear_theory;
  return sc;
}

double max_volume_change(const MemorySink& s) {
  double v = 0;
  for (const auto& smp : s.samples) v = std::max(v, std::abs(smp.values.at("volume_ratio") - 1.0));
  return v;
}

struct Validation {
  double final_rel, max_rel, volume;
};

Validation run_against_theory(const Scene& sc, const char* label) {
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  REQUIRE(r.linear_theory);
  const Validation v{r.linear_theory->taylor_D_final_rel, r.linear_theory->taylor_D_max_rel,
                     max_volume_change(sink)};
  std::cout << label << ": D error vs linear theory at the end " << 100 * v.final_rel
            << " %, max " << 100 * v.max_rel << " %, max |V/V0-1| " << 100 * v.volume << " %, "
            << r.step_ms << " ms/step\n";
  return v;
}

}  // namespace

TEST_CASE("neo-Hookean sphere follows linear theory within 3% (32^3, dt 0.001, to gd t = 0.5)",
          "[simulation][validation]") {
  for (double G : {0.0125, 0.025}) {
    const Validation v = run_against_theory(sphere(LawType::neo_hookean, G, 32, 0.001, 0.5),
                                            G == 0.0125 ? "NH G=0.0125 32^3" : "NH G=0.025 32^3");
    CHECK(v.final_rel < 0.03);
    CHECK(v.volume < 0.002);
  }
}

TEST_CASE("Evans-Skalak sphere (beta 10, G 0.01) follows linear theory within 8% on 32^3 at gd t = 0.292",
          "[simulation][validation]") {
  const Validation v = run_against_theory(sphere(LawType::evans_skalak, 0.01, 32, 0.001, 0.292), "ES 32^3");
  CHECK(v.final_rel < 0.08);
  CHECK(v.volume < 0.002);
}

TEST_CASE("Evans-Skalak sphere (beta 10, G 0.01) follows linear theory within 1% on 64^3 at gd t = 0.292",
          "[simulation][validation]") {
  const Validation v = run_against_theory(sphere(LawType::evans_skalak, 0.01, 64, 0.001, 0.292), "ES 64^3");
  CHECK(v.final_rel < 0.01);
  CHECK(v.volume < 0.002);
}

TEST_CASE("a very stiff capsule in shear rotates at gamma_dot/2 without deforming", "[simulation]") {
  Scene sc = sphere(LawType::evans_skalak, 2e-4, 32, 5e-5, 0.1);
  sc.outputs.reference = Reference::none;
  sc.outputs.every = 0.1;
  sc.capsule().mesh.n = 12;
  sc.outputs.snapshot_times = {sc.time.end};
  const TriMesh mesh = build_initial_mesh(sc);
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  const double D = sink.samples.back().values.at("taylor_D");
  // Rotation angle of the membrane about z from the final VTK snapshot's points.
  REQUIRE(sink.snapshots.size() == 1);
  std::istringstream vtk(sink.snapshots[0].second);
  std::string word;
  while (vtk >> word && word != "POINTS") {}
  std::size_t count = 0;
  vtk >> count >> word;
  REQUIRE(count == mesh.nodes.size());
  Positions end(count);
  Vec3 c0 = Vec3::Zero(), c1 = Vec3::Zero();
  for (std::size_t n = 0; n < count; ++n) {
    vtk >> end[n].x() >> end[n].y() >> end[n].z();
    c0 += mesh.nodes[n] / double(count);
    c1 += end[n] / double(count);
  }
  double angle = 0, weight = 0;
  for (std::size_t n = 0; n < count; ++n) {
    const Vec3 a = mesh.nodes[n] - c0, b = end[n] - c1;
    const double r2 = a.x() * a.x() + a.y() * a.y();
    angle += r2 * std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
    weight += r2;
  }
  angle /= weight;
  const double rate = -angle / sc.time.end;  // clockwise for a positive shear rate
  std::cout << "stiff capsule: D at gd t = 0.1 is " << D << ", rotation rate " << rate
            << " (rigid sphere: 0.5)\n";
  CHECK(D < 1e-3);
  CHECK(rate == Approx(0.5).epsilon(0.03));
  CHECK(max_volume_change(sink) < 1e-3);
}

TEST_CASE("a job whose dt is far too large fails with numerical_instability in bounded time",
          "[simulation][stability]") {
  Scene sc = sphere(LawType::evans_skalak, 0.01, 32, 0.05, 20.0);  // dt ~ 10x the limit
  sc.outputs.add(Observable::area);
  sc.outputs.add(Observable::element_area);
  MemorySink sink;
  const auto t0 = std::chrono::steady_clock::now();
  const RunSummary r = run_simulation(sc, sink);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "unstable job: " << r.error_message << " (" << secs << " s)\n";
  CHECK(r.status == RunSummary::Status::failed);
  CHECK(r.error_code == "numerical_instability");
  REQUIRE(r.instability);
  CHECK(r.instability->step < 400);
  CHECK(r.instability->dt_stable_estimate > 0.001);
  CHECK(r.instability->dt_stable_estimate < 0.05);
  for (const auto& s : sink.samples)
    for (const auto& [k, v] : s.values) CHECK(std::isfinite(v));
}

TEST_CASE("the predicted explicit limit separates stable from unstable time steps", "[simulation][stability]") {
  Scene sc = sphere(LawType::evans_skalak, 0.01, 32, 0.001, 0.3);
  sc.outputs.reference = Reference::none;
  const StableDtEstimate est = estimate_stable_dt(sc);
  const double h = sc.domain.box / sc.domain.grid;
  const double rule = 41 * h * sc.capsule().membrane.G / (sc.capsule().membrane.beta + 1);  // docs/method.md#physics-notes
  std::cout << "ES beta 10 G 0.01 32^3: predicted dt_max " << est.dt_max << " (" << est.iterations
            << " iterations), rule of thumb 41 h G/(beta+1) = " << rule << "\n";
  CHECK(est.dt_max == Approx(rule).epsilon(0.25));
  sc.time.dt = 0.8 * est.dt_max;
  MemorySink ok_sink;
  CHECK(run_simulation(sc, ok_sink).status == RunSummary::Status::succeeded);
  sc.time.dt = 1.3 * est.dt_max;
  MemorySink bad_sink;
  const RunSummary bad = run_simulation(sc, bad_sink);
  std::cout << "at 1.3 dt_max: " << bad.error_message << "\n";
  CHECK(bad.status == RunSummary::Status::failed);
}

TEST_CASE("a Stokes job that asks only for taylor does only that work", "[simulation][work]") {
  Scene sc = sphere(LawType::neo_hookean, 0.05, 16, 0.002, 0.02);
  sc.capsule().mesh.n = 8;
  sc.outputs.series = {Observable::taylor};
  sc.outputs.reference = Reference::none;
  sc.flow.driver = Driver::imposed;
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  const long N = 16;
  // Three force and three velocity fields, no history or advection arrays.
  CHECK(r.work.fluid_bytes == long(6 * N * N * 2 * (N / 2 + 1) * sizeof(double)));
  CHECK(r.work.plane_force_bytes == 0);  // imposed driver: no force planes
  CHECK(r.work.histograms == 0);
  CHECK(r.work.profiles == 0);
  CHECK(r.work.snapshots == 0);
  CHECK(r.work.tank_treading == 0);
  CHECK(r.work.fluid_solves == r.steps);
  CHECK(r.work.section_cuts == long(sink.samples.size()));
  CHECK(sink.histograms.empty());
  CHECK(sink.profiles.empty());
  for (const auto& s : sink.samples) {
    CHECK(s.values.size() == 1);
    CHECK(s.values.count("taylor_D") == 1);
  }
}

TEST_CASE("histograms, profiles, snapshots and tank treading are computed when asked", "[simulation][work]") {
  Scene sc = sphere(LawType::neo_hookean, 0.05, 16, 0.002, 0.1);
  sc.capsule().mesh.n = 8;
  sc.outputs.reference = Reference::none;
  sc.outputs.histogram_times = {0.05, -1};
  sc.outputs.profile_times = {0.0, 0.1};
  sc.outputs.snapshot_times = {0.1};
  sc.outputs.tank_treading = true;
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  CHECK(sink.histograms.size() == 2);
  CHECK(sink.profiles.size() == 2);
  CHECK(sink.snapshots.size() == 1);
  CHECK(r.work.tank_treading == 1);
  CHECK(sink.snapshots[0].second.find("POLYDATA") != std::string::npos);
}

TEST_CASE("Navier-Stokes at a ghost-cell Reynolds number matches the Stokes run", "[simulation][ns]") {
  Scene st = sphere(LawType::neo_hookean, 0.05, 16, 0.002, 0.1);
  st.capsule().mesh.n = 8;
  Scene ns = st;
  ns.flow.reynolds = 5e-4;
  MemorySink a, b;
  const RunSummary ra = run_simulation(st, a), rb = run_simulation(ns, b);
  REQUIRE(ra.status == RunSummary::Status::succeeded);
  REQUIRE(rb.status == RunSummary::Status::succeeded);
  const double Da = a.samples.back().values.at("taylor_D"), Db = b.samples.back().values.at("taylor_D");
  std::cout << "D at gd t=0.1: Stokes " << Da << ", Navier-Stokes Re=5e-4 " << Db << "\n";
  CHECK(Db == Approx(Da).epsilon(0.02));
  CHECK(rb.work.fluid_bytes > ra.work.fluid_bytes);
}

using ghostflow::test::CancelAfter;

TEST_CASE("a cancelled job stops at the next step", "[simulation]") {
  Scene sc = sphere(LawType::neo_hookean, 0.05, 16, 0.002, 10.0);
  sc.capsule().mesh.n = 8;
  CancelAfter sink(5);
  const RunSummary r = run_simulation(sc, sink);
  CHECK(r.status == RunSummary::Status::cancelled);
  CHECK(r.steps == 5);
}

TEST_CASE("the initial mesh sits on the zero-velocity plane of the force-plane flow", "[simulation]") {
  Scene sc = sphere(LawType::neo_hookean, 0.05, 32, 0.001, 0.1);
  sc.capsule().mesh.n = 6;
  const TriMesh m = build_initial_mesh(sc);
  Vec3 c = Vec3::Zero();
  for (const auto& p : m.nodes) c += p;
  c /= double(m.nodes.size());
  CHECK(c.x() == Approx(2.0));
  CHECK(c.y() == Approx(2.0 + 0.5 * 4.0 / 32));
}

TEST_CASE("a run that throws still ends with a failed summary naming the error", "[simulation]") {
  Scene sc = sphere(LawType::neo_hookean, 0.05, 16, 0.002, 0.02);
  sc.domain.grid = 15;  // refused by the engine itself (the spec layer refuses it earlier)
  MemorySink sink;
  const RunSummary r = run_simulation_reporting_errors(sc, sink);
  CHECK(r.status == RunSummary::Status::failed);
  CHECK(r.error_code == "internal_error");
  CHECK(r.error_message.find("even") != std::string::npos);
}

namespace {

// Two identical neo-Hookean spheres on the same streamline, `gap` apart along the flow, about the
// box centre, in exact (imposed) shear.
Scene capsule_pair(double separation) {
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 32, 0.004, 0.4);
  sc.domain.box = 8.0;
  sc.flow.driver = Driver::imposed;
  sc.capsule().mesh.n = 8;
  sc.capsules.push_back(sc.capsule());
  sc.capsules[0].center = {-0.5 * separation, 0, 0};
  sc.capsules[1].center = {0.5 * separation, 0, 0};
  sc.outputs.series = {Observable::taylor, Observable::volume, Observable::centroid};
  return sc;
}

// The run's contact warning, or null.
const RunWarning* contact_warning(const RunSummary& r) {
  for (const auto& w : r.warnings)
    if (w.code == "capsules_in_contact") return &w;
  return nullptr;
}

}  // namespace

TEST_CASE("several capsules: one pass over all nodes, diagnostics and outcomes per capsule", "[simulation][capsules]") {
  const Scene sc = capsule_pair(4.0);
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  CHECK(r.nodes == 2 * (6 * 8 * 8 + 2));
  REQUIRE(r.capsules.size() == 2);
  CHECK(r.work.spreads == r.steps);  // both capsules spread in one pass per step
  const auto& last = sink.samples.back().values;
  REQUIRE(last.count("taylor_D"));
  REQUIRE(last.count("taylor_D@1"));
  // Point reflection through the box centre maps the pair onto itself in exact shear: both
  // capsules deform alike, to the mesh's own asymmetry (its triangulation is not exactly symmetric).
  const double D0 = last.at("taylor_D"), D1 = last.at("taylor_D@1");
  std::cout << "symmetric pair 4a apart: D = " << D0 << " and " << D1 << "\n";
  CHECK(D0 == Approx(D1).epsilon(1e-3));
  CHECK(last.at("centroid_y") - 4.0 == Approx(-(last.at("centroid_y@1") - 4.0)).margin(1e-3));
  // Their centroids started 4a apart along x at the centre line and stay on it (y), mirror images.
  CHECK(last.at("centroid_x@1") - last.at("centroid_x") == Approx(4.0).margin(0.05));
}

TEST_CASE("several capsules: far apart, each deforms as it would alone", "[simulation][capsules]") {
  // 4a apart in an 8a box (4a to the next image too): the disturbance of a capsule decays as
  // r^-2, so each should be within a few per cent of a lone capsule in the same box.
  const Scene pair = capsule_pair(4.0);
  Scene alone = pair;
  alone.capsules.resize(1);
  alone.capsules[0].center = {0, 0, 0};
  MemorySink a, b;
  REQUIRE(run_simulation(pair, a).status == RunSummary::Status::succeeded);
  REQUIRE(run_simulation(alone, b).status == RunSummary::Status::succeeded);
  const double D_pair = a.samples.back().values.at("taylor_D"), D_alone = b.samples.back().values.at("taylor_D");
  std::cout << "D(0.4) in a pair 4a apart " << D_pair << ", alone " << D_alone << "\n";
  CHECK(D_pair == Approx(D_alone).epsilon(0.05));
  CHECK(D_pair != D_alone);  // they do feel each other
}

TEST_CASE("capsules whose membranes have crossed stop the run with capsules_interpenetrated", "[simulation][capsules]") {
  // Placed 1.8 a apart (the spec layer refuses this; the engine is handed it directly): each
  // reaches 0.2 a into the other, which the first step's measure finds.
  Scene sc = capsule_pair(1.8);
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::failed);
  CHECK(r.error_code == "capsules_interpenetrated");
  REQUIRE(r.instability);
  CHECK(r.instability->step == 1);
  CHECK_THAT(r.error_message, Catch::Contains("has passed into capsule"));
  CHECK_THAT(r.error_message, Catch::Contains("refine the grid"));
  REQUIRE(sink.snapshots.size() == 1);  // the last good state
  CHECK(contact_warning(r) == nullptr);  // the failure says it all
}

TEST_CASE("capsules closer than the grid spacing get capsules_in_contact, and capsules apart do not", "[simulation][capsules]") {
  // Surfaces 0.1 a apart on a grid of h = 0.25 a: the film between them is not resolved.
  Scene sc = capsule_pair(2.1);
  sc.time.end = 0.02;
  MemorySink sink;
  const RunSummary close = run_simulation(sc, sink);
  REQUIRE(close.status == RunSummary::Status::succeeded);
  const RunWarning* contact = contact_warning(close);
  REQUIRE(contact);
  CHECK_THAT(contact->message, Catch::Contains("capsules 0 and 1 came within"));
  // 4a apart: never within h, not a word.
  MemorySink far_sink;
  const RunSummary apart = run_simulation(capsule_pair(4.0), far_sink);
  REQUIRE(apart.status == RunSummary::Status::succeeded);
  CHECK(contact_warning(apart) == nullptr);
}

TEST_CASE("a capsule closer to its own periodic image than the grid spacing gets capsules_in_contact",
          "[simulation][capsules]") {
  // A unit sphere in a 2.1 a box (the spec layer refuses boxes this small): 0.1 a from its
  // images, with h = 0.13 a.
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 16, 0.002, 0.01);
  sc.domain.box = 2.1;
  sc.flow.driver = Driver::imposed;
  sc.capsule().mesh.n = 8;
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  const RunWarning* contact = contact_warning(r);
  REQUIRE(contact);
  CHECK_THAT(contact->message, Catch::Contains("capsule 0 and its own periodic image came within"));
  CHECK_THAT(contact->message, Catch::Contains("refine the grid"));
}

TEST_CASE("a mesh coarser than the grid gets a warning that the kernel leaks between its nodes", "[simulation][warnings]") {
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 32, 0.002, 0.01);
  sc.capsule().mesh.n = 4;  // edges of about 0.4 a on a grid of h = 0.125 a
  MemorySink sink;
  const RunSummary coarse = run_simulation(sc, sink);
  REQUIRE(coarse.status == RunSummary::Status::succeeded);
  REQUIRE(coarse.warnings.size() == 1);
  CHECK(coarse.warnings[0].code == "under_resolved_membrane");
  CHECK_THAT(coarse.warnings[0].message, Catch::Contains("refine the mesh"));
  sc.capsule().mesh.n = 24;
  MemorySink fine_sink;
  CHECK(run_simulation(sc, fine_sink).warnings.empty());
}

TEST_CASE("a Navier-Stokes run whose grid does not resolve the flow says so", "[simulation][warnings]") {
  Scene sc = ghostflow::test::sphere_scene(LawType::neo_hookean, 0.05, 16, 0.001, 0.005);
  sc.capsule().mesh.n = 8;
  sc.flow.reynolds = 100;  // cell Reynolds number 100 * 2 * 0.25 = 50
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::succeeded);
  bool warned = false;
  for (const auto& w : r.warnings) warned |= w.code == "unresolved_inertia";
  CHECK(warned);
}

TEST_CASE("an area modulus far above the viscous stress is reported as locking the membrane", "[simulation][warnings]") {
  // The locking warning's message, or "" when there is none.
  const auto locking_warning = [](double beta, AreaDiscretisation where = AreaDiscretisation::element) {
    Scene sc = ghostflow::test::sphere_scene(LawType::evans_skalak, 0.3, 16, 0.002, 0.004);
    sc.capsule().mesh.n = 8;
    sc.capsule().membrane.beta = beta;
    sc.capsule().membrane.area_discretisation = where;
    sc.numerics.integrator = Integrator::semi_implicit;
    MemorySink sink;
    const RunSummary r = run_simulation(sc, sink);
    REQUIRE(r.status == RunSummary::Status::succeeded);
    for (const auto& w : r.warnings)
      if (w.code == "membrane_area_locking") return w.message;
    return std::string();
  };
  CHECK_THAT(locking_warning(1e5), Catch::Contains("K = 3.33e+05 eta gamma_dot a"));  // 1e5 / 0.3
  CHECK_THAT(locking_warning(1e5), Catch::Contains("area_discretisation"));  // the way out, for this law
  CHECK(locking_warning(100).empty());  // 333: free
  // On node patches the same modulus does not lock; ten times more does, and says so.
  CHECK(locking_warning(1e5, AreaDiscretisation::node).empty());
  CHECK_THAT(locking_warning(1e6, AreaDiscretisation::node), Catch::Contains("node patches"));
}

TEST_CASE("a failed run keeps its last good state as a VTK snapshot", "[simulation][stability]") {
  Scene sc = ghostflow::test::sphere_scene(LawType::evans_skalak, 0.01, 16, 0.05, 2.0);  // far past the limit
  sc.capsule().mesh.n = 8;
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::failed);
  REQUIRE(sink.snapshots.size() == 1);
  CHECK(sink.snapshots[0].first == Approx(r.instability->t - sc.time.dt));
  CHECK_THAT(sink.snapshots[0].second, Catch::Contains("last good state"));
  CHECK_THAT(r.error_message, Catch::Contains("last good state"));
  // The state written is finite: the VTK has no nan or inf.
  CHECK(sink.snapshots[0].second.find("nan") == std::string::npos);
  CHECK(sink.snapshots[0].second.find("inf") == std::string::npos);
}

TEST_CASE("an inflated membrane that leaks its volume away is told so, with the inflation named", "[simulation]") {
  // Evans-Skalak, beta 100, inflated by 10 %: its area term starts under a tension of about
  // K ((1 + 0.1)^2 - 1), whose pressure jump pushes 5 % of the volume out through the coarse
  // grid's smeared membrane within a fraction of a unit of gamma_dot t.
  Scene sc = ghostflow::test::sphere_scene(LawType::evans_skalak, 0.03, 16, 0.0015, 3.0);
  sc.capsule().membrane.beta = 100;
  sc.capsule().membrane.inflation = 0.1;
  sc.capsule().mesh.n = 8;
  MemorySink sink;
  const RunSummary r = run_simulation(sc, sink);
  REQUIRE(r.status == RunSummary::Status::failed);
  CHECK(r.error_code == "numerical_instability");
  CHECK_THAT(r.error_message, Catch::Contains("runaway volume"));
  CHECK_THAT(r.error_message, Catch::Contains("capsule.membrane.inflation 0.1"));
  CHECK_THAT(r.error_message, Catch::Contains("lower the inflation"));
  // The same sphere stress-free holds its volume over the same time.
  sc.capsule().membrane.inflation = 0;
  sc.time.end = 0.3;
  MemorySink plain;
  CHECK(run_simulation(sc, plain).status == RunSummary::Status::succeeded);
}
