// report: a sweep's children compared on one quantity, as a table and optionally an SVG; or, with
// --regimes, how each child moved (its result's motion block), as a table and optionally a map.
#include "commands.hpp"
#include "file_io.hpp"

#include "error_plot.hpp"
#include "exit_codes.hpp"
#include "regime_map.hpp"
#include "sweep_table_view.hpp"

#include <iostream>

namespace ghostflow::cli {

namespace {

// The sweep and the results of its succeeded children (at most max_regime_children of them, one
// request each). A result that cannot be fetched (the job was deleted meanwhile) leaves its row
// without numbers instead of failing the report.
int report_regimes(const ApiClient& api, const CliOptions& o) {
  const nlohmann::json sweep = api.sweep(o.id);
  if (!sweep.is_object()) throw ConnectionError(api.server().text, "sweep " + o.id + " is not a JSON object");
  nlohmann::json results = nlohmann::json::object();
  for (const auto& id : regime_result_ids(sweep)) {
    try {
      results[id] = api.result(id);
    } catch (const ApiError& e) {
      std::cerr << "ghostflow: the result of job " << id << " could not be fetched: " << e.what() << '\n';
    }
  }
  std::cout << regime_text(sweep, results) << std::flush;
  if (!o.svg.empty()) {
    write_output(o.svg, regime_map_svg(sweep, results));
    std::cerr << "wrote " << o.svg << '\n';
  }
  return exit_code::ok;
}

}  // namespace

int cmd_report(const ApiClient& api, const CliOptions& o) {
  if (o.regimes) return report_regimes(api, o);
  const nlohmann::json table = api.sweep_table(o.id);
  if (!table.is_object()) throw ConnectionError(api.server().text, "the table of sweep " + o.id + " is not a JSON object");
  // A misspelt --quantity would give a column of dashes and "no run meets"; say what exists instead.
  const bool uses_quantity = !o.as_json || !o.output.empty();
  if (uses_quantity && !table_has_quantity(table, o.report.quantity)) {
    std::string known;
    for (const auto& q : table["quantities"]) known += (known.empty() ? "" : ", ") + (q.is_string() ? q.get<std::string>() : q.dump());
    std::cerr << "ghostflow: sweep " << o.id << " has no quantity '" << o.report.quantity << "'; it has " << known << '\n';
    return exit_code::usage;
  }
  if (o.as_json) std::cout << table.dump(2) << '\n';
  else std::cout << (o.markdown ? report_markdown(table, o.report) : report_text(table, o.report)) << std::flush;
  if (!o.output.empty()) {
    write_output(o.output, error_plot_svg(table, o.report));
    std::cerr << "wrote " << o.output << '\n';
  }
  return exit_code::ok;
}

}  // namespace ghostflow::cli
