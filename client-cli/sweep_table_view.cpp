#include "sweep_table_view.hpp"

#include "job_view.hpp"
#include "sweep_settings.hpp"
#include "text_format.hpp"

#include <algorithm>
#include <cmath>

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

const json& member(const json& o, const char* key) {
  static const json none;
  return o.is_object() && o.contains(key) ? o[key] : none;
}

const json& rows_of(const json& table) {
  static const json none = json::array();
  const json& rows = member(table, "rows");
  return rows.is_array() ? rows : none;
}

std::optional<double> number(const json& o, const std::string& key) {
  if (!o.is_object()) return std::nullopt;
  const auto it = o.find(key);
  if (it == o.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

std::string string_of(const json& o, const char* key) {
  const json& v = member(o, key);
  return v.is_string() ? v.get<std::string>() : std::string();
}

std::string or_dash(const std::optional<double>& v, std::string (*format)(double)) { return v ? format(*v) : "-"; }

std::string value_text(double v) { return format_number(v, 5); }  // enough digits to see levels differ
std::string rel_error_text(double e) { return format_number(e, 3); }

std::string tolerance_text(double tol) { return format_number(tol, 3); }

// The smallest error of any succeeded row, to say how far "no run meets TOL" is from meeting it.
std::optional<std::pair<std::string, double>> best_error(const json& table, const std::string& quantity) {
  std::optional<std::pair<std::string, double>> best;
  for (const auto& row : rows_of(table)) {
    if (job_status(row) != "succeeded") continue;
    if (const auto e = row_error(row, quantity); e && (!best || *e < best->second)) best = {{job_id(row), *e}};
  }
  return best;
}

// The sweep's axis paths that `settings` has, in axis order.
std::vector<std::string> paths_in(const json& table, const json& settings) {
  std::vector<std::string> paths;
  for (const auto& p : axis_paths(member(table, "axes")))
    if (settings.is_object() && settings.contains(p)) paths.push_back(p);
  return paths;
}

// "Richardson extrapolation of taylor_D[ at G 0.05]: 0.386" and a line per axis with an order:
// the sweep's axis order first, then any axis the daemon adds that "axes" lacks.
void estimate_lines(std::vector<std::string>& lines, const json& table, const std::string& where,
                    const json& extrapolated, const json& orders, const std::string& quantity) {
  if (const auto x = number(extrapolated, quantity))
    lines.push_back("Richardson extrapolation of " + quantity + where + ": " + value_text(*x));
  if (!orders.is_object()) return;
  auto paths = axis_paths(member(table, "axes"));
  for (const auto& [path, by_quantity] : orders.items())
    if (std::find(paths.begin(), paths.end(), path) == paths.end()) paths.push_back(path);
  for (const auto& path : paths) {
    const json& q = member(member(orders, path.c_str()), quantity.c_str());
    if (!q.is_object()) continue;
    std::string line = "order of " + quantity + " in " + path + where + ":";
    if (const auto v = number(q, "observed")) line += " observed " + format_number(*v, 3);
    if (const auto v = number(q, "used")) line += (line.back() == ':' ? " used " : ", used ") + format_number(*v, 3);
    if (const auto v = number(q, "levels")) line += " (" + format_count(*v) + " levels)";
    lines.push_back(line);
  }
}

}  // namespace

std::optional<double> row_error(const json& row, const std::string& quantity) {
  const auto e = number(member(member(row, "accuracy"), "errors"), quantity);
  if (!e || !std::isfinite(*e)) return std::nullopt;
  return std::abs(*e);
}

std::optional<CheapestRun> cheapest_within(const json& table, const ReportOptions& o) {
  const auto paths = axis_paths(member(table, "axes"));
  std::optional<CheapestRun> best;
  for (const auto& row : rows_of(table)) {
    if (job_status(row) != "succeeded") continue;
    const auto error = row_error(row, o.quantity);
    const auto wall = number(row, "wall_s");
    if (!error || !wall || *error > o.tolerance) continue;
    if (!best || *wall < best->wall_s)
      best = CheapestRun{job_id(row), settings_label(member(row, "settings"), paths), *wall, *error};
  }
  return best;
}

bool table_has_quantity(const json& table, const std::string& quantity) {
  const json& q = member(table, "quantities");
  if (!q.is_array() || q.empty()) return true;
  for (const auto& name : q)
    if (name == quantity) return true;
  return false;
}

TextTable report_table(const json& table, const ReportOptions& o) {
  const auto paths = axis_paths(member(table, "axes"));
  TextTable t;
  t.header.push_back("ID");
  for (const auto& p : paths) t.header.push_back(p);
  t.header.insert(t.header.end(), {"STATUS", "WALL (s)", "STEPS", o.quantity, "REL ERROR", "REFERENCE"});
  t.right.assign(1 + paths.size() + 1, false);
  t.right.insert(t.right.end(), {true, true, true, true, false});

  for (const auto& row : rows_of(table)) {
    std::vector<std::string> cells{job_id(row)};
    for (const auto& p : paths) cells.push_back(setting_text(member(row, "settings"), p));
    cells.push_back(job_status(row));
    cells.push_back(or_dash(number(row, "wall_s"), format_seconds));
    cells.push_back(or_dash(number(row, "steps"), format_count));
    cells.push_back(or_dash(number(member(row, "values"), o.quantity), value_text));
    const auto error = row_error(row, o.quantity);
    cells.push_back(or_dash(error, rel_error_text));
    const std::string reference = string_of(member(row, "accuracy"), "reference");
    cells.push_back(error && !reference.empty() ? reference : "-");
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::vector<std::string> report_remarks(const json& table, const ReportOptions& o) {
  std::vector<std::string> lines;
  for (const auto& row : rows_of(table)) {
    const json& error = member(row, "error");
    if (!error.is_null()) lines.push_back("job " + job_id(row) + " " + job_status(row) + ": " + error_text(error));
  }

  // One estimate for the sweep; or, when it also varies something that is not a refinement (a
  // membrane law, a capillary number), one per group of children that agree on those settings.
  if (member(table, "extrapolated").is_object() || member(table, "orders").is_object()) {
    estimate_lines(lines, table, "", member(table, "extrapolated"), member(table, "orders"), o.quantity);
  } else if (const json& groups = member(table, "groups"); groups.is_array()) {
    for (const auto& g : groups)
      estimate_lines(lines, table, " at " + settings_label(member(g, "settings"), paths_in(table, member(g, "settings"))),
                     member(g, "extrapolated"), member(g, "orders"), o.quantity);
  }

  if (const auto note = string_of(table, "note"); !note.empty()) lines.push_back("note: " + note);

  const std::string tol = tolerance_text(o.tolerance);
  if (const auto c = cheapest_within(table, o)) {
    lines.push_back("cheapest run within " + tol + ": job " + c->id + (c->label.empty() ? "" : " (" + c->label + ")") +
                    " at " + format_seconds(c->wall_s) + " s");
  } else {
    std::string line = "no run meets " + tol;
    if (const auto best = best_error(table, o.quantity))
      line += " (the smallest error of " + o.quantity + " is " + rel_error_text(best->second) + ", job " + best->first + ")";
    else
      line += " (no succeeded run has an error of " + o.quantity + ")";
    lines.push_back(line);
  }
  return lines;
}

std::string sweep_title(const json& table) {
  std::string title = "sweep ";
  title.append(string_of(table, "sweep_id"));
  if (const auto name = string_of(table, "name"); !name.empty()) title.append(" ").append(name);
  return title;
}

std::string report_text(const json& table, const ReportOptions& o) {
  std::string out = sweep_title(table) + ": " + o.quantity + " (tolerance " + tolerance_text(o.tolerance) +
                    " on its relative error)\n";
  if (rows_of(table).empty()) return out + "no jobs\n";
  out += aligned_text(report_table(table, o)) + "\n";
  for (const auto& line : report_remarks(table, o)) out += line + "\n";
  return out;
}

std::string report_markdown(const json& table, const ReportOptions& o) {
  if (rows_of(table).empty()) return "no jobs\n";
  std::string out = markdown_text(report_table(table, o)) + "\n";
  for (const auto& line : report_remarks(table, o)) out += "- " + line + "\n";
  return out;
}

}  // namespace ghostflow::cli
