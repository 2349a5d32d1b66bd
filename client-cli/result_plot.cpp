#include "result_plot.hpp"

#include "plot_axes.hpp"
#include "svg_writer.hpp"
#include "text_format.hpp"

#include <algorithm>
#include <stdexcept>

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;
using Points = std::vector<std::pair<double, double>>;

// Colours from the Okabe-Ito palette: told apart also by colour-blind readers and in grey print.
constexpr const char* simulation_colour = "#0072B2";
constexpr const char* theory_colour = "#D55E00";

struct Curve {
  std::string label;
  std::string css_class;
  std::string style;  // stroke attributes
  Points data;        // (gd*t, value) in data units
};

struct Panel {
  std::string id;
  std::string y_label;
  std::string missing;  // shown when no curve has data
  std::vector<Curve> curves;
};

// Pairs of (t[i], y[i]) where both are numbers; a column shorter than t ends the curve.
Points column(const json& block, const std::string& key) {
  Points out;
  if (!block.is_object() || !block.contains("t") || !block.contains(key)) return out;
  const json& t = block["t"];
  const json& y = block[key];
  if (!t.is_array() || !y.is_array()) return out;
  for (std::size_t i = 0; i < t.size() && i < y.size(); ++i)
    if (t[i].is_number() && y[i].is_number()) out.emplace_back(t[i].get<double>(), y[i].get<double>());
  return out;
}

// The string at `pointer`, or "" when it is absent or not a string: a plot never fails on a title.
std::string string_at(const json& j, const char* pointer) {
  const json::json_pointer p(pointer);
  return j.contains(p) && j.at(p).is_string() ? j.at(p).get<std::string>() : std::string();
}

std::string title_of(const json& result) {
  std::string title = string_at(result, "/spec/name");
  if (title.empty()) title = string_at(result, "/id");
  if (title.empty()) title = "result";
  if (const auto shape = string_at(result, "/spec/capsule/shape/type"); !shape.empty()) title += " - " + shape;
  if (const auto law = string_at(result, "/spec/capsule/membrane/law"); !law.empty()) title += ", " + law;
  const json::json_pointer G("/spec/capsule/membrane/G");
  if (result.contains(G) && result.at(G).is_number()) title += ", G = " + format_number(result.at(G).get<double>());
  const std::string status = string_at(result, "/status");
  if (!status.empty() && status != "succeeded") title += " (" + status + ")";
  return title;
}

void draw_panel(SvgWriter& svg, const Panel& panel, const Axis& x_axis, double left, double top, double width,
                double height, bool last) {
  double y_lo = 0, y_hi = 0;
  bool any = false;
  for (const auto& c : panel.curves)
    for (const auto& [t, v] : c.data) {
      y_lo = any ? std::min(y_lo, v) : v;
      y_hi = any ? std::max(y_hi, v) : v;
      any = true;
    }
  const Axis y_axis = any ? nice_axis(y_lo, y_hi, 5) : nice_axis(0, 1, 5);
  const Scale sx{x_axis.lo, x_axis.hi, left, left + width};
  const Scale sy{y_axis.lo, y_axis.hi, top + height, top};

  svg.open_group(" class=\"panel\" id=\"panel-" + panel.id + "\"");
  svg.rect(left, top, width, height, " fill=\"white\"");

  // Grid lines and ticks: light lines across, labels outside the frame.
  svg.open_group(" class=\"axis y\"");
  for (const double v : y_axis.ticks) {
    const double y = sy(v);
    svg.line(left, y, left + width, y, " stroke=\"#e5e5e5\"");
    svg.line(left - 5, y, left, y, " stroke=\"#444\"");
    svg.text(left - 8, y + 4, y_axis.label(v), " class=\"tick\" text-anchor=\"end\"");
  }
  const double yc = top + height / 2;
  svg.text(left - 58, yc, panel.y_label,
           " class=\"label\" text-anchor=\"middle\" transform=\"rotate(-90 " + format_number(left - 58, 6) + " " +
               format_number(yc, 6) + ")\"");
  svg.close_group();

  svg.open_group(" class=\"axis x\"");
  for (const double v : x_axis.ticks) {
    const double x = sx(v);
    svg.line(x, top, x, top + height, " stroke=\"#e5e5e5\"");
    svg.line(x, top + height, x, top + height + 5, " stroke=\"#444\"");
    svg.text(x, top + height + 18, x_axis.label(v), " class=\"tick\" text-anchor=\"middle\"");
  }
  if (last)
    svg.text(left + width / 2, top + height + 38, "shear strain \xce\xb3\xcc\x87t", " class=\"label\" text-anchor=\"middle\"");
  svg.close_group();

  // The frame goes on top of the grid lines, drawn when the panel is done.
  const auto frame = [&] { svg.rect(left, top, width, height, " class=\"frame\" fill=\"none\" stroke=\"#444\""); };
  if (!any) {
    svg.text(left + width / 2, yc, panel.missing, " class=\"missing\" text-anchor=\"middle\" fill=\"#888\"");
    frame();
    svg.close_group();
    return;
  }

  for (const auto& c : panel.curves) {
    if (c.data.empty()) continue;
    Points drawn;
    for (const auto& [t, v] : c.data) drawn.emplace_back(sx(t), sy(v));
    svg.polyline(drawn, " class=\"series " + c.css_class + "\"" + c.style);
  }

  // Legend in the top-left corner, where D(t) and the inclination curves start low or high but
  // leave room in all the paper's scenes.
  svg.open_group(" class=\"legend\"");
  const double lx = left + 12, ly = top + 12, row = 18;
  int drawn_rows = 0;
  for (const auto& c : panel.curves) drawn_rows += c.data.empty() ? 0 : 1;
  svg.rect(lx - 6, ly - 6, 150, row * drawn_rows + 4, " fill=\"white\" fill-opacity=\"0.85\" stroke=\"#bbb\"");
  int i = 0;
  for (const auto& c : panel.curves) {
    if (c.data.empty()) continue;
    const double y = ly + row * i++ + 6;
    svg.line(lx, y, lx + 26, y, c.style);
    svg.text(lx + 34, y + 4, c.label, "");
  }
  svg.close_group();
  frame();
  svg.close_group();
}

}  // namespace

std::string result_plot_svg(const json& result, const PlotOptions& options) {
  if (!result.is_object()) throw std::invalid_argument("a result must be a JSON object");

  const json& series = result.contains("series") ? result["series"] : json::object();
  const json reference = result.contains("/reference/linear_theory"_json_pointer)
                             ? result.at("/reference/linear_theory"_json_pointer)
                             : json::object();

  const std::string sim_style = std::string(" stroke=\"") + simulation_colour + "\" stroke-width=\"2\"";
  const std::string theory_style =
      std::string(" stroke=\"") + theory_colour + "\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"";

  Panel taylor{"taylor", "Taylor deformation D", "D not recorded: add \"taylor\" to outputs.series", {}};
  taylor.curves.push_back({"simulation", "simulation", sim_style, column(series, "taylor_D")});
  taylor.curves.push_back({"linear theory", "linear-theory", theory_style, column(reference, "taylor_D")});
  Panel inclination{"inclination", "inclination \xce\xb8 (deg)",
                    "inclination not recorded: add \"inclination\" to outputs.series", {}};
  inclination.curves.push_back({"simulation", "simulation", sim_style, column(series, "inclination_deg")});

  // One time axis for both panels: from 0 to the run's end, or to the last sample if longer.
  double t_end = 0;
  const json::json_pointer end_ptr("/spec/time/end");
  if (result.contains(end_ptr) && result.at(end_ptr).is_number()) t_end = result.at(end_ptr).get<double>();
  for (const Panel* p : {&taylor, &inclination})
    for (const auto& c : p->curves)
      for (const auto& [t, v] : c.data) t_end = std::max(t_end, t);
  const Axis x_axis = nice_axis(0, t_end > 0 ? t_end : 1, 6);

  const double left = 80, right = 24, top = 48, gap = 40, bottom = 56;
  const double plot_w = options.width - left - right, plot_h = options.panel_height;
  const double height = top + 2 * plot_h + gap + bottom;

  SvgWriter svg(options.width, height);
  svg.rect(0, 0, options.width, height, " fill=\"white\"");
  svg.text(left, 28, title_of(result), " class=\"title\" font-size=\"15\" font-weight=\"bold\"");
  draw_panel(svg, taylor, x_axis, left, top, plot_w, plot_h, false);
  draw_panel(svg, inclination, x_axis, left, top + plot_h + gap, plot_w, plot_h, true);
  return svg.finish();
}

}  // namespace ghostflow::cli
