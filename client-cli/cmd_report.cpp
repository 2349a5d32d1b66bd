// report: a sweep's children compared on one quantity, as a table and optionally an SVG.
#include "commands.hpp"

#include "error_plot.hpp"
#include "exit_codes.hpp"
#include "sweep_table_view.hpp"

#include <iostream>

namespace ghostflow::cli {

int cmd_report(const ApiClient& api, const CliOptions& o) {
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
