// The accuracy block: the best reference, its errors, every comparison, and an honest "none".
#include "wire/accuracy_json.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow;
using json = nlohmann::json;

namespace {

sim::MemorySink sink_ending(double t, double D, double area) {
  sim::MemorySink sink;
  sim::Sample s;
  s.t = t;
  s.values = {{"taylor_D", D}, {"area_ratio", area}};
  sink.samples = {s};
  return sink;
}

const json* comparison(const json& a, const std::string& reference, const std::string& quantity) {
  for (const auto& c : a["comparisons"])
    if (c["reference"] == reference && c["quantity"] == quantity) return &c;
  return nullptr;
}

}  // namespace

TEST_CASE("against a published steady value: the relative error of the change, with its source", "[accuracy]") {
  sim::RunSummary s;
  s.final_t = 10;
  s.steps = 10000;
  s.wall_s = 12;
  s.paper = {{"area_change", 0.0013, -1, "Table III, beta 60, 64^3", 5.0}};
  const auto sink = sink_ending(10, 0.3, 1.0026);  // change 0.0026: twice the paper's 0.0013
  const json a = wire::accuracy_json(s, sink, wire::final_values(s, sink));
  CHECK(a["reference"] == "paper");
  CHECK(a["errors"]["area_change_rel"].get<double>() == Approx(1.0));
  const json* c = comparison(a, "paper", "area_change");
  REQUIRE(c);
  CHECK((*c)["ours"].get<double>() == Approx(0.0026));
  CHECK((*c)["difference"].get<double>() == Approx(0.0013));
  CHECK((*c)["source"] == "Table III, beta 60, 64^3");
  CHECK(a["wall_s"] == 12);
  CHECK(a["steps"] == 10000);
}

TEST_CASE("a run shorter than the paper's steady state is not compared with it, and says so", "[accuracy]") {
  sim::RunSummary s;
  s.final_t = 1;
  s.paper = {{"area_change", 0.0013, -1, "Table III", 5.0}};
  const auto sink = sink_ending(1, 0.3, 1.0026);
  const json a = wire::accuracy_json(s, sink, wire::final_values(s, sink));
  CHECK(a["reference"] == "none");
  CHECK_FALSE(a.contains("comparisons"));
  CHECK_THAT(a["note"].get<std::string>(), Catch::Contains("before the paper's steady state"));
}

TEST_CASE("a value at a time is read off the series at that time", "[accuracy]") {
  sim::RunSummary s;
  s.final_t = 1;
  s.paper = {{"taylor_D", 0.45, 0.7, "Fig 5", 0}};
  sim::MemorySink sink;
  for (const double t : {0.6, 0.8}) {
    sim::Sample x;
    x.t = t;
    x.values = {{"taylor_D", t == 0.6 ? 0.40 : 0.46}};
    sink.samples.push_back(x);
  }
  const json a = wire::accuracy_json(s, sink, wire::final_values(s, sink));
  const json* c = comparison(a, "paper", "taylor_D");
  REQUIRE(c);
  CHECK((*c)["t"] == 0.7);
  CHECK((*c)["ours"].get<double>() == Approx(0.43));
  CHECK(a["errors"]["taylor_D_rel"].get<double>() == Approx(0.02 / 0.45));
}

TEST_CASE("linear theory outranks the paper, the paper's own error stands beside ours", "[accuracy]") {
  sim::RunSummary s;
  s.final_t = 0.5;
  sim::LinearTheoryReference lt;
  lt.t = {0.5};
  lt.taylor_D = {0.1};
  lt.taylor_D_final_rel = 0.01;
  lt.taylor_D_max_rel = 0.02;
  s.linear_theory = lt;
  s.paper = {{"linear_theory_error", 0.030, -1, "Fig 2, G 0.0125, 32^3", 0}};
  const auto sink = sink_ending(0.5, 0.101, 1.0);
  const json a = wire::accuracy_json(s, sink, wire::final_values(s, sink));
  CHECK(a["reference"] == "linear_theory");
  CHECK(a["errors"]["taylor_D_final_rel"] == 0.01);
  const json* theory = comparison(a, "linear_theory", "taylor_D");
  REQUIRE(theory);
  CHECK((*theory)["rel_error"].get<double>() == Approx(0.01));
  const json* paper = comparison(a, "paper", "linear_theory_error");
  REQUIRE(paper);
  CHECK((*paper)["ours"] == 0.01);
  CHECK((*paper)["value"] == 0.030);
}

TEST_CASE("a zero reference value gets a difference but no relative error", "[accuracy]") {
  const json c = wire::comparison_json("paper", "volume_change", 4, -0.0003, 0.0, "Table II");
  CHECK(c["difference"] == -0.0003);
  CHECK_FALSE(c.contains("rel_error"));
}
