// The sweep table: Richardson along each refinement axis, combined additively, per group of the
// other swept values; no estimate where an axis lacks levels; each child's error against it.
#include "wire/sweep_table.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace ghostflow;
using json = nlohmann::json;

namespace {

// A finished child whose final D follows q = 0.4 + 2/N + 10 dt (+ 0.1 G).
wire::SweepChildOutcome child(int id, int N, double dt, double G = -1, const std::string& status = "succeeded") {
  json settings = {{"domain.grid", N}, {"time.dt", dt}};
  if (G > 0) settings["capsule.membrane.G"] = G;
  const double D = 0.4 + 2.0 / N + 10 * dt + (G > 0 ? 0.1 * G : 0.0);
  json result = {{"status", status},
                 {"final", {{"t", 1.0}, {"taylor_D", D}}},
                 {"accuracy", {{"reference", "none"}, {"wall_s", 1.0 * N}, {"steps", 1}, {"note", ""}}}};
  return {std::to_string(id), status, settings, result, {}};
}

json axes(bool with_G = false) {
  json a = json::array({{{"path", "domain.grid"}, {"values", {16, 32, 64}}}, {{"path", "time.dt"}, {"values", {0.002, 0.001}}}});
  if (with_G) a.push_back({{"path", "capsule.membrane.G"}, {"values", {0.01, 0.02}}});
  return a;
}

std::vector<wire::SweepChildOutcome> product() {
  std::vector<wire::SweepChildOutcome> c;
  int id = 1;
  for (const int N : {16, 32, 64})
    for (const double dt : {0.002, 0.001}) c.push_back(child(id++, N, dt));
  return c;
}

}  // namespace

TEST_CASE("grid and dt together: each axis extrapolated, the corrections added", "[sweep_table]") {
  const json t = wire::sweep_table_json("7", "study", axes(), product());
  INFO(t.dump(1));
  CHECK(t["refinement_axes"] == json::array({"domain.grid", "time.dt"}));
  REQUIRE(t.contains("extrapolated"));
  CHECK(t["extrapolated"]["taylor_D"].get<double>() == Approx(0.4).margin(1e-12));
  CHECK(t["orders"]["domain.grid"]["taylor_D"]["observed"].get<double>() == Approx(1.0).margin(1e-6));
  CHECK(t["orders"]["time.dt"]["taylor_D"]["used"] == 1.0);  // two levels: Euler's formal order
  // The finest child (64, 0.001) is off by 2/64 + 0.01; its relative error says so.
  const json& finest = t["rows"][5];
  CHECK(finest["settings"]["domain.grid"] == 64);
  CHECK(finest["accuracy"]["reference"] == "richardson");
  CHECK(finest["accuracy"]["errors"]["taylor_D"].get<double>() == Approx((2.0 / 64 + 0.01) / 0.4));
  CHECK(t["quantities"] == json::array({"taylor_D"}));
}

TEST_CASE("a failed child that leaves an axis with one level gives no estimate at all", "[sweep_table]") {
  auto c = product();
  c[4] = child(5, 64, 0.002, -1, "failed");  // the dt line at the finest grid now has one level
  c[4].result.erase("final");
  const json t = wire::sweep_table_json("7", "study", axes(), c);
  CHECK(t["extrapolated"].empty());
  CHECK(t["rows"][5]["accuracy"]["reference"] == "none");
  CHECK_FALSE(t["rows"][4].contains("values"));
}

TEST_CASE("other swept values form groups, each with its own extrapolation", "[sweep_table]") {
  std::vector<wire::SweepChildOutcome> c;
  int id = 1;
  for (const int N : {16, 32, 64})
    for (const double dt : {0.002, 0.001})
      for (const double G : {0.01, 0.02}) c.push_back(child(id++, N, dt, G));
  const json t = wire::sweep_table_json("8", "scan", axes(true), c);
  REQUIRE(t["groups"].size() == 2);
  CHECK_FALSE(t.contains("extrapolated"));  // one per group, not one for the sweep
  for (const auto& g : t["groups"])
    CHECK(g["extrapolated"]["taylor_D"].get<double>() == Approx(0.4 + 0.1 * g["settings"]["capsule.membrane.G"].get<double>()));
}

TEST_CASE("without a refinement axis each row keeps its own reference's errors", "[sweep_table]") {
  wire::SweepChildOutcome a = child(1, 32, 0.001);
  a.settings = {{"capsule.membrane.G", 0.01}};
  a.result["accuracy"] = {{"reference", "linear_theory"},
                          {"errors", {{"taylor_D_final_rel", 0.01}, {"taylor_D_max_rel", 0.03}}}};
  const json t = wire::sweep_table_json("9", "scan", json::array({{{"path", "capsule.membrane.G"}, {"values", {0.01}}}}), {a});
  CHECK(t["refinement_axes"].empty());
  CHECK(t["rows"][0]["accuracy"]["reference"] == "linear_theory");
  CHECK(t["rows"][0]["accuracy"]["errors"] == json{{"taylor_D", 0.01}});  // the max over time is not a final value
}

TEST_CASE("a child's result gains the Richardson comparison, linear theory stays its reference", "[sweep_table]") {
  const json t = wire::sweep_table_json("7", "study", axes(), product());
  json paper = product()[5].result;
  paper["accuracy"]["reference"] = "paper";
  wire::add_richardson(paper, t, "6");
  CHECK(paper["accuracy"]["reference"] == "richardson");
  CHECK(paper["accuracy"]["errors"]["taylor_D_rel"].get<double>() == Approx((2.0 / 64 + 0.01) / 0.4));
  REQUIRE(paper["accuracy"]["comparisons"].size() == 1);
  CHECK(paper["accuracy"]["comparisons"][0]["value"].get<double>() == Approx(0.4));

  json theory = product()[5].result;
  theory["accuracy"]["reference"] = "linear_theory";
  wire::add_richardson(theory, t, "6");
  CHECK(theory["accuracy"]["reference"] == "linear_theory");
  CHECK(theory["accuracy"]["comparisons"][0]["reference"] == "richardson");
}
