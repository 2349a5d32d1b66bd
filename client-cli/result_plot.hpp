#pragma once
// `ghostflow plot`: a result JSON drawn as two stacked panels sharing the time axis, the Taylor
// deformation D(gd*t) (with the linear-theory curve when the result carries one) and the
// inclination of the capsule in the shear plane. A pure function, so tests check the drawing
// without a daemon or a file.
#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::cli {

struct PlotOptions {
  double width = 760;
  double panel_height = 260;
};

// Throws std::invalid_argument when `result` is not a JSON object. A series the job did not
// record draws as an empty panel that says so.
std::string result_plot_svg(const nlohmann::json& result, const PlotOptions& options = {});

}  // namespace ghostflow::cli
