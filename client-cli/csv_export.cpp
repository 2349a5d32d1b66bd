#include "csv_export.hpp"

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

// Full precision in the shortest form, as the daemon's series CSV: nlohmann writes the shortest
// text that reads back as the same double (0.1, not 0.10000000000000001). A CSV that loses digits
// is not the data any more.
std::string cell(const json& v) { return v.is_number() ? v.dump() : ""; }

const json& list_in(const json& answer, const char* key) {
  static const json empty = json::array();
  if (answer.is_array()) return answer;
  if (answer.is_object() && answer.contains(key) && answer[key].is_array()) return answer[key];
  return empty;
}

}  // namespace

std::string histograms_csv(const json& answer) {
  std::string out = "t,bin_width,centre,weight\n";
  for (const auto& h : list_in(answer, "histograms")) {
    if (!h.is_object() || !h.contains("centres") || !h.contains("weights")) continue;
    const json& c = h["centres"];
    const json& w = h["weights"];
    const std::string head = cell(h.value("t", json())) + "," + cell(h.value("bin_width", json())) + ",";
    for (std::size_t i = 0; i < c.size() && i < w.size(); ++i) out += head + cell(c[i]) + "," + cell(w[i]) + "\n";
  }
  return out;
}

std::string profiles_csv(const json& answer) {
  std::string out = "t,loop,point,x,y\n";
  for (const auto& p : list_in(answer, "profiles")) {
    if (!p.is_object() || !p.contains("loops") || !p["loops"].is_array()) continue;
    const std::string t = cell(p.value("t", json()));
    const json& loops = p["loops"];
    for (std::size_t l = 0; l < loops.size(); ++l)
      for (std::size_t i = 0; i < loops[l].size(); ++i) {
        const json& q = loops[l][i];
        if (!q.is_array() || q.size() < 2) continue;
        out += t + "," + std::to_string(l) + "," + std::to_string(i) + "," + cell(q[0]) + "," + cell(q[1]) + "\n";
      }
  }
  return out;
}

}  // namespace ghostflow::cli
