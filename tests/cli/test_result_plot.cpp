// client-cli/result_plot: a result JSON becomes a well-formed SVG with a D(t) panel (with the
// linear-theory reference when the result has one) and an inclination panel, axes, ticks, labels
// and a legend.
#include "result_plot.hpp"

#include "svg_check.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <regex>

using ghostflow::cli::result_plot_svg;
using json = nlohmann::json;

namespace {

json small_result(bool with_reference) {
  json r = {{"id", "7"},
            {"status", "succeeded"},
            {"spec", {{"name", "quick"},
                      {"capsule", {{"shape", {{"type", "sphere"}}}, {"membrane", {{"law", "neo_hookean"}, {"G", 0.05}}}}},
                      {"time", {{"dt", 0.002}, {"end", 0.2}}}}},
            {"series", {{"t", {0.0, 0.05, 0.1, 0.15, 0.2}},
                        {"taylor_D", {0.0, 0.004, 0.0075, 0.0101, 0.0122}},
                        {"inclination_deg", {45.0, 44.1, 43.0, 41.9, 40.9}}}}};
  if (with_reference)
    r["reference"] = {{"linear_theory", {{"t", {0.0, 0.1, 0.2}}, {"taylor_D", {0.0, 0.0078, 0.0125}}}},
                      {"error", {{"taylor_D_final_rel", 0.021}}}};
  return r;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

// Points of the polyline with class `cls` inside the panel with id `panel`.
int points_of(const std::string& svg, const std::string& panel, const std::string& cls) {
  const auto start = svg.find("id=\"panel-" + panel + "\"");
  if (start == std::string::npos) return -1;
  const std::regex line("<polyline points=\"([^\"]*)\" fill=\"none\" class=\"series " + cls + "\"");
  std::smatch m;
  const std::string rest = svg.substr(start);
  if (!std::regex_search(rest, m, line)) return -1;
  return count(m[1].str(), ",");
}


}  // namespace

TEST_CASE("a result plots as two panels with the linear-theory reference and a legend", "[cli][plot]") {
  const std::string svg = result_plot_svg(small_result(true));
  CHECK(ghostflow::test::svg_well_formed(svg));
  CHECK(count(svg, "class=\"panel\"") == 2);
  CHECK(points_of(svg, "taylor", "simulation") == 5);
  CHECK(points_of(svg, "taylor", "linear-theory") == 3);
  CHECK(points_of(svg, "inclination", "simulation") == 5);
  CHECK(count(svg, "class=\"legend\"") == 2);
  CHECK(count(svg, ">linear theory</text>") == 1);
  CHECK_THAT(svg, Catch::Contains("Taylor deformation D"));
  CHECK_THAT(svg, Catch::Contains("inclination"));
  CHECK_THAT(svg, Catch::Contains("shear strain"));
  CHECK_THAT(svg, Catch::Contains("quick - sphere, neo_hookean, G = 0.05"));
  CHECK(count(svg, "class=\"tick\"") >= 4 * 3);  // x and y ticks in both panels
  CHECK(count(svg, "stroke-dasharray") >= 1);    // the reference is dashed
}

TEST_CASE("without a reference there is no linear-theory curve or legend entry", "[cli][plot]") {
  const std::string svg = result_plot_svg(small_result(false));
  CHECK(ghostflow::test::svg_well_formed(svg));
  CHECK(points_of(svg, "taylor", "linear-theory") == -1);
  CHECK(count(svg, "linear theory") == 0);
}

TEST_CASE("a series the job did not record draws as an empty panel that says so", "[cli][plot]") {
  json r = small_result(false);
  r["series"].erase("inclination_deg");
  const std::string svg = result_plot_svg(r);
  CHECK(ghostflow::test::svg_well_formed(svg));
  CHECK(points_of(svg, "inclination", "simulation") == -1);
  CHECK_THAT(svg, Catch::Contains("add &quot;inclination&quot; to outputs.series"));
  CHECK(ghostflow::test::svg_well_formed(result_plot_svg(json::object())));  // nothing at all still draws
}

TEST_CASE("text from the job is escaped, a failed run is marked, and non-objects are refused", "[cli][plot]") {
  json r = small_result(true);
  r["spec"]["name"] = "<G & \"beta\">";
  r["status"] = "failed";
  const std::string svg = result_plot_svg(r);
  CHECK(ghostflow::test::svg_well_formed(svg));
  CHECK_THAT(svg, Catch::Contains("&lt;G &amp; &quot;beta&quot;&gt;"));
  CHECK_THAT(svg, Catch::Contains("(failed)"));
  CHECK_THROWS_AS(result_plot_svg(json::array()), std::invalid_argument);
}

TEST_CASE("points lie inside their panel's frame", "[cli][plot]") {
  const std::string svg = result_plot_svg(small_result(true));
  // The first panel's frame is the first rect after its group opens.
  const std::regex frame("id=\"panel-taylor\">\\n<rect x=\"([0-9.]+)\" y=\"([0-9.]+)\" width=\"([0-9.]+)\" height=\"([0-9.]+)\"");
  std::smatch f;
  REQUIRE(std::regex_search(svg, f, frame));
  const double x0 = std::stod(f[1]), y0 = std::stod(f[2]), x1 = x0 + std::stod(f[3]), y1 = y0 + std::stod(f[4]);
  const auto start = svg.find("class=\"series simulation\"");
  const auto open = svg.rfind("points=\"", start);
  std::string points = svg.substr(open + 8, svg.find('"', open + 8) - open - 8);
  std::istringstream in(points);
  std::string pair;
  int n = 0;
  while (in >> pair) {
    const double x = std::stod(pair.substr(0, pair.find(','))), y = std::stod(pair.substr(pair.find(',') + 1));
    CHECK(x >= x0 - 1e-6);
    CHECK(x <= x1 + 1e-6);
    CHECK(y >= y0 - 1e-6);
    CHECK(y <= y1 + 1e-6);
    ++n;
  }
  CHECK(n == 5);
}
