// The job-spec layer: examples parse, defaults fill in, physical units convert, and every bad spec
// is refused with an error that names the JSON path of the offending value.
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"
#include "spec/sweep.hpp"

#include "spec_test_jobs.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace ghostflow::test;
using ghostflow::spec::normalised_spec;
namespace sim = ghostflow::sim;


TEST_CASE("every example job in schema/examples parses", "[spec]") {
  const std::filesystem::path dir = std::filesystem::path(GHOSTFLOW_SOURCE_DIR) / "schema" / "examples";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().filename().string());
    std::ifstream in(entry.path());
    const json job = json::parse(in);
    std::string what;
    try {
      if (job.contains("sweep"))
        ghostflow::spec::expand_sweep(job);  // a sweep parses when every child does
      else
        parse_job(job);
    } catch (const SpecException& e) {
      what = e.what();
    }
    CHECK(what == "");
    ++count;
  }
  CHECK(count >= 6);
}

TEST_CASE("the example scenes carry what their names say", "[spec]") {
  const auto load = [](const char* name) {
    std::ifstream in(std::filesystem::path(GHOSTFLOW_SOURCE_DIR) / "schema" / "examples" / name);
    return parse_job(json::parse(in));
  };
  const sim::Scene nh = load("sphere_neo_hookean.json");
  CHECK(nh.capsule().membrane.G == 0.0125);
  CHECK(nh.domain.grid == 32);
  CHECK(nh.outputs.reference == sim::Reference::linear_theory);
  CHECK(nh.outputs.wants(sim::Observable::element_area));

  const sim::Scene oblate = load("oblate_neo_hookean.json");
  CHECK(oblate.capsule().shape.type == sim::ShapeType::spheroid);
  CHECK(oblate.capsule().membrane.law == sim::LawType::quadratic);
  CHECK(oblate.capsule().membrane.alpha[1] == Approx(2.0 / 3.0));
  CHECK(oblate.capsule().membrane.alpha[2] == Approx(1.0 / 3.0));

  const sim::Scene es = load("oblate_evans_skalak.json");
  CHECK(es.capsule().shape.reference_radius == sim::ReferenceRadius::equal_area);
  CHECK(es.outputs.tank_treading);
  CHECK(es.outputs.histogram_times == std::vector<double>{es.time.end});

  const sim::Scene disc = load("biconcave.json");
  CHECK(disc.outputs.profile_times == std::vector<double>{0, 1, 2, 3, 4});

  const sim::Scene inflated = load("sphere_inflated.json");
  CHECK(inflated.capsule().membrane.inflation == 0.05);
  CHECK(inflated.outputs.reference == sim::Reference::none);  // linear theory is for stress-free membranes
}

TEST_CASE("histograms without times are taken at the end of the run", "[spec]") {
  json job = minimal_job();
  job["outputs"] = {{"histograms", json::object()}};
  const sim::Scene s = parse_job(job);
  CHECK(s.outputs.histogram_times == std::vector<double>{0.5});
  CHECK(s.outputs.histogram_bin_width == 0.005);
}

TEST_CASE("physical inputs give G = eta*gamma_dot*a/mu = 0.0100 and beta = K/mu", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"] = json::parse(R"({"law": "evans_skalak", "physical": {
      "viscosity_cP": 1.2, "shear_rate_per_s": 15, "radius_cm": 3.338e-4,
      "modulus_dyn_per_cm": 6e-3, "area_modulus_dyn_per_cm": 0.06}})");
  const sim::Scene s = parse_job(job);
  INFO("G = " << s.capsule().membrane.G);
  CHECK(s.capsule().membrane.G == Approx(0.0100).epsilon(2e-3));
  CHECK(s.capsule().membrane.G == Approx(0.012 * 15 * 3.338e-4 / 6e-3).epsilon(1e-12));
  CHECK(s.capsule().membrane.beta == Approx(10.0));
  // Evans-Skalak G is based on mu itself, so Ca = G.
  CHECK(s.capsule().membrane.G / sim::shear_modulus_in_law_units(s.capsule().membrane) == Approx(s.capsule().membrane.G));

  const json n = normalised_spec(s, job);
  CHECK(n["capsule"]["membrane"]["G"].get<double>() == Approx(s.capsule().membrane.G));
  CHECK(n["capsule"]["membrane"]["beta"].get<double>() == Approx(10.0));
  CHECK(n["capsule"]["membrane"]["physical"]["viscosity_cP"] == 1.2);

  // Moduli that would make G a denormal (1/G infinite) or beta past 1e9 are refused where they come from.
  job["capsule"]["membrane"]["physical"]["modulus_dyn_per_cm"] = 1e300;
  CHECK(has_error(job, "/capsule/membrane/physical", "out_of_range"));
  job["capsule"]["membrane"]["physical"]["modulus_dyn_per_cm"] = 1e-12;
  CHECK(has_error(job, "/capsule/membrane/physical", "out_of_range"));  // beta = 6e10
  job["capsule"]["membrane"] = {{"law", "neo_hookean"}, {"G", 5e-324}};
  CHECK(has_error(job, "/capsule/membrane/G", "out_of_range"));
}

TEST_CASE("physical inputs for a neo-Hookean membrane give Ca = 3 G", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"] = json::parse(R"({"law": "neo_hookean", "physical": {
      "viscosity_cP": 1.2, "shear_rate_per_s": 15, "radius_cm": 3.338e-4, "modulus_dyn_per_cm": 0.018}})");
  const sim::Scene s = parse_job(job);
  const double Ca = s.capsule().membrane.G / sim::shear_modulus_in_law_units(s.capsule().membrane);
  INFO("G = " << s.capsule().membrane.G << ", Ca = " << Ca);
  CHECK(s.capsule().membrane.G == Approx(0.012 * 15 * 3.338e-4 / 0.018));
  CHECK(Ca == Approx(3 * s.capsule().membrane.G));
}

TEST_CASE("G and physical together are refused", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"]["physical"] = {{"viscosity_cP", 1.2}, {"shear_rate_per_s", 15},
                                            {"radius_cm", 3.338e-4}, {"modulus_dyn_per_cm", 0.018}};
  CHECK(has_error(job, "/capsule/membrane/G", "conflicting_fields"));
}

TEST_CASE("an unknown law names /capsule/membrane/law and lists the valid ones", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"]["law"] = "mooney_rivlin";
  const auto errors = errors_of(job);
  const auto* e = error_at(errors, "/capsule/membrane/law");
  REQUIRE(e);
  CHECK(e->code == "unknown_value");
  CHECK_THAT(e->message, Catch::Contains("neo_hookean") && Catch::Contains("evans_skalak") &&
                             Catch::Contains("skalak") && Catch::Contains("quadratic"));
}

TEST_CASE("a missing G names /capsule/membrane/G", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"].erase("G");
  CHECK(has_error(job, "/capsule/membrane/G", "missing_field"));
}

TEST_CASE("Evans-Skalak needs beta", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"]["law"] = "evans_skalak";
  CHECK(has_error(job, "/capsule/membrane/beta", "missing_field"));
}

TEST_CASE("a quadratic law needs exactly one of alpha and preset, with a3 > 0", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"]["law"] = "quadratic";
  CHECK(has_error(job, "/capsule/membrane/alpha", "missing_field"));
  job["capsule"]["membrane"]["alpha"] = {0, 0.5, 0.5};
  job["capsule"]["membrane"]["preset"] = "neo_hookean";
  CHECK(has_error(job, "/capsule/membrane/preset", "conflicting_fields"));
  job["capsule"]["membrane"].erase("preset");
  job["capsule"]["membrane"]["alpha"] = {0, 0.5, -0.1};
  CHECK(has_error(job, "/capsule/membrane/alpha/2", "out_of_range"));
  job["capsule"]["membrane"]["alpha"] = {0, 0.5};
  CHECK(has_error(job, "/capsule/membrane/alpha"));
  job["capsule"]["membrane"]["alpha"] = {0.1, 0.6, 0.3};
  CHECK(parse_job(job).capsule().membrane.alpha[0] == 0.1);
}

TEST_CASE("a law's field used with another law is reported where it does not apply", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"]["beta"] = 3;
  CHECK(has_error(job, "/capsule/membrane/beta", "unknown_field"));
}

TEST_CASE("a negative grid and an odd grid name /domain/grid", "[spec]") {
  json job = minimal_job();
  job["domain"] = {{"grid", -32}};
  const auto errors = errors_of(job);
  const auto* e = error_at(errors, "/domain/grid");
  REQUIRE(e);
  CHECK(e->code == "out_of_range");
  CHECK_THAT(e->message, Catch::Contains(">= 8") && Catch::Contains("-32"));

  job["domain"] = {{"grid", 33}};
  CHECK(has_error(job, "/domain/grid", "odd_grid"));
  job["domain"] = {{"grid", 1024}};
  CHECK(has_error(job, "/domain/grid", "out_of_range"));
  job["domain"] = {{"grid", 32.5}};
  CHECK(has_error(job, "/domain/grid", "wrong_type"));
}

TEST_CASE("capsule extents follow the reference radius", "[spec]") {
  using ghostflow::spec::capsule_extent;
  sim::ShapeSpec s;
  CHECK(capsule_extent(s) == 2.0);
  s.type = sim::ShapeType::spheroid;
  s.aspect = 0.5;
  s.reference_radius = sim::ReferenceRadius::equal_volume;
  CHECK(capsule_extent(s) == Approx(2 * std::cbrt(2.0)));
  s.reference_radius = sim::ReferenceRadius::equal_area;
  const double area = capsule_extent(s);
  CHECK(area < 2 * std::cbrt(2.0));  // an oblate spheroid has more area than its equal-volume sphere
  CHECK(area > 2.0);
  s.type = sim::ShapeType::biconcave;
  const double disc = capsule_extent(s);
  INFO("biconcave equal-area extent " << disc);
  // Evans-Fung: rim radius 3.91 um, area ~135 um^2 -> rim / equal-area radius ~ 1.19.
  CHECK(disc == Approx(2 * 1.19).epsilon(0.02));
  s.reference_radius = sim::ReferenceRadius::equal_volume;
  CHECK(capsule_extent(s) > disc);  // the discoid holds less volume than area suggests
}

TEST_CASE("the imposed driver with reynolds > 0 names /flow/driver", "[spec]") {
  json job = minimal_job();
  job["flow"] = {{"driver", "imposed"}, {"reynolds", 0.1}};
  const auto errors = errors_of(job);
  const auto* e = error_at(errors, "/flow/driver");
  REQUIRE(e);
  CHECK_THAT(e->message, Catch::Contains("Stokes-only"));
  job["flow"]["reynolds"] = 0;
  CHECK(parse_job(job).flow.driver == sim::Driver::imposed);
}

TEST_CASE("an unknown output series names its index", "[spec]") {
  json job = minimal_job();
  job["outputs"] = {{"series", {"taylor", "area", "vorticity"}}};
  CHECK(has_error(job, "/outputs/series/2", "unknown_value"));
}

TEST_CASE("unknown fields are reported at their path, at any depth", "[spec]") {
  json job = minimal_job();
  job["colour"] = "red";
  job["capsule"]["membrane"]["Gee"] = 1;
  job["domain"] = {{"boxx", 4}};
  job["outputs"] = {{"histograms", {{"bins", 10}}}};
  const auto errors = errors_of(job);
  for (const char* path : {"/colour", "/capsule/membrane/Gee", "/domain/boxx", "/outputs/histograms/bins"}) {
    INFO(path);
    const auto* e = error_at(errors, path);
    REQUIRE(e);
    CHECK(e->code == "unknown_field");
  }
  CHECK(errors.size() == 4);
}

TEST_CASE("a misspelt field gets a suggestion and the list of fields that may go there", "[spec]") {
  json job = minimal_job();
  job["outputs"] = {{"snapshot", {{"times", {0.5}}}}};
  const auto errors = errors_of(job);
  const auto* e = error_at(errors, "/outputs/snapshot");
  REQUIRE(e);
  CHECK_THAT(e->message, Catch::Contains("did you mean 'snapshots'") && Catch::Contains("histograms"));
}

TEST_CASE("a sphere does not take spheroid fields", "[spec]") {
  json job = minimal_job();
  job["capsule"]["shape"]["aspect"] = 0.5;
  CHECK(has_error(job, "/capsule/shape/aspect", "unknown_field"));
}

TEST_CASE("non-spheres require the reference radius and spheroids the aspect", "[spec]") {
  json job = minimal_job();
  job["capsule"]["shape"] = {{"type", "spheroid"}};
  CHECK(has_error(job, "/capsule/shape/aspect", "missing_field"));
  CHECK(has_error(job, "/capsule/shape/reference_radius", "missing_field"));
  job["capsule"]["shape"] = {{"type", "spheroid"}, {"aspect", 1.5}, {"reference_radius", "equal_area"}};
  CHECK(has_error(job, "/capsule/shape/aspect", "out_of_range"));
}

TEST_CASE("linear theory for a spheroid names /outputs/reference", "[spec]") {
  json job = minimal_job();
  job["capsule"]["shape"] = {{"type", "spheroid"}, {"aspect", 0.5}, {"reference_radius", "equal_volume"}};
  job["outputs"] = {{"series", {"taylor"}}, {"reference", "linear_theory"}};
  CHECK(has_error(job, "/outputs/reference", "incompatible_fields"));
}

TEST_CASE("time limits: positive dt and end, at most 1e7 steps, outputs within the run", "[spec]") {
  json job = minimal_job();
  job["time"] = {{"dt", 1e-8}, {"end", 1.0}};
  const auto errors = errors_of(job);
  const auto* e = error_at(errors, "/time/dt");
  REQUIRE(e);
  CHECK(e->code == "too_many_steps");
  CHECK_THAT(e->message, Catch::Contains("1e+08") && Catch::Contains("1e+07"));

  job["time"] = {{"dt", 0}, {"end", 1.0}};
  CHECK(has_error(job, "/time/dt", "out_of_range"));
  job["time"] = {{"dt", 0.002}, {"end", 0.0009}};  // no step at all
  CHECK(has_error(job, "/time/end", "out_of_range"));
  job["time"] = {{"dt", 0.002}, {"end", 0.002}};
  CHECK(errors_of(job).empty());
  job["time"] = {{"dt", 0.02}, {"end", 1.0}};
  CHECK(has_error(job, "/outputs/every", "out_of_range"));  // the default 0.01 < dt
  job["time"] = {{"dt", 0.001}, {"end", 1.0}};
  job["outputs"] = {{"profiles", {{"times", {0.5, 1.5}}}}};
  CHECK(has_error(job, "/outputs/profiles/times/1", "out_of_range"));
  job.erase("time");
  CHECK(has_error(job, "/time", "missing_field"));
}

TEST_CASE("all errors are reported at once", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"]["law"] = "rubber";
  job["domain"] = {{"grid", 31}};
  job["numerics"] = {{"threads", 0}, {"kernel", "gaussian"}};
  job["outputs"] = {{"series", {"taylor", 3}}};
  const auto errors = errors_of(job);
  for (const char* path : {"/capsule/membrane/law", "/domain/grid", "/numerics/threads",
                           "/numerics/kernel", "/outputs/series/1"}) {
    INFO(path);
    CHECK(error_at(errors, path));
  }
}

TEST_CASE("a job that is not an object is refused", "[spec]") {
  CHECK(has_error(json::array(), "", "wrong_type"));
}

TEST_CASE("every declared field is documented with a path, type and help line", "[spec]") {
  const auto& fields = ghostflow::spec::documented_fields();
  CHECK(fields.size() > 40);
  bool has_G = false;
  for (const auto& f : fields) {
    INFO(f.path);
    CHECK(f.path.starts_with("/"));
    CHECK_FALSE(f.help.empty());
    if (f.path == "/capsule/membrane/G") {
      has_G = true;
      CHECK(ghostflow::spec::to_json(f)["minimum"] == 1e-9);
    }
  }
  CHECK(has_G);
}

TEST_CASE("output volume is bounded: samples, output times, bin width, snapshot nodes", "[spec]") {
  json job = minimal_job();
  job["time"] = {{"dt", 0.001}, {"end", 10000.0}};  // 1e7 steps, the step limit itself
  job["outputs"] = {{"every", 0.001}, {"series", {"taylor"}}};
  CHECK(has_error(job, "/outputs/every", "too_many_samples"));
  job["outputs"]["every"] = 0.1;  // 1e5 samples: the limit, accepted
  CHECK(errors_of(job).empty());
  // The default interval can be what is too fine: the message says so.
  job["outputs"].erase("every");
  const auto by_default = errors_of(job);
  REQUIRE(error_at(by_default, "/outputs/every"));
  CHECK_THAT(error_at(by_default, "/outputs/every")->message, Catch::Contains("default"));

  job = minimal_job();
  job["outputs"]["profiles"]["times"] = json::array();
  for (int i = 0; i <= 100; ++i) job["outputs"]["profiles"]["times"].push_back(0.001 * i);
  CHECK(has_error(job, "/outputs/profiles/times", "too_many_items"));
  CHECK(errors_of(job).size() == 1);  // one error for the array, none per item

  job = minimal_job();
  job["outputs"]["histograms"] = {{"bin_width", 1e-9}};
  CHECK(has_error(job, "/outputs/histograms/bin_width", "out_of_range"));

  job = minimal_job();
  job["capsule"]["mesh"] = {{"n", 100}};  // 60,002 nodes: at most 33 snapshots
  job["outputs"]["snapshots"]["times"] = json::array();
  for (int i = 0; i < 34; ++i) job["outputs"]["snapshots"]["times"].push_back(0.01 * i);
  const auto errors = errors_of(job);
  REQUIRE(error_at(errors, "/outputs/snapshots/times"));
  CHECK(error_at(errors, "/outputs/snapshots/times")->code == "too_much_output");
  CHECK_THAT(error_at(errors, "/outputs/snapshots/times")->message, Catch::Contains("at most 33 snapshots"));
  job["outputs"]["snapshots"]["times"].erase(33);
  CHECK(errors_of(job).empty());
}

TEST_CASE("at most 100 errors are reported, then one that says there are more", "[spec]") {
  json job = minimal_job();
  for (int i = 0; i < 5000; ++i) job[std::string("x").append(std::to_string(i))] = i;  // not "x" + ...: GCC 12 -Wrestrict
  const auto errors = errors_of(job);
  REQUIRE(errors.size() == ghostflow::spec::max_reported_errors + 1);
  CHECK(errors[0].code == "unknown_field");
  CHECK(errors.back().code == "too_many_errors");
  CHECK(errors.back().path.empty());
}


TEST_CASE("capsules: several capsules, each with its own shape, mesh, membrane and center", "[spec][capsules]") {
  const sim::Scene s = parse_job(two_capsule_job());
  REQUIRE(s.capsules.size() == 2);
  CHECK(s.capsules[0].center == std::array<double, 3>{-1.5, 0, 0});
  CHECK(s.capsules[1].center == std::array<double, 3>{1.5, 0.5, 0});
  CHECK(s.capsules[1].mesh.n == 10);
  CHECK(s.capsules[1].membrane.law == sim::LawType::evans_skalak);
  // The normalised spec keeps the array, and reads back as the same scene.
  const json n = normalised_spec(s, two_capsule_job());
  REQUIRE(n.contains("capsules"));
  CHECK_FALSE(n.contains("capsule"));
  const sim::Scene again = parse_job(n);
  CHECK(again.capsules[1].center == s.capsules[1].center);
  CHECK(again.capsules[1].membrane.beta == 10);
  // The one-capsule shorthand stays a shorthand, with its center filled in.
  const json one = normalised_spec(parse_job(minimal_job()), minimal_job());
  REQUIRE(one.contains("capsule"));
  CHECK(one["capsule"]["center"] == json::array({0.0, 0.0, 0.0}));
}

TEST_CASE("capsules: errors name the item's path, capsule and capsules together are refused", "[spec][capsules]") {
  json job = two_capsule_job();
  job["capsules"][1]["membrane"]["G"] = -1;
  job["capsules"][0]["mesh"]["nn"] = 3;
  CHECK(has_error(job, "/capsules/1/membrane/G", "out_of_range"));
  CHECK(has_error(job, "/capsules/0/mesh/nn", "unknown_field"));

  job = two_capsule_job();
  job["capsule"] = job["capsules"][0];
  CHECK(has_error(job, "/capsules", "conflicting_fields"));

  job = two_capsule_job();
  job.erase("capsules");
  CHECK(has_error(job, "/capsule", "missing_field"));

  job = two_capsule_job();
  job["capsules"] = json::array();
  CHECK(has_error(job, "/capsules", "wrong_type"));
  job["capsules"] = json::array({1});
  CHECK(has_error(job, "/capsules/0", "wrong_type"));

  job = two_capsule_job();
  job["capsules"][1]["center"] = {1, 2};
  CHECK(has_error(job, "/capsules/1/center", "wrong_type"));
}

TEST_CASE("the semi-implicit integrator: Stokes only, its solver fields only with it, echoed when used", "[spec]") {
  json job = minimal_job();
  job["numerics"] = {{"integrator", "semi_implicit"}, {"implicit_tolerance", 1e-6}, {"implicit_max_iterations", 300}};
  REQUIRE(errors_of(job).empty());
  const sim::Scene s = parse_job(job);
  CHECK(s.numerics.integrator == sim::Integrator::semi_implicit);
  CHECK(s.numerics.implicit_tolerance == 1e-6);
  CHECK(s.numerics.implicit_max_iterations == 300);
  const json n = normalised_spec(s, job);
  CHECK(n["numerics"]["implicit_tolerance"] == 1e-6);
  CHECK(ghostflow::spec::parse_normalised(n).numerics.implicit_max_iterations == 300);

  job["flow"] = {{"reynolds", 0.1}};
  CHECK(has_error(job, "/numerics/integrator", "incompatible_fields"));
  job["numerics"]["integrator"] = "ros2";
  CHECK(has_error(job, "/numerics/integrator", "incompatible_fields"));
  job.erase("flow");
  CHECK(errors_of(job).empty());

  json explicit_job = minimal_job();
  explicit_job["numerics"] = {{"implicit_tolerance", 1e-6}};
  CHECK(has_error(explicit_job, "/numerics/implicit_tolerance", "incompatible_fields"));
  CHECK_FALSE(normalised_spec(parse_job(minimal_job()), minimal_job())["numerics"].contains("implicit_tolerance"));

  job = minimal_job();
  job["numerics"] = {{"integrator", "semi_implicit"}, {"implicit_tolerance", 0.5}};
  CHECK(has_error(job, "/numerics/implicit_tolerance"));
}

TEST_CASE("dt auto: admitted on the engine's prediction, echoed as auto, bounded like any dt", "[spec][time_step]") {
  json job = minimal_job();
  job["time"]["dt"] = "auto";
  const sim::Scene s = parse_job(job);
  CHECK(s.time.dt_auto);
  // The prediction the admission checks and the dry run use: neo-Hookean G = 0.0125 is limited
  // by accuracy (0.25 Ca = 0.0094, capped at 0.005), on a step that divides outputs.every.
  CHECK(s.time.dt == Approx(0.005));
  const json n = normalised_spec(s, job);
  CHECK(n["time"]["dt"] == "auto");
  CHECK(ghostflow::spec::parse_normalised(n).time.dt_auto);

  job["time"]["dt"] = "fast";
  REQUIRE(has_error(job, "/time/dt", "wrong_type"));
  CHECK_THAT(error_at(errors_of(job), "/time/dt")->message, Catch::Contains("or \"auto\""));

  // The red-cell modulus with an explicit step: auto would take ~1e7 steps for gd t = 20.
  json stiff = minimal_job();
  stiff["capsule"]["membrane"] = {{"law", "evans_skalak"}, {"G", 0.03}, {"beta", 8.3e4}};
  stiff["time"] = {{"dt", "auto"}, {"end", 20}};
  REQUIRE(has_error(stiff, "/time/dt", "too_many_steps"));
  CHECK_THAT(error_at(errors_of(stiff), "/time/dt")->message, Catch::Contains("semi_implicit"));
  stiff["numerics"] = {{"integrator", "semi_implicit"}};
  CHECK(errors_of(stiff).empty());

  // Inertia: auto picks what the explicit advection can take instead of being refused.
  json inertial = minimal_job();
  inertial["flow"] = {{"reynolds", 1000}};
  inertial["time"]["dt"] = "auto";
  REQUIRE(errors_of(inertial).empty());
  CHECK(parse_job(inertial).time.dt <= 0.8 * 5e-4 * (1 + 1e-12));
}

TEST_CASE("outputs.error_estimate: the companion word, the object, and what it refuses", "[spec]") {
  json job = minimal_job();
  job["outputs"] = {{"series", {"taylor"}}, {"error_estimate", "companion"}};
  const sim::Scene word = parse_job(job);
  CHECK(word.outputs.companion == sim::CompanionAxis::grid);
  CHECK(word.outputs.tolerance == 0);
  const json normalised = ghostflow::spec::normalised_spec(word, job);
  CHECK(normalised.at("/outputs/error_estimate"_json_pointer) == json({{"companion", "grid"}, {"quantity", "taylor_D"}}));
  CHECK(ghostflow::spec::parse_normalised(normalised).outputs.companion == sim::CompanionAxis::grid);

  job["outputs"]["error_estimate"] = {{"companion", "dt"}, {"tolerance", 0.01}};
  const sim::Scene object = parse_job(job);
  CHECK(object.outputs.companion == sim::CompanionAxis::dt);
  CHECK(object.outputs.tolerance == 0.01);

  // Without it nothing changes: the normalised spec of a job that asks for none has no such key.
  CHECK_FALSE(ghostflow::spec::normalised_spec(parse_job(minimal_job()), minimal_job())["outputs"].contains("error_estimate"));

  job["outputs"]["error_estimate"] = {{"quantity", "tank_treading_period"}};
  CHECK(has_error(job, "/outputs/error_estimate/quantity", "incompatible_fields"));
  job["outputs"]["error_estimate"] = {{"tolerance", 1.5}};
  CHECK(has_error(job, "/outputs/error_estimate/tolerance", "out_of_range"));
  job["outputs"]["error_estimate"] = "coarser";
  CHECK(has_error(job, "/outputs/error_estimate", "wrong_type"));
  job["outputs"]["error_estimate"] = "companion";
  job["domain"] = {{"grid", 8}};
  job["domain"]["box"] = 8.0;
  CHECK(has_error(job, "/outputs/error_estimate/companion", "incompatible_fields"));
}

TEST_CASE("area_discretisation: node for Evans-Skalak, echoed, and refused for other laws and unknown values", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"] = {{"law", "evans_skalak"}, {"G", 0.03}, {"beta", 1e4}, {"area_discretisation", "node"}};
  const sim::Scene sc = parse_job(job);
  CHECK(sc.capsule().membrane.area_discretisation == sim::AreaDiscretisation::node);
  CHECK(normalised_spec(sc, job)["capsule"]["membrane"]["area_discretisation"] == "node");
  job["capsule"]["membrane"]["area_discretisation"] = "patch";
  CHECK(has_error(job, "/capsule/membrane/area_discretisation"));
  job = minimal_job();
  job["capsule"]["membrane"]["area_discretisation"] = "node";
  CHECK(has_error(job, "/capsule/membrane/area_discretisation", "unknown_field"));
}

TEST_CASE("inflation: a membrane prestress in [0, 0.25], echoed when set, without linear theory", "[spec]") {
  json job = minimal_job();
  job["capsule"]["membrane"]["inflation"] = 0.05;
  REQUIRE(errors_of(job).empty());
  const sim::Scene s = parse_job(job);
  CHECK(s.capsule().membrane.inflation == 0.05);
  const json n = normalised_spec(s, job);
  CHECK(n["capsule"]["membrane"]["inflation"] == 0.05);
  CHECK(ghostflow::spec::parse_normalised(n).capsule().membrane.inflation == 0.05);
  CHECK_FALSE(normalised_spec(parse_job(minimal_job()), minimal_job())["capsule"]["membrane"].contains("inflation"));

  job["capsule"]["membrane"]["inflation"] = 0.3;
  CHECK(has_error(job, "/capsule/membrane/inflation", "out_of_range"));
  job["capsule"]["membrane"]["inflation"] = -0.01;
  CHECK(has_error(job, "/capsule/membrane/inflation", "out_of_range"));

  job["capsule"]["membrane"]["inflation"] = 0.05;
  job["outputs"] = {{"series", {"taylor"}}, {"reference", "linear_theory"}};
  CHECK(has_error(job, "/outputs/reference", "incompatible_fields"));
}

TEST_CASE("a refusal quotes the value as given and adds no second cause of its own making", "[spec]") {
  json job = minimal_job();
  job["time"] = {{"dt", 0.001}, {"end", 0.2}};
  job["outputs"] = {{"histograms", {{"times", {0.2000000001}}}}};
  const auto errors = errors_of(job);
  REQUIRE(errors.size() == 1);
  CHECK_THAT(errors[0].message, Catch::Contains("(got 0.2000000001)"));

  // An invalid series list is one error: not also "add taylor", which the list did name.
  job = minimal_job();
  job["outputs"] = {{"series", {"taylor", "bogus", 5}}, {"reference", "linear_theory"}};
  for (const auto& e : errors_of(job)) {
    INFO(e.path << ": " << e.message);
    CHECK(e.path.rfind("/outputs/series", 0) == 0);
  }
}

TEST_CASE("the priority is taken out of a job as its declaration says, an integer from -1000 to 1000", "[spec]") {
  std::vector<SpecError> errors;
  json job = json::parse(R"({"priority": 5, "name": "p"})");
  CHECK(take_priority(job, errors) == 5);
  CHECK_FALSE(job.contains("priority"));
  CHECK(errors.empty());
  json none = json::parse(R"({"name": "p"})");
  CHECK_FALSE(take_priority(none, errors));
  for (const char* bad : {R"({"priority": "high"})", R"({"priority": 1001})", R"({"priority": 1.5})"}) {
    INFO(bad);
    json j = json::parse(bad);
    std::vector<SpecError> e;
    CHECK_FALSE(take_priority(j, e));
    REQUIRE(e.size() == 1);
    CHECK(e[0].path == "/priority");
  }
}
