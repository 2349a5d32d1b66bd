// The final block: last samples as changes, the period, the Table IV fraction of the last histogram.
#include "wire/final_values.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow;

namespace {

sim::Sample sample(double t, double D, double area) {
  sim::Sample s;
  s.t = t;
  s.values = {{"taylor_D", D}, {"area_ratio", area}};
  return s;
}

}  // namespace

TEST_CASE("final values are the last sample's, ratios turned into changes", "[final_values]") {
  sim::MemorySink sink;
  sink.samples = {sample(0.0, 0.0, 1.0), sample(0.5, 0.2, 1.004)};
  sim::RunSummary summary;
  summary.tank_treading = sim::TankTreading{18.5, 300};
  const auto f = wire::final_values(summary, sink);
  CHECK(f.t == 0.5);
  CHECK(f.values.at("taylor_D") == 0.2);
  CHECK(f.values.at("area_change") == Approx(0.004));
  CHECK(f.values.at("tank_treading_period") == 18.5);
  CHECK_FALSE(f.values.count("volume_change"));  // not asked for: not invented
}

TEST_CASE("a series value between samples is interpolated, outside them there is none", "[final_values]") {
  sim::MemorySink sink;
  sink.samples = {sample(0.6, 0.40, 1.0), sample(0.8, 0.50, 1.0)};
  CHECK(*wire::series_value_at(sink, "taylor_D", 0.7) == Approx(0.45));
  CHECK(*wire::series_value_at(sink, "taylor_D", 0.8) == Approx(0.50));
  CHECK_FALSE(wire::series_value_at(sink, "taylor_D", 0.9));
  CHECK_FALSE(wire::series_value_at(sink, "inclination_deg", 0.7));
}

TEST_CASE("the fraction within 0.75 % sums the bins inside the bound, when edges fall on it", "[final_values]") {
  sim::StrainHistogram h;
  h.bin_width = 0.005;  // bins [-0.0075, -0.0025), [-0.0025, 0.0025), [0.0025, 0.0075), [0.0075, 0.0125)
  h.centres = {-0.005, 0.0, 0.005, 0.01};
  h.weights = {0.1, 0.5, 0.3, 0.1};
  CHECK(*wire::strain_fraction_within(h, 0.0075) == Approx(0.9));
  h.bin_width = 0.004;  // edges at 0.006, 0.010: the bound cuts a bin, no honest answer
  CHECK_FALSE(wire::strain_fraction_within(h, 0.0075));
}

TEST_CASE("the Table IV fraction is a final value only from a histogram at the end", "[final_values]") {
  sim::StrainHistogram h;
  h.bin_width = 0.005;
  h.centres = {0.0};
  h.weights = {1.0};
  sim::MemorySink sink;
  sink.samples = {sample(0.0, 0.0, 1.0), sample(5.0, 0.2, 1.004)};
  sink.histograms = {{0.5, h}};  // outputs.histograms.times [0.5] in a run to 5
  sim::RunSummary summary;
  summary.final_t = 5.0;
  CHECK_FALSE(wire::final_values(summary, sink).values.count("strain_fraction_within_0.75pct"));
  sink.histograms.emplace_back(5.0, h);
  CHECK(wire::final_values(summary, sink).values.at("strain_fraction_within_0.75pct") == 1.0);
}
