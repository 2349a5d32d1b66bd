// fetch and plot: the commands that take a job's data home.
#include "commands.hpp"
#include "file_io.hpp"

#include "csv_export.hpp"
#include "exit_codes.hpp"
#include "result_plot.hpp"
#include "snapshot_download.hpp"

#include <iostream>

namespace ghostflow::cli {

int cmd_fetch(const ApiClient& api, const CliOptions& o) {
  if (o.what == "snapshots") {
    const int n = download_snapshots(api, o.id, o.output);
    std::cerr << "wrote " << n << " files to " << o.output << (n ? "" : " (the job has no snapshots)") << '\n';
    return exit_code::ok;
  }
  if (o.what == "result") {
    write_output(o.output, api.result(o.id).dump(2) + "\n");
  } else if (o.what == "series" && o.format == "csv") {
    write_output(o.output, api.fetch(o.id, o.what, "csv", o.fields).body);  // the daemon's CSV, byte for byte
  } else {
    // The daemon serves histograms and profiles as JSON only: their CSV is made here.
    const Download d = api.fetch(o.id, o.what, "json", o.fields);
    const auto j = nlohmann::json::parse(d.body, nullptr, false);
    if (j.is_discarded()) throw ConnectionError(api.server().text, "the " + o.what + " of job " + o.id + " are not JSON");
    if (o.format == "json") write_output(o.output, j.dump(2) + "\n");
    else write_output(o.output, o.what == "histograms" ? histograms_csv(j) : profiles_csv(j));
  }
  if (!o.output.empty()) std::cerr << "wrote " << o.output << '\n';
  return exit_code::ok;
}

int cmd_plot(const ApiClient& api, const CliOptions& o) {
  nlohmann::json result;
  if (!o.input.empty()) {
    result = nlohmann::json::parse(read_input(o.input), nullptr, false);
    if (result.is_discarded()) throw LocalError("'" + o.input + "' is not JSON");
  } else {
    result = api.result(o.id);
  }
  write_output(o.output, result_plot_svg(result));
  std::cerr << "wrote " << o.output << '\n';
  return exit_code::ok;
}

}  // namespace ghostflow::cli
