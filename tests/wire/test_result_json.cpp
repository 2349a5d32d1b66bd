// The result JSON: only the parts a run produced appear, and no NaN or infinity ever reaches it
// (nlohmann would write them as null, which clients would read as data).
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"
#include "wire/result_json.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using ghostflow::wire::result_json;
using ghostflow::wire::spec_error_json;
using json = nlohmann::json;
namespace sim = ghostflow::sim;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

json spec_with_series() {
  return json::parse(R"({"name": "t", "outputs": {"series": ["taylor", "area"]}})");
}

sim::Sample sample(double t, double D, double area) {
  sim::Sample s;
  s.t = t;
  s.values = {{"taylor_D", D}, {"area_ratio", area}};
  return s;
}

sim::RunSummary plain_summary() {
  sim::RunSummary r;
  r.nodes = 866;
  r.elements = 1728;
  r.mesh_quality.area_ratio = 0.6;
  r.G = 0.05;
  r.Ca = 0.15;
  r.h = 0.25;
  r.wall_s = 1.5;
  r.steps = 100;
  r.step_ms = 15;
  r.work.fluid_solves = 100;
  return r;
}

// Walks the whole document: true if any number in it is null (where NaN would land) or non-finite.
bool has_null_or_non_finite(const json& j) {
  if (j.is_null()) return true;
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& v : j)
      if (has_null_or_non_finite(v)) return true;
  return false;
}

}  // namespace

TEST_CASE("a plain run's result has the fixed parts and only the asked-for ones", "[wire]") {
  sim::MemorySink sink;
  sink.samples = {sample(0, 0, 1), sample(0.01, 0.01, 1.0001)};
  const json r = result_json("job-1", spec_with_series(), plain_summary(), sink, {});
  CHECK(r["id"] == "job-1");
  CHECK(r["status"] == "succeeded");
  CHECK(r["spec"]["name"] == "t");
  CHECK(r["series"]["t"] == json({0.0, 0.01}));
  CHECK(r["series"]["taylor_D"].size() == 2);
  CHECK(r["series"]["area_ratio"].size() == 2);
  CHECK_FALSE(r["series"].contains("volume_ratio"));
  CHECK(r["runtime"] == json({{"wall_s", 1.5}, {"steps", 100}, {"step_ms", 15.0}}));
  CHECK(r["mesh"] == json({{"nodes", 866}, {"elements", 1728}, {"element_area_min_max_ratio", 0.6}}));
  CHECK(r["derived"] == json({{"G", 0.05}, {"Ca", 0.15}, {"h", 0.25}}));
  CHECK(r["work"]["fluid_solves"] == 100);
  // Every result weighs its error against its cost; without a reference it says so.
  CHECK(r["accuracy"]["reference"] == "none");
  CHECK(r["accuracy"]["wall_s"] == 1.5);
  CHECK_FALSE(r["accuracy"].contains("errors"));
  for (const char* absent : {"reference", "histograms", "profiles", "snapshots", "tank_treading", "error"}) {
    INFO(absent);
    CHECK_FALSE(r.contains(absent));
  }
}

TEST_CASE("requested extras appear in the documented shape", "[wire]") {
  sim::MemorySink sink;
  sink.samples = {sample(0.5, 0.1, 1)};
  sim::StrainHistogram h;
  h.bin_width = 0.005;
  h.centres = {-0.005, 0, 0.005};
  h.weights = {0.25, 0.5, 0.25};
  sink.histograms = {{0.5, h}};
  sim::Profile p;
  p.t = 0.5;
  p.loops = {{Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(-1, 0)}};
  sink.profiles = {p};

  sim::RunSummary s = plain_summary();
  s.linear_theory = sim::LinearTheoryReference{{0, 0.5}, {0, 0.1}, 0.002, 0.004};
  s.tank_treading = sim::TankTreading{18.7, 120};
  const json r = result_json("j", spec_with_series(), s, sink, {{0.5, "t_t0.5.vtk"}});

  CHECK(r["reference"]["linear_theory"]["t"] == json({0.0, 0.5}));
  CHECK(r["reference"]["linear_theory"]["taylor_D"] == json({0.0, 0.1}));
  CHECK(r["reference"]["error"]["taylor_D_final_rel"] == 0.002);
  CHECK(r["accuracy"]["reference"] == "linear_theory");
  CHECK(r["accuracy"]["errors"]["taylor_D_final_rel"] == 0.002);
  CHECK(r["accuracy"]["errors"]["taylor_D_max_rel"] == 0.004);
  CHECK(r["reference"]["error"]["taylor_D_max_rel"] == 0.004);
  REQUIRE(r["histograms"].size() == 1);
  CHECK(r["histograms"][0]["t"] == 0.5);
  CHECK(r["histograms"][0]["bin_width"] == 0.005);
  CHECK(r["histograms"][0]["weights"] == json({0.25, 0.5, 0.25}));
  REQUIRE(r["profiles"].size() == 1);
  CHECK(r["profiles"][0]["loops"][0][1] == json({0.0, 1.0}));
  CHECK(r["snapshots"] == json::parse(R"([{"t": 0.5, "file": "t_t0.5.vtk"}])"));
  CHECK(r["tank_treading"]["period"] == 18.7);
  CHECK(r["tank_treading"]["elements"] == 120);
}

TEST_CASE("a blown-up run reports where, and writes no non-finite number", "[wire]") {
  sim::MemorySink sink;
  sink.samples = {sample(0, 0, 1), sample(0.01, kNaN, 1), sample(0.02, 0.2, kInf), sample(0.03, 0.3, 1.1)};
  sim::Profile p;
  p.t = 0.01;
  p.loops = {{Eigen::Vector2d(1, 0), Eigen::Vector2d(kNaN, 1)}};
  sink.profiles = {p};
  sim::StrainHistogram h;
  h.bin_width = 0.005;
  h.centres = {0, 0.005};
  h.weights = {kNaN, 1};
  sink.histograms = {{0.01, h}};

  sim::RunSummary s = plain_summary();
  s.status = sim::RunSummary::Status::failed;
  s.error_code = "numerical_instability";
  s.error_message = "inverted element at step 3";
  s.instability = sim::InstabilityReport{3, 0.03, 17, "inverted element", 0.0012};
  s.linear_theory = sim::LinearTheoryReference{{0, 0.01}, {0, 0.002}, kNaN, kInf};
  s.tank_treading = sim::TankTreading{kNaN, 0};
  s.step_ms = kNaN;
  s.Ca = kInf;

  const json r = result_json("j", spec_with_series(), s, sink, {});
  CHECK(r["status"] == "failed");
  CHECK(r["error"]["code"] == "numerical_instability");
  CHECK(r["error"]["message"] == "inverted element at step 3");
  CHECK(r["error"]["step"] == 3);
  CHECK(r["error"]["t"] == 0.03);
  CHECK(r["error"]["worst_element"] == 17);
  CHECK(r["error"]["dt_stable_estimate"] == 0.0012);
  // Rows with a non-finite value are dropped whole, keeping the columns aligned.
  CHECK(r["series"]["t"] == json({0.0, 0.03}));
  CHECK(r["series"]["taylor_D"] == json({0.0, 0.3}));
  CHECK(r["series"]["area_ratio"] == json({1.0, 1.1}));
  INFO(r.dump(2));
  CHECK_FALSE(has_null_or_non_finite(r));
  CHECK(r.dump().find("null") == std::string::npos);
}

TEST_CASE("a cancelled run says so", "[wire]") {
  sim::RunSummary s = plain_summary();
  s.status = sim::RunSummary::Status::cancelled;
  s.error_code = "cancelled";
  s.error_message = "cancelled at step 40";
  const json r = result_json("j", json::object(), s, sim::MemorySink{}, {});
  CHECK(r["status"] == "cancelled");
  CHECK(r["error"]["code"] == "cancelled");
  CHECK_FALSE(r.contains("series"));
}

TEST_CASE("a normalised example spec round-trips into the result", "[wire]") {
  const json job = json::parse(R"({
    "capsule": {"shape": {"type": "sphere"}, "membrane": {"law": "neo_hookean", "G": 0.05}},
    "time": {"dt": 0.002, "end": 0.2}, "outputs": {"series": ["taylor"], "reference": "linear_theory"}})");
  const auto scene = ghostflow::spec::parse_job(job);
  const json spec = ghostflow::spec::normalised_spec(scene, job);
  const json r = result_json("j", spec, plain_summary(), sim::MemorySink{}, {});
  CHECK(r["spec"] == spec);
  // Asked for, but the run stopped before the first sample: the series is there, empty.
  CHECK(r["series"]["t"] == json::array());
}

TEST_CASE("spec errors become {error: first, errors: all}", "[wire]") {
  json job = json::parse(R"({"capsule": {"shape": {"type": "cube"}, "membrane": {"law": "neo_hookean"}},
                             "time": {"dt": 0.001, "end": 1}, "domain": {"grid": 7}})");
  try {
    ghostflow::spec::parse_job(job);
    FAIL("the spec should have been refused");
  } catch (const ghostflow::spec::SpecException& e) {
    const json j = spec_error_json(e);
    INFO(j.dump(2));
    REQUIRE(j["errors"].size() == e.errors().size());
    CHECK(j["errors"].size() >= 3);
    CHECK(j["error"] == j["errors"][0]);
    for (const auto& err : j["errors"]) {
      CHECK(err.contains("code"));
      CHECK(err.contains("message"));
      CHECK(err.contains("path"));
    }
  }
}

TEST_CASE("a job of several capsules gets a capsules array, capsule 0 stays at the top level", "[wire]") {
  json spec = spec_with_series();
  spec["capsules"] = json::array({json::object(), json::object()});
  sim::MemorySink sink;
  for (int i = 0; i < 3; ++i) {
    sim::Sample s = sample(0.1 * i, 0.01 * i, 1.0);
    s.values["taylor_D@1"] = 0.02 * i;
    s.values["area_ratio@1"] = 1.0 + 0.001 * i;
    sink.on_sample(s);
  }
  sim::StrainHistogram h;
  h.bin_width = 0.005;
  h.centres = {0};
  h.weights = {1};
  h.capsule = 1;
  sink.histograms = {{0.2, h}};
  sim::RunSummary r = plain_summary();
  r.final_t = 0.2;  // the histogram is the end's
  sim::MotionSummary steady;
  steady.regime = "steady";
  r.capsules = {{steady, std::nullopt}, {steady, std::nullopt}};
  r.motion = steady;
  const json out = result_json("7", spec, r, sink, {});
  // The top level is capsule 0's, under the plain names, as for one capsule.
  CHECK(out["series"]["taylor_D"].back() == 0.02);
  CHECK_FALSE(out["series"].contains("taylor_D@1"));
  CHECK_FALSE(out.contains("histograms"));  // the only histogram is capsule 1's
  REQUIRE(out["capsules"].size() == 2);
  const json& c1 = out["capsules"][1];
  CHECK(c1["index"] == 1);
  CHECK(c1["series"]["taylor_D"].back() == 0.04);
  CHECK(c1["final"]["area_change"].get<double>() == Approx(0.002));
  CHECK(c1["final"]["strain_fraction_within_0.75pct"] == 1.0);
  CHECK(c1["histograms"].size() == 1);
  CHECK(c1["motion"]["regime"] == "steady");
  CHECK(out["capsules"][0]["final"]["taylor_D"] == out["final"]["taylor_D"]);
  // One capsule: no array, exactly as before.
  const json single = result_json("8", spec_with_series(), plain_summary(), sim::MemorySink{}, {});
  CHECK_FALSE(single.contains("capsules"));
}

TEST_CASE("warnings reach the result with their codes, a clean run has none", "[wire]") {
  sim::RunSummary r = plain_summary();
  CHECK_FALSE(result_json("1", spec_with_series(), r, sim::MemorySink{}, {}).contains("warnings"));
  r.warnings.push_back({"under_resolved_membrane", "element edges grew to 0.2 a"});
  const json out = result_json("1", spec_with_series(), r, sim::MemorySink{}, {});
  REQUIRE(out["warnings"].size() == 1);
  CHECK(out["warnings"][0]["code"] == "under_resolved_membrane");
}

TEST_CASE("a round section's motion block has no inclination range and says why", "[wire]") {
  sim::RunSummary r = plain_summary();
  sim::MotionSummary round;
  round.regime = "undetermined";
  round.round_section = true;
  round.membrane_rotation_deg = -40;
  r.motion = round;
  const json out = result_json("9", spec_with_series(), r, sim::MemorySink{}, {});
  CHECK(out["motion"]["round_section"] == true);
  CHECK(out["motion"]["late_inclination_deg"].empty());
  CHECK(out["motion"]["membrane_rotation_deg"] == -40);
  r.motion->round_section = false;
  CHECK_FALSE(result_json("9", spec_with_series(), r, sim::MemorySink{}, {})["motion"].contains("round_section"));
}
