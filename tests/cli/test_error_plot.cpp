// client-cli/error_plot: a sweep's table as a log-log SVG of relative error against wall time:
// one marker per succeeded child with an error, labelled with its settings, a dashed tolerance
// line between the runs that meet it and those that do not, and no broken axis for an error of 0.
#include "error_plot.hpp"

#include "svg_check.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <regex>

using namespace ghostflow::cli;
using json = nlohmann::json;

namespace {

json fixture() {
  return json::parse(R"({"sweep_id": "3", "name": "refine",
    "axes": [{"path": "domain.grid", "values": [32, 64, 128]}, {"path": "time.dt", "values": [0.001, 0.0005]}],
    "quantities": ["taylor_D"],
    "rows": [
      {"id": "11", "status": "succeeded", "settings": {"domain.grid": 32, "time.dt": 0.001}, "wall_s": 12.3,
       "values": {"taylor_D": 0.37}, "accuracy": {"reference": "richardson", "errors": {"taylor_D": 0.031}}},
      {"id": "12", "status": "succeeded", "settings": {"domain.grid": 64, "time.dt": 0.0005}, "wall_s": 40.0,
       "values": {"taylor_D": 0.383}, "accuracy": {"reference": "richardson", "errors": {"taylor_D": 0.004}}},
      {"id": "13", "status": "succeeded", "settings": {"domain.grid": 128, "time.dt": 0.0005}, "wall_s": 310.0,
       "values": {"taylor_D": 0.3855}, "accuracy": {"reference": "richardson", "errors": {"taylor_D": 0.0009}}},
      {"id": "14", "status": "succeeded", "settings": {"domain.grid": 32, "time.dt": 0.0005}, "wall_s": 20.0,
       "values": {"taylor_D": 0.371}, "accuracy": {"reference": "none"}},
      {"id": "15", "status": "failed", "settings": {"domain.grid": 128, "time.dt": 0.001}, "wall_s": 3.0,
       "accuracy": {"reference": "richardson", "errors": {"taylor_D": 0.5}}},
      {"id": "16", "status": "running", "settings": {"domain.grid": 64, "time.dt": 0.001}}]})");
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

struct Marker {
  double x, y;
  std::string cls;
};

// The circles of the plot by job id.
std::map<std::string, Marker> markers(const std::string& svg) {
  std::map<std::string, Marker> out;
  const std::regex circle(R"re(<circle cx="([-0-9.]+)" cy="([-0-9.]+)" r="[0-9.]+" class="([^"]*)" id="job-([^"]+)")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle); it != std::sregex_iterator(); ++it)
    out[(*it)[4]] = {std::stod((*it)[1]), std::stod((*it)[2]), (*it)[3]};
  return out;
}

double tolerance_y(const std::string& svg) {
  std::smatch m;
  const std::regex line(R"re(<line x1="[-0-9.]+" y1="([-0-9.]+)" x2="[-0-9.]+" y2="([-0-9.]+)" class="tolerance")re");
  if (!std::regex_search(svg, m, line) || m[1] != m[2]) return -1;  // must be horizontal
  return std::stod(m[1]);
}

// The frame: the last rect with class "frame".
struct Box {
  double x0, y0, x1, y1;
};
Box frame_of(const std::string& svg) {
  std::smatch m;
  const std::regex frame(R"re(<rect x="([0-9.]+)" y="([0-9.]+)" width="([0-9.]+)" height="([0-9.]+)" class="frame")re");
  REQUIRE(std::regex_search(svg, m, frame));
  const double x = std::stod(m[1]), y = std::stod(m[2]);
  return {x, y, x + std::stod(m[3]), y + std::stod(m[4])};
}


}  // namespace

TEST_CASE("one marker per succeeded child with an error, labelled with its settings", "[cli][report][plot]") {
  const std::string svg = error_plot_svg(fixture(), {"taylor_D", 0.01});
  CHECK(ghostflow::test::svg_well_formed(svg));
  const auto m = markers(svg);
  CHECK(m.size() == 3);  // not 14 (no error), 15 (failed), 16 (running)
  CHECK(count(svg, "<circle") == 3);
  CHECK(m.count("11") == 1);
  CHECK(m.count("12") == 1);
  CHECK(m.count("13") == 1);
  CHECK_THAT(svg, Catch::Contains(">grid 32, dt 0.001</text>"));
  CHECK_THAT(svg, Catch::Contains(">grid 64, dt 0.0005</text>"));
  CHECK_THAT(svg, Catch::Contains(">grid 128, dt 0.0005</text>"));
  CHECK_THAT(svg, Catch::Contains("1 succeeded run has no error of taylor_D"));
  CHECK_THAT(svg, Catch::Contains("error against Richardson extrapolation"));
  CHECK_THAT(svg, Catch::Contains("wall time (s)"));
}

TEST_CASE("the axes are logarithmic: more time to the right, smaller errors lower", "[cli][report][plot]") {
  const std::string svg = error_plot_svg(fixture(), {"taylor_D", 0.01});
  const auto m = markers(svg);
  REQUIRE(m.size() == 3);
  const Marker a = m.at("11"), b = m.at("12"), c = m.at("13");
  CHECK(a.x < b.x);
  CHECK(b.x < c.x);
  CHECK(a.y < b.y);  // SVG y runs downwards
  CHECK(b.y < c.y);
  // Equal ratios, equal distances: 12.3 -> 40 -> 310 s are ratios of 3.25 and 7.75.
  CHECK((c.x - b.x) / (b.x - a.x) == Approx(std::log(310.0 / 40) / std::log(40 / 12.3)).epsilon(0.01));
  CHECK(count(svg, "class=\"tick\"") >= 6);
  CHECK_THAT(svg, Catch::Contains(">0.001</text>"));  // a decade label
  const Box f = frame_of(svg);
  for (const auto& [id, p] : m) {
    INFO("job " << id);
    CHECK(p.x > f.x0);
    CHECK(p.x < f.x1);
    CHECK(p.y > f.y0);
    CHECK(p.y < f.y1);
  }
}

TEST_CASE("the dashed tolerance line separates the runs that meet it from those that do not", "[cli][report][plot]") {
  const std::string svg = error_plot_svg(fixture(), {"taylor_D", 0.01});
  CHECK(count(svg, "class=\"tolerance\"") == 1);
  CHECK(std::regex_search(svg, std::regex("class=\"tolerance\"[^>]*stroke-dasharray")));
  CHECK_THAT(svg, Catch::Contains(">tolerance 0.01</text>"));
  const double ty = tolerance_y(svg);
  const auto m = markers(svg);
  CHECK(m.at("11").y < ty);  // 0.031: above the line
  CHECK(m.at("12").y > ty);  // 0.004: below
  CHECK_THAT(m.at("11").cls, Catch::Contains("above"));
  CHECK_THAT(m.at("12").cls, Catch::Contains("within"));
  // The cheapest run that meets it is marked.
  CHECK_THAT(m.at("12").cls, Catch::Contains("cheapest"));
  CHECK_THAT(m.at("13").cls, !Catch::Contains("cheapest"));

  // A tolerance far outside the errors still puts the line on the plot.
  const std::string loose = error_plot_svg(fixture(), {"taylor_D", 0.5});
  const Box f = frame_of(loose);
  CHECK(tolerance_y(loose) > f.y0);
  CHECK(tolerance_y(loose) < f.y1);
}

TEST_CASE("an error of 0 is drawn on the bottom edge, not lost or turned into NaN", "[cli][report][plot]") {
  json t = fixture();
  t["rows"][2]["accuracy"]["errors"]["taylor_D"] = 0.0;
  const std::string svg = error_plot_svg(t, {"taylor_D", 0.01});
  CHECK(ghostflow::test::svg_well_formed(svg));
  CHECK_THAT(svg, !Catch::Contains("nan"));
  CHECK_THAT(svg, !Catch::Contains("inf"));
  const auto m = markers(svg);
  REQUIRE(m.size() == 3);
  CHECK_THAT(m.at("13").cls, Catch::Contains("clamped"));
  CHECK(m.at("13").y == Approx(frame_of(svg).y1));
  CHECK(m.at("13").y > m.at("12").y);
  CHECK_THAT(svg, Catch::Contains("grid 128, dt 0.0005 (error 0)"));
}

TEST_CASE("a sweep with no errors to plot still draws axes, the tolerance and a message", "[cli][report][plot]") {
  json t = fixture();
  for (auto& row : t["rows"]) row.erase("accuracy");
  const std::string svg = error_plot_svg(t, {"taylor_D", 0.01});
  CHECK(ghostflow::test::svg_well_formed(svg));
  CHECK(markers(svg).empty());
  CHECK(count(svg, "class=\"tolerance\"") == 1);
  CHECK_THAT(svg, Catch::Contains("no succeeded run has an error of taylor_D"));
  CHECK_THAT(svg, Catch::Contains("4 succeeded runs have no error"));
  CHECK_THROWS_AS(error_plot_svg(json::array(), {"taylor_D", 0.01}), std::invalid_argument);
}

TEST_CASE("names from the sweep are escaped", "[cli][report][plot]") {
  json t = fixture();
  t["name"] = "<D & \"dt\">";
  const std::string svg = error_plot_svg(t, {"taylor_D", 0.01});
  CHECK(ghostflow::test::svg_well_formed(svg));
  CHECK_THAT(svg, Catch::Contains("&lt;D &amp; &quot;dt&quot;&gt;"));
}
