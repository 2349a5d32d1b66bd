// client-cli/sweep_settings: a child's settings in the sweep's own axis order, as cells and as
// short plot labels.
#include "sweep_settings.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::cli;
using json = nlohmann::json;

TEST_CASE("axis paths keep the sweep's order and settings print as written", "[cli][sweep]") {
  const json axes = json::parse(R"([{"path": "time.dt", "values": [0.001]}, {"path": "domain.grid", "values": [32]},
                                    {"values": [1]}])");
  CHECK(axis_paths(axes) == std::vector<std::string>{"time.dt", "domain.grid"});  // the entry without a path is skipped
  const json settings = json::parse(R"({"domain.grid": 64, "time.dt": 0.0005, "capsule.membrane.law": "skalak"})");
  CHECK(setting_text(settings, "time.dt") == "0.0005");
  CHECK(setting_text(settings, "domain.grid") == "64");
  CHECK(setting_text(settings, "capsule.membrane.law") == "skalak");  // no quotes
  CHECK(setting_text(settings, "capsule.mesh.n") == "-");
  CHECK(setting_text(json(), "time.dt") == "-");
}

TEST_CASE("plot labels use short names", "[cli][sweep]") {
  CHECK(short_path("domain.grid") == "grid");
  CHECK(short_path("capsule.mesh.n") == "mesh.n");  // "n" alone says nothing
  CHECK(short_path("grid") == "grid");
  const json settings = json::parse(R"({"domain.grid": 64, "time.dt": 0.0005})");
  CHECK(settings_label(settings, {"domain.grid", "time.dt"}) == "grid 64, dt 0.0005");
  CHECK(settings_label(settings, {"time.dt", "domain.grid"}) == "dt 0.0005, grid 64");
  CHECK(settings_label(settings, {}) == "");
}
