#include "regime_map.hpp"

#include "job_view.hpp"
#include "sim/diagnostics/orientation_tracker.hpp"
#include "plot_axes.hpp"
#include "svg_writer.hpp"
#include "text_format.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

const json& children_of(const json& sweep) {
  static const json none = json::array();
  return sweep.is_object() && sweep.contains("jobs") && sweep["jobs"].is_array() ? sweep["jobs"] : none;
}

// The finite number at JSON pointer `pointer` of `j`, if there is one.
std::optional<double> number_at(const json& j, const char* pointer) {
  const json::json_pointer p(pointer);
  if (!j.is_object() || !j.contains(p) || !j.at(p).is_number()) return std::nullopt;
  const double v = j.at(p).get<double>();
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::string cell(const std::optional<double>& v, int significant = 4) { return v ? format_number(*v, significant) : "-"; }

// Okabe-Ito colours, as in the other plots: one per regime, light grey for no motion block.
const char* regime_colour(const std::string& regime) {
  if (regime == "steady") return "#009E73";
  if (regime == "settling") return "#56B4E9";
  if (regime == "swinging") return "#E69F00";
  if (regime == "tumbling") return "#D55E00";
  if (regime == "undetermined") return "#999999";
  if (regime.empty()) return "#e5e5e5";
  return "#CC79A7";
}

constexpr const char* flip_colour = "#0072B2";
constexpr const char* membrane_colour = "#000000";

// A CSS class from a regime name the daemon sent: letters and '_' only, else "other".
std::string regime_class(const std::string& regime) {
  if (regime.empty()) return "none";
  for (const char c : regime)
    if (!(std::islower(static_cast<unsigned char>(c)) || c == '_')) return "other";
  return regime;
}

std::string regime_label(const RegimeRow& r) { return r.has_motion ? r.regime : "no motion"; }

std::string heading(const json& sweep) {
  std::string out = "sweep " + job_id(sweep);
  if (const auto name = job_name(sweep); !name.empty()) out += " " + name;
  return out + ": motion regimes";
}

}  // namespace

std::vector<std::string> regime_result_ids(const json& sweep, std::size_t limit) {
  std::vector<std::string> ids;
  for (const auto& child : children_of(sweep)) {
    if (ids.size() >= limit) break;
    if (job_status(child) == "succeeded" && !job_id(child).empty()) ids.push_back(job_id(child));
  }
  return ids;
}

std::vector<RegimeRow> regime_rows(const json& sweep, const json& results) {
  std::vector<RegimeRow> rows;
  for (const auto& child : children_of(sweep)) {
    RegimeRow r;
    r.id = job_id(child);
    r.status = job_status(child);
    if (child.is_object() && child.contains("error") && !child["error"].is_null()) r.error = error_text(child["error"]);
    const json& settings = child.is_object() && child.contains("settings") ? child["settings"] : json();
    if (settings.is_object() && settings.contains("capsule.membrane.G") && settings["capsule.membrane.G"].is_number())
      r.G = settings["capsule.membrane.G"].get<double>();

    const bool found = results.is_object() && results.contains(r.id) && results[r.id].is_object();
    if (found) {
      const json& result = results[r.id];
      r.has_result = true;
      if (const auto g = number_at(result, "/derived/G")) r.G = g;
      r.Ca = number_at(result, "/derived/Ca");
      r.tank_treading_period = number_at(result, "/tank_treading/period");
      if (result.contains("motion") && result["motion"].is_object()) {
        const json& m = result["motion"];
        r.has_motion = true;
        r.regime = m.value("regime", std::string("?"));
        r.flips = number_at(m, "/flips");
        r.flip_period = number_at(m, "/flip_period");
        r.membrane_period = number_at(m, "/membrane_period");
        r.volume_change = number_at(m, "/volume_change");
        r.grid = number_at(m, "/grid");
        const auto lo = number_at(m, "/late_inclination_deg/0"), hi = number_at(m, "/late_inclination_deg/1");
        if (lo && hi) r.late_inclination_deg = {{*lo, *hi}};
      }
    }
    rows.push_back(std::move(r));
  }
  std::stable_sort(rows.begin(), rows.end(), [](const RegimeRow& a, const RegimeRow& b) {
    if (a.Ca && b.Ca) return *a.Ca < *b.Ca;
    return a.Ca.has_value() && !b.Ca.has_value();
  });
  return rows;
}

TextTable regime_table(const std::vector<RegimeRow>& rows) {
  TextTable t;
  t.header = {"ID",          "G",                "Ca",   "REGIME",        "FLIPS", "FLIP PERIOD", "MEMBRANE PERIOD",
              "EQS 35-37 PERIOD", "LATE INCLINATION (deg)", "VOLUME CHANGE", "GRID", "STATUS"};
  t.right = {false, true, true, false, true, true, true, true, true, true, true, false};
  for (const auto& r : rows) {
    std::vector<std::string> cells{r.id, cell(r.G), cell(r.Ca)};
    if (!r.has_result) {
      // Nothing measured: its status says why (failed, cancelled, queued, running).
      cells.insert(cells.end(), {"-", "-", "-", "-", "-", "-", "-", "-"});
    } else {
      cells.push_back(r.has_motion ? r.regime : "no motion");
      cells.push_back(r.flips ? format_count(*r.flips) : "-");
      cells.push_back(cell(r.flip_period));
      cells.push_back(cell(r.membrane_period));
      cells.push_back(cell(r.tank_treading_period));
      cells.push_back(r.late_inclination_deg ? format_number(r.late_inclination_deg->first, 3) + ".." +
                                                   format_number(r.late_inclination_deg->second, 3)
                                             : "-");
      cells.push_back(cell(r.volume_change, 3));
      cells.push_back(r.grid ? format_count(*r.grid) : "-");
    }
    cells.push_back(r.status.empty() ? "?" : r.status);
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::string regime_text(const json& sweep, const json& results) {
  std::string out = heading(sweep) + "\n";
  const auto rows = regime_rows(sweep, results);
  if (rows.empty()) return out + "no jobs\n";
  out += aligned_text(regime_table(rows));
  std::string remarks;
  for (const auto& r : rows) {
    if (!r.error.empty()) remarks += "job " + r.id + " " + r.status + ": " + r.error + "\n";
    else if (r.status == "succeeded" && !r.has_result) remarks += "job " + r.id + ": its result could not be fetched\n";
    else if (r.has_result && !r.has_motion) remarks += "job " + r.id + ": its result has no motion block\n";
  }
  return remarks.empty() ? out : out + "\n" + remarks;
}

namespace {

// The regime band over the plot: each child owns the stretch of Ca nearer to it than to its
// neighbours (midpoints in log Ca), coloured by its regime and named where it has the room.
void draw_regime_band(SvgWriter& svg, const PlotFrame& f, const std::vector<RegimeRow>& placed,
                      const std::function<double(double)>& x_of) {
  svg.open_group(" class=\"regimes\"");
  const double band_y = f.top - 26, band_h = 18;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const double x = x_of(*placed[i].Ca);
    const double x0 = i == 0 ? f.left : (x_of(*placed[i - 1].Ca) + x) / 2;
    const double x1 = i + 1 == placed.size() ? f.left + f.width : (x + x_of(*placed[i + 1].Ca)) / 2;
    const std::string label = regime_label(placed[i]);
    svg.rect(x0, band_y, std::max(0.0, x1 - x0), band_h,
             " class=\"regime " + regime_class(placed[i].regime) + "\" id=\"regime-" + xml_escape(placed[i].id) +
                 "\" fill=\"" + regime_colour(placed[i].regime) + "\" stroke=\"white\"");
    if (x1 - x0 > 6.5 * static_cast<double>(label.size()) + 6)
      svg.text((x0 + x1) / 2, band_y + 13, label, " class=\"regime-label\" font-size=\"11\" text-anchor=\"middle\"");
  }
  svg.close_group();
}

// The flip and membrane periods of each child, at its Ca.
void draw_periods(SvgWriter& svg, const std::vector<RegimeRow>& placed, const std::function<double(double)>& x_of,
                  const std::function<double(double)>& y_of) {
  svg.open_group(" class=\"periods\"");
  for (const auto& r : placed) {
    const double x = x_of(*r.Ca);
    if (r.flip_period && *r.flip_period > 0)
      svg.circle(x, y_of(*r.flip_period), 5,
                 " class=\"marker flip-period\" id=\"flip-" + xml_escape(r.id) + "\" fill=\"" + flip_colour + "\"");
    if (r.membrane_period && *r.membrane_period > 0)
      svg.rect(x - 4.5, y_of(*r.membrane_period) - 4.5, 9, 9,
               " class=\"marker membrane-period\" id=\"membrane-" + xml_escape(r.id) + "\" fill=\"none\" stroke=\"" +
                   membrane_colour + "\" stroke-width=\"1.5\"");
  }
  svg.close_group();
}

// Legend, top right: the two markers, then the regimes on the band in their order of motion.
void draw_legend(SvgWriter& svg, const PlotFrame& f, const std::vector<RegimeRow>& placed) {
  std::vector<std::string> regimes;
  const auto add = [&regimes](const std::string& name) {
    if (std::find(regimes.begin(), regimes.end(), name) == regimes.end()) regimes.push_back(name);
  };
  for (const auto& known : sim::motion_regimes())  // from the calmest motion to the least known
    for (const auto& r : placed)
      if (r.has_motion && r.regime == known.name) add(known.name);
  for (const auto& r : placed) add(regime_label(r));  // what the daemon may add, and "no motion"

  svg.open_group(" class=\"legend\"");
  const double row = 18, lw = 150, lx = f.left + f.width - lw - 8, ly = f.top + 8;
  svg.rect(lx, ly, lw, row * static_cast<double>(2 + regimes.size()) + 8,
           " fill=\"white\" fill-opacity=\"0.85\" stroke=\"#bbb\"");
  double y = ly + 4 + row / 2;
  svg.circle(lx + 14, y, 5, std::string(" fill=\"") + flip_colour + "\"");
  svg.text(lx + 28, y + 4, "flip period", "");
  y += row;
  svg.rect(lx + 9.5, y - 4.5, 9, 9, std::string(" fill=\"none\" stroke=\"") + membrane_colour + "\" stroke-width=\"1.5\"");
  svg.text(lx + 28, y + 4, "membrane period", "");
  for (const auto& name : regimes) {
    y += row;
    svg.rect(lx + 6, y - 6, 16, 12, std::string(" fill=\"") + regime_colour(name == "no motion" ? "" : name) + "\"");
    svg.text(lx + 28, y + 4, name, " class=\"legend-regime\"");
  }
  svg.close_group();
}

}  // namespace

std::string regime_map_svg(const json& sweep, const json& results, const RegimeMapOptions& options) {
  if (!sweep.is_object()) throw std::invalid_argument("a sweep must be a JSON object");
  const auto all = regime_rows(sweep, results);
  std::vector<RegimeRow> placed;  // those with a positive Ca, in Ca order
  for (const auto& r : all)
    if (r.Ca && *r.Ca > 0) placed.push_back(r);

  double p_lo = 0, p_hi = 0;
  for (const auto& r : placed)
    for (const auto& p : {r.flip_period, r.membrane_period})
      if (p && *p > 0) p_lo = p_lo == 0 ? *p : std::min(p_lo, *p), p_hi = std::max(p_hi, *p);
  const bool any_period = p_hi > 0;
  const Axis y_axis = any_period ? log_axis(p_lo / 1.2, p_hi * 1.2) : log_axis(1, 10);
  const Axis x_axis = placed.empty() ? log_axis(1, 10) : log_axis(*placed.front().Ca / 1.2, *placed.back().Ca * 1.2);

  const PlotFrame f{80, 76, options.width - 80 - 24, options.height - 76 - 64};
  const auto x_of = [&](double ca) { return axis_position(x_axis, ca, f.left, f.left + f.width); };
  const auto y_of = [&](double p) { return axis_position(y_axis, p, f.top + f.height, f.top); };

  SvgWriter svg(options.width, options.height);
  svg.rect(0, 0, options.width, options.height, " fill=\"white\"");
  svg.text(f.left, 24, heading(sweep), " class=\"title\" font-size=\"15\" font-weight=\"bold\"");
  svg.rect(f.left, f.top, f.width, f.height, " fill=\"white\"");
  draw_axes(svg, f, x_axis, y_axis, "capillary number Ca", "period (\xce\xb3\xcc\x87t)");

  draw_regime_band(svg, f, placed, x_of);
  draw_periods(svg, placed, x_of, y_of);
  if (!any_period)
    svg.text(f.left + f.width / 2, f.top + f.height / 2, "no child measured a flip or membrane period",
             " class=\"missing\" text-anchor=\"middle\" fill=\"#888\"");

  draw_legend(svg, f, placed);

  if (const auto n = all.size() - placed.size(); n > 0) {
    std::string note = std::to_string(n);
    note.append(n == 1 ? " child has" : " children have").append(" no Ca (not succeeded, or no result) and ");
    note.append(n == 1 ? "is" : "are").append(" not drawn");
    svg.text(f.left, options.height - 10, note, " class=\"footnote\" font-size=\"11\" fill=\"#555\"");
  }
  svg.rect(f.left, f.top, f.width, f.height, " class=\"frame\" fill=\"none\" stroke=\"#444\"");
  return svg.finish();
}

}  // namespace ghostflow::cli
