// client-cli/csv_export: histograms and profiles in long-format CSV, one row per value, digits kept.
#include "csv_export.hpp"

#include <catch2/catch.hpp>

using ghostflow::cli::histograms_csv;
using ghostflow::cli::profiles_csv;
using json = nlohmann::json;

TEST_CASE("histograms become one row per bin", "[cli][csv]") {
  const json answer = json::parse(R"({"id": "1", "histograms": [
      {"t": 0.5, "bin_width": 0.005, "centres": [-0.0025, 0.0025], "weights": [0.25, 0.75]},
      {"t": 1, "bin_width": 0.005, "centres": [0.0025], "weights": [1]}]})");
  CHECK(histograms_csv(answer) ==
        "t,bin_width,centre,weight\n"
        "0.5,0.005,-0.0025,0.25\n"
        "0.5,0.005,0.0025,0.75\n"
        "1,0.005,0.0025,1\n");
  // The shortest text that reads back as the same double: every digit that matters stays.
  const json odd = {{"histograms", {{{"t", 0.1 + 0.2}, {"bin_width", 1e-3}, {"centres", {1.0 / 3}}, {"weights", {1}}}}}};
  CHECK(histograms_csv(odd) == "t,bin_width,centre,weight\n0.30000000000000004,0.001,0.3333333333333333,1\n");
  CHECK(histograms_csv(json::parse(R"({"histograms": []})")) == "t,bin_width,centre,weight\n");
}

TEST_CASE("profiles become one row per point, numbered by loop and point", "[cli][csv]") {
  const json answer = json::parse(R"({"profiles": [{"t": 0, "loops": [[[1.5, 2], [2.5, 2]], [[0, 0]]]}]})");
  CHECK(profiles_csv(answer) ==
        "t,loop,point,x,y\n"
        "0,0,0,1.5,2\n"
        "0,0,1,2.5,2\n"
        "0,1,0,0,0\n");
  CHECK(profiles_csv(json::array()) == "t,loop,point,x,y\n");
}
