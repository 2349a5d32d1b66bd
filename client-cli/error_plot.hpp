#pragma once
// `ghostflow report -o errors.svg`: what each child of a sweep bought for its cost, as a log-log
// scatter of the relative error of one quantity (y) against wall time (x), a marker per succeeded
// child that has an error, labelled with its settings, and a dashed line at the tolerance: the
// cheapest marker under the line is the run to use. A pure function of GET /v1/sweeps/{id}/table.
#include "sweep_table_view.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::cli {

struct ErrorPlotOptions {
  double width = 760;
  double height = 480;
};

// Throws std::invalid_argument when `table` is not a JSON object.
std::string error_plot_svg(const nlohmann::json& table, const ReportOptions& report, const ErrorPlotOptions& options = {});

}  // namespace ghostflow::cli
