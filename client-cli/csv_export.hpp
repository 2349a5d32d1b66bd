#pragma once
// CSV of the parts the daemon serves as JSON only (histograms, profiles), one row per value in
// long format, so that a spreadsheet or pandas reads them without knowing the JSON nesting.
// Series CSV comes from the daemon itself (GET .../series?format=csv).
#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::cli {

// t,bin_width,centre,weight from {"histograms": [{t, bin_width, centres, weights}, ...]}
// (or the bare array).
std::string histograms_csv(const nlohmann::json& answer);

// t,loop,point,x,y from {"profiles": [{t, loops: [[[x, y], ...], ...]}, ...]} (or the bare array).
std::string profiles_csv(const nlohmann::json& answer);

}  // namespace ghostflow::cli
