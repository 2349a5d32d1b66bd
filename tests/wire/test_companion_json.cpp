// The companion block of a result's accuracy: each final value's estimated error from the two
// runs' difference and the axis's order; it is the reference only where there is no other; the
// tolerance verdict names what judged it.
#include "wire/companion_json.hpp"

#include "sim/run/companion_run.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow;
using json = nlohmann::json;

namespace {

sim::RunSummary with_companion(double companion_D, double ratio, double order) {
  auto run = std::make_shared<sim::CompanionRun>();
  run->sibling.axis = sim::CompanionAxis::grid;
  run->sibling.ratio = ratio;
  run->sibling.order = order;
  run->sibling.scene.domain.grid = 16;
  run->summary.status = sim::RunSummary::Status::succeeded;
  run->summary.wall_s = 0.5;
  run->sink.samples.push_back({1.0, {{"taylor_D", companion_D}}});
  sim::RunSummary s;
  s.companion = run;
  return s;
}

wire::FinalValues finals(double D) {
  wire::FinalValues f;
  f.t = 1.0;
  f.values["taylor_D"] = D;
  return f;
}

}  // namespace

TEST_CASE("the companion estimate is the difference over r^p - 1, and the reference where there is none", "[wire]") {
  json accuracy = {{"reference", "none"}, {"steps", 10}, {"note", "none"}};
  wire::add_companion(accuracy, with_companion(0.33, 2, 1), finals(0.30));
  const json& e = accuracy.at("companion").at("estimates").at("taylor_D");
  CHECK(e.at("error").get<double>() == Approx(0.03));
  CHECK(e.at("rel_error").get<double>() == Approx(0.1));
  CHECK(accuracy.at("reference") == "companion");
  CHECK(accuracy.at("errors").at("taylor_D_rel").get<double>() == Approx(0.1));
  CHECK(accuracy.at("companion").at("wall_s") == 0.5);

  json second_order = {{"reference", "none"}, {"steps", 10}, {"note", ""}};
  wire::add_companion(second_order, with_companion(0.33, 2, 2), finals(0.30));
  CHECK(second_order.at("/companion/estimates/taylor_D/error"_json_pointer).get<double>() == Approx(0.01));
}

TEST_CASE("a real reference stays the reference and judges the tolerance, the companion otherwise", "[wire]") {
  json accuracy = {{"reference", "linear_theory"}, {"errors", {{"taylor_D_final_rel", 0.02}}}, {"steps", 10}, {"note", ""}};
  wire::add_companion(accuracy, with_companion(0.33, 2, 1), finals(0.30));
  CHECK(accuracy.at("reference") == "linear_theory");
  wire::add_tolerance_verdict(accuracy, {{"tolerance", 0.05}, {"quantity", "taylor_D"}});
  CHECK(accuracy.at("tolerance_reference") == "linear_theory");
  CHECK(accuracy.at("tolerance_met") == true);

  json by_companion = {{"reference", "none"}, {"steps", 10}, {"note", ""}};
  wire::add_companion(by_companion, with_companion(0.33, 2, 1), finals(0.30));
  wire::add_tolerance_verdict(by_companion, {{"tolerance", 0.05}, {"quantity", "taylor_D"}});
  CHECK(by_companion.at("tolerance_reference") == "companion");
  CHECK(by_companion.at("tolerance_met") == false);  // 10 % estimated
  json no_tolerance = by_companion;
  no_tolerance.erase("tolerance_met");
  wire::add_tolerance_verdict(no_tolerance, {{"quantity", "taylor_D"}});
  CHECK_FALSE(no_tolerance.contains("tolerance_met"));
}
