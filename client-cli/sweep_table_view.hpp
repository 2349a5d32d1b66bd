#pragma once
// `ghostflow report`: a sweep's table (GET /v1/sweeps/{id}/table) as what a person decides from:
// one row per child with its settings, cost, the chosen quantity and its relative error, then the
// Richardson estimate and observed orders when the daemon has them, and the cheapest run whose
// error meets a tolerance. Pure functions of the decoded JSON, so tests run them on fixtures.
#include "text_table.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ghostflow::cli {

struct ReportOptions {
  std::string quantity = "taylor_D";
  double tolerance = 0.01;  // on the relative error
};

// |accuracy.errors[quantity]| of a row, when it has one. The size is what a tolerance bounds;
// a sign (if the daemon ever sends one) says only on which side the run is.
std::optional<double> row_error(const nlohmann::json& row, const std::string& quantity);

struct CheapestRun {
  std::string id;
  std::string label;  // "grid 64, dt 0.0005"
  double wall_s = 0;
  double error = 0;
};

// The succeeded row with the least wall time among those whose error is at most the tolerance
// (the first in the table's order on a tie). A row without an error, or without a wall time to
// compare, is never chosen.
std::optional<CheapestRun> cheapest_within(const nlohmann::json& table, const ReportOptions& o);

// Whether `quantity` is one the table reports ("quantities"); an empty or missing list (no child
// has finished yet) rules nothing out.
bool table_has_quantity(const nlohmann::json& table, const std::string& quantity);

// ID, a column per swept path (headed by the dotted path, in the order of "axes"), STATUS,
// WALL (s), STEPS, the quantity, REL ERROR, REFERENCE.
TextTable report_table(const nlohmann::json& table, const ReportOptions& o);

// The lines under the table: failed children and why, the extrapolated value, the orders, the
// daemon's note, and "cheapest run within TOL: job ID (settings) at W s" or "no run meets TOL".
std::vector<std::string> report_remarks(const nlohmann::json& table, const ReportOptions& o);

// "sweep 3 refine": the sweep id and name, to head a report or a plot.
std::string sweep_title(const nlohmann::json& table);

// The whole report for the terminal: a heading, the aligned table, the remarks.
std::string report_text(const nlohmann::json& table, const ReportOptions& o);
// The same as GitHub Markdown: the table, then the remarks as a list.
std::string report_markdown(const nlohmann::json& table, const ReportOptions& o);

}  // namespace ghostflow::cli
