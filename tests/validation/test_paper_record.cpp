// The reproduction record's table, built from hand-made results whose rows are known.
#include "paper_record.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using ghostflow::validation::record_markdown;
using ghostflow::validation::record_rows;
using ghostflow::validation::RecordRow;
using json = nlohmann::json;

namespace {

json result_with_D(const std::vector<double>& t, const std::vector<double>& D, double wall_s) {
  return {{"status", "succeeded"},
          {"series", {{"t", t}, {"taylor_D", D}}},
          {"final", {{"t", t.back()}, {"taylor_D", D.back()}}},
          {"accuracy", {{"reference", "none"}, {"wall_s", wall_s}, {"steps", 1}, {"note", ""}}}};
}

const RecordRow* row(const std::vector<RecordRow>& rows, const std::string& entry) {
  const auto it = std::find_if(rows.begin(), rows.end(), [&](const RecordRow& r) { return r.entry == entry; });
  return it == rows.end() ? nullptr : &*it;
}

}  // namespace

TEST_CASE("a paper comparison becomes a row with the signed relative difference", "[paper_record]") {
  json r = result_with_D({0, 10}, {0.33, 0.30}, 95.0);
  r["accuracy"]["comparisons"] = json::array({{{"reference", "paper"}, {"quantity", "tank_treading_period"},
                                               {"ours", 20.57}, {"value", 18.7}, {"rel_error", 0.1},
                                               {"source", "Table V, beta 60, 64^3"}}});
  const auto rows = record_rows({{"fig7_oblate_es_beta60_64", r}});
  const RecordRow* p = row(rows, "Table V, beta 60, 64^3");
  REQUIRE(p);
  CHECK(p->paper == "18.7");
  CHECK(p->ours == "20.57");
  CHECK(p->difference == "+10 %");
  CHECK(p->wall_s == 95.0);
}

TEST_CASE("Table I's epsilon is computed from the two box sizes at the paper's times", "[paper_record]") {
  const std::vector<double> t = {0, 0.25, 0.5, 0.75, 1.0, 1.25};
  const auto rows = record_rows({{"table1_box4_G0.2", result_with_D(t, {0, 0.1, 0.2, 0.25, 0.3, 0.32}, 1)},
                                 {"table1_box8_G0.2", result_with_D(t, {0, 0.101, 0.202, 0.2525, 0.303, 0.3232}, 2)}});
  const RecordRow* first = row(rows, "Table I, gd*t 0.25");
  REQUIRE(first);
  CHECK(first->ours == "1");  // (0.101 - 0.1)/0.1 = 1 %
  CHECK(first->paper == "0.92");
  CHECK(first->wall_s == 3);
  CHECK(row(rows, "Table I, gd*t 1.25"));
}

TEST_CASE("a trend the paper states is checked, and a broken one is called so", "[paper_record]") {
  std::map<std::string, json> results;
  const std::vector<std::string> stems = {"fig7_oblate_es_beta10_64", "fig7_oblate_es_beta20_64",
                                          "fig7_oblate_es_beta40_64", "fig7_oblate_es_beta60_64",
                                          "fig7_oblate_es_beta80_64", "fig7_oblate_es_beta100_64"};
  const double D[] = {0.40, 0.38, 0.37, 0.36, 0.365, 0.35};  // beta 80 breaks the decrease
  for (std::size_t i = 0; i < stems.size(); ++i) results[stems[i]] = result_with_D({0, 10}, {1.0 / 3, D[i]}, 1);
  const auto rows = record_rows(results);
  const RecordRow* fig7 = row(rows, "Fig 7a, oblate ghost, beta 10 ... 100, 64^3");
  REQUIRE(fig7);
  CHECK_THAT(fig7->ours, Catch::StartsWith("not monotone"));
  CHECK_FALSE(row(rows, "Table V, beta 10 ... 100, 64^3"));  // no periods in these results: no row
}

TEST_CASE("the Markdown table has a header, a separator and one line per row", "[paper_record]") {
  const std::vector<RecordRow> rows = {{"Fig 6", "taylor_D", "0.3865", "0.38", "-1.7 %", 12.5, "x"},
                                       {"Fig 9", "outcome", "unstable", "succeeded", "", -1, "y"}};
  const std::string md = record_markdown(rows);
  CHECK(std::count(md.begin(), md.end(), '\n') == 4);
  CHECK_THAT(md, Catch::Contains("|---|"));
  CHECK_THAT(md, Catch::Contains("| Fig 6 | taylor_D | 0.3865 | 0.38 | -1.7 % | 12.5 s | x |"));
  CHECK_THAT(md, Catch::Contains("| Fig 9 | outcome | unstable | succeeded |  |  | y |"));
}

TEST_CASE("a ghost that tumbles gets a motion row, and its 'steady' values are not compared", "[paper_record]") {
  std::vector<double> t, theta, D;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(0.05 * i);
    const double a = std::remainder(45 - 20 * 0.05 * i, 180.0);  // clockwise, 20 deg per unit time
    theta.push_back(a <= -90 ? a + 180 : a);
    D.push_back(0.3);
  }
  json r = result_with_D(t, D, 100);
  r["series"]["inclination_deg"] = theta;
  r["accuracy"]["comparisons"] = json::array({{{"reference", "paper"}, {"quantity", "tank_treading_period"},
                                               {"t", 10.0}, {"ours", 24.3}, {"value", 18.7}, {"rel_error", 0.3},
                                               {"source", "Table V, beta 60, 64^3"}}});
  const auto rows = record_rows({{"fig7_oblate_es_beta60_64", r}});
  const RecordRow* motion = row(rows, "Fig 7d / Table V, oblate_es_beta60_64");
  REQUIRE(motion);
  CHECK_THAT(motion->ours, Catch::StartsWith("tumbling (1 flip by gd*t 10"));
  const RecordRow* period = row(rows, "Table V, beta 60, 64^3");
  REQUIRE(period);
  CHECK(period->difference == "n/a: tumbles");
}
