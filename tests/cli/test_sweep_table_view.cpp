// client-cli/sweep_table_view: `ghostflow report` from a sweep's table JSON: settings columns in
// the sweep's axis order, the chosen quantity and its error, the cheapest run within the
// tolerance (never a run without an error, a failed one, or one over the tolerance), the
// Richardson estimate, orders and note, and the same table as GitHub Markdown.
#include "sweep_table_view.hpp"

#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

using namespace ghostflow::cli;
using json = nlohmann::json;

namespace {

// Axes deliberately not in alphabetical order: a JSON object would list domain.grid first.
json fixture() {
  return json::parse(R"({"sweep_id": "3", "name": "refine",
    "axes": [{"path": "time.dt", "values": [0.001, 0.0005]}, {"path": "domain.grid", "values": [32, 64]}],
    "refinement_axes": ["time.dt", "domain.grid"],
    "quantities": ["taylor_D", "inclination_deg", "area_change"],
    "rows": [
      {"id": "11", "status": "succeeded", "settings": {"domain.grid": 32, "time.dt": 0.001}, "wall_s": 12.3, "steps": 500,
       "values": {"taylor_D": 0.37, "inclination_deg": 21.0, "area_change": 0.0012},
       "accuracy": {"reference": "richardson", "errors": {"taylor_D": 0.031, "area_change": 0.2}}},
      {"id": "12", "status": "succeeded", "settings": {"domain.grid": 64, "time.dt": 0.001}, "wall_s": 40.0, "steps": 500,
       "values": {"taylor_D": 0.383, "area_change": 0.0009},
       "accuracy": {"reference": "richardson", "errors": {"taylor_D": 0.008, "area_change": 0.05}}},
      {"id": "13", "status": "succeeded", "settings": {"domain.grid": 32, "time.dt": 0.0005}, "wall_s": 25.0, "steps": 1000,
       "values": {"taylor_D": 0.3825},
       "accuracy": {"reference": "richardson", "errors": {"taylor_D": -0.009}}},
      {"id": "14", "status": "succeeded", "settings": {"domain.grid": 64, "time.dt": 0.0005}, "wall_s": 5.0, "steps": 1000,
       "values": {"area_change": 0.0001},
       "accuracy": {"reference": "richardson", "errors": {"area_change": 0.001}}},
      {"id": "15", "status": "failed", "settings": {"domain.grid": 128, "time.dt": 0.001}, "wall_s": 1.0,
       "error": {"code": "numerical_instability", "message": "inverted element"}},
      {"id": "16", "status": "running", "settings": {"domain.grid": 128, "time.dt": 0.0005}}],
    "extrapolated": {"taylor_D": 0.386},
    "orders": {"domain.grid": {"taylor_D": {"observed": 1.1, "used": 1.0, "levels": 3}}},
    "note": "errors against the Richardson extrapolation of the two finest grids"})");
}

ReportOptions with(double tolerance, std::string quantity = "taylor_D") { return {std::move(quantity), tolerance}; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

bool has_line(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

}  // namespace

TEST_CASE("the cheapest run is the least wall time among succeeded runs within the tolerance", "[cli][report]") {
  // 14 is cheapest of all but has no error of taylor_D; 15 is cheaper still but failed; 11 is over.
  const auto c = cheapest_within(fixture(), with(0.01));
  REQUIRE(c);
  CHECK(c->id == "13");
  CHECK(c->wall_s == 25.0);
  CHECK(c->error == Approx(0.009));        // the size of a signed error
  CHECK(c->label == "dt 0.0005, grid 32");  // settings in axis order

  CHECK(cheapest_within(fixture(), with(0.009))->id == "13");   // an error equal to the tolerance meets it
  CHECK(cheapest_within(fixture(), with(0.0085))->id == "12");  // 13 no longer meets it: the next cheapest that does
  CHECK(cheapest_within(fixture(), with(0.05))->id == "11");    // now 11 meets it, and costs least
  CHECK_FALSE(cheapest_within(fixture(), with(0.001)));
  CHECK(cheapest_within(fixture(), with(0.01, "area_change"))->id == "14");
}

TEST_CASE("a row without an error, a failed row or one without a wall time is never the cheapest", "[cli][report]") {
  json t = fixture();
  // The failed row is made to look perfect; the running one too, but for its status.
  t["rows"][4]["accuracy"] = {{"reference", "richardson"}, {"errors", {{"taylor_D", 0.0}}}};
  t["rows"][5]["wall_s"] = 0.1;
  t["rows"][5]["accuracy"] = {{"reference", "richardson"}, {"errors", {{"taylor_D", 0.0}}}};
  CHECK(cheapest_within(t, with(0.01))->id == "13");
  t["rows"][2].erase("wall_s");
  CHECK(cheapest_within(t, with(0.01))->id == "12");
  t["rows"][1]["accuracy"] = {{"reference", "none"}};  // reference "none": no errors at all
  CHECK_FALSE(cheapest_within(t, with(0.01)));
}

TEST_CASE("the report table has the settings columns in axis order and the chosen quantity", "[cli][report]") {
  const TextTable t = report_table(fixture(), with(0.01));
  CHECK(t.header == std::vector<std::string>{"ID", "time.dt", "domain.grid", "STATUS", "WALL (s)", "STEPS", "taylor_D",
                                             "REL ERROR", "REFERENCE"});
  REQUIRE(t.rows.size() == 6);
  CHECK(t.rows[2] == std::vector<std::string>{"13", "0.0005", "32", "succeeded", "25", "1000", "0.3825", "0.009", "richardson"});
  // Unfinished and failed rows have no values; a row without an error names no reference.
  CHECK(t.rows[3] == std::vector<std::string>{"14", "0.0005", "64", "succeeded", "5", "1000", "-", "-", "-"});
  CHECK(t.rows[4] == std::vector<std::string>{"15", "0.001", "128", "failed", "1", "-", "-", "-", "-"});
  CHECK(t.rows[5] == std::vector<std::string>{"16", "0.0005", "128", "running", "-", "-", "-", "-", "-"});

  const TextTable a = report_table(fixture(), with(0.01, "area_change"));
  CHECK(a.header[6] == "area_change");
  CHECK(a.rows[3][6] == "0.0001");
  CHECK(a.rows[3][7] == "0.001");
}

TEST_CASE("the text report ends with the estimate, orders, note, failures and the cheapest run", "[cli][report]") {
  const std::string text = report_text(fixture(), with(0.01));
  INFO(text);
  const auto lines = lines_of(text);
  REQUIRE(lines.size() >= 8);
  CHECK(lines[0] == "sweep 3 refine: taylor_D (tolerance 0.01 on its relative error)");
  CHECK_THAT(lines[1], Catch::StartsWith("ID  time.dt  domain.grid  STATUS"));
  CHECK(std::regex_search(lines[4], std::regex("^13 +0\\.0005 +32 +succeeded +25 +1000 +0\\.3825 +0\\.009 +richardson$")));
  CHECK(has_line(lines, "job 15 failed: numerical_instability: inverted element"));
  CHECK(has_line(lines, "Richardson extrapolation of taylor_D: 0.386"));
  CHECK(has_line(lines, "order of taylor_D in domain.grid: observed 1.1, used 1 (3 levels)"));
  CHECK(has_line(lines, "note: errors against the Richardson extrapolation of the two finest grids"));
  CHECK(lines.back() == "cheapest run within 0.01: job 13 (dt 0.0005, grid 32) at 25 s");

  const auto strict = lines_of(report_text(fixture(), with(0.001)));
  CHECK(strict.back() == "no run meets 0.001 (the smallest error of taylor_D is 0.008, job 12)");
}

TEST_CASE("without an estimate or orders those lines are left out, not printed empty", "[cli][report]") {
  json t = fixture();
  t["extrapolated"] = json::object();
  t.erase("orders");
  t.erase("note");
  const auto remarks = report_remarks(t, with(0.01));
  for (const auto& r : remarks) {
    CHECK_THAT(r, !Catch::Contains("extrapolation"));
    CHECK_THAT(r, !Catch::Contains("order of"));
    CHECK_THAT(r, !Catch::StartsWith("note:"));
  }
  CHECK(remarks.size() == 2);  // the failed job, the cheapest run
  const auto inclination = report_remarks(fixture(), with(0.01, "inclination_deg"));
  CHECK(inclination.back() == "no run meets 0.01 (no succeeded run has an error of inclination_deg)");
}

TEST_CASE("the Markdown report is a GitHub table: header, separator, one line per child", "[cli][report]") {
  const std::string md = report_markdown(fixture(), with(0.01));
  INFO(md);
  const auto lines = lines_of(md);
  REQUIRE(lines.size() > 8);
  CHECK(lines[0] == "| ID | time.dt | domain.grid | STATUS | WALL (s) | STEPS | taylor_D | REL ERROR | REFERENCE |");
  // Numbers right-aligned, words left.
  CHECK(lines[1] == "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | --- |");
  int table_lines = 0;
  for (const auto& l : lines) table_lines += !l.empty() && l.front() == '|';
  CHECK(table_lines == 2 + 6);
  CHECK(lines[4] == "| 13 | 0.0005 | 32 | succeeded | 25 | 1000 | 0.3825 | 0.009 | richardson |");
  CHECK(lines[8].empty());  // a blank line ends the table before the remarks
  CHECK(lines.back() == "- cheapest run within 0.01: job 13 (dt 0.0005, grid 32) at 25 s");
}

TEST_CASE("a quantity is checked against the ones the table has, unless it lists none yet", "[cli][report]") {
  CHECK(table_has_quantity(fixture(), "taylor_D"));
  CHECK_FALSE(table_has_quantity(fixture(), "taylor_d"));
  json t = fixture();
  t["quantities"] = json::array();  // nothing finished yet
  CHECK(table_has_quantity(t, "taylor_d"));
}

TEST_CASE("a sweep with no rows says so", "[cli][report]") {
  const json t = json::parse(R"({"sweep_id": "4", "axes": [], "rows": []})");
  CHECK(report_text(t, with(0.01)) == "sweep 4: taylor_D (tolerance 0.01 on its relative error)\nno jobs\n");
  CHECK(report_markdown(t, with(0.01)) == "no jobs\n");
}

TEST_CASE("a sweep that also varies a physical setting gets an estimate per group", "[cli][report]") {
  // Grid refinement at two membrane laws: no single extrapolation, one per law.
  const json t = json::parse(R"({"sweep_id": "5",
    "axes": [{"path": "capsule.membrane.law", "values": ["neo_hookean", "skalak"]}, {"path": "domain.grid", "values": [32, 64, 128]}],
    "refinement_axes": ["domain.grid"], "quantities": ["taylor_D"], "rows": [],
    "groups": [
      {"settings": {"capsule.membrane.law": "neo_hookean"}, "extrapolated": {"taylor_D": 0.386},
       "orders": {"domain.grid": {"taylor_D": {"observed": 0.9, "used": 0.9, "levels": 3}}}},
      {"settings": {"capsule.membrane.law": "skalak"}, "extrapolated": {"taylor_D": 0.351}, "orders": {}}]})");
  const auto lines = report_remarks(t, with(0.01));
  CHECK(has_line(lines, "Richardson extrapolation of taylor_D at law neo_hookean: 0.386"));
  CHECK(has_line(lines, "order of taylor_D in domain.grid at law neo_hookean: observed 0.9, used 0.9 (3 levels)"));
  CHECK(has_line(lines, "Richardson extrapolation of taylor_D at law skalak: 0.351"));
  CHECK(lines.size() == 4);  // and "no run meets"
}
