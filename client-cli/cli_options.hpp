#pragma once
// Everything the command line can say, as plain data: filled by cli_app.cpp, read by the commands.
#include "api_client.hpp"
#include "server_url.hpp"
#include "sweep_table_view.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ghostflow::cli {

struct WaitOptions {
  double poll_s = 0.5;     // interval between status requests
  double max_wait_s = 0;   // 0: wait as long as the job runs
  bool quiet = false;      // no progress display, only the summary
};

struct CliOptions {
  std::string command;                 // the subcommand given: "submit", "list", ...
  std::string server = default_server_url;  // --server, else GHOSTFLOW_URL (CLI11 reads it)
  double timeout_s = 30;               // per HTTP exchange stage

  std::string id;                      // status, wait, fetch, cancel, plot; sweep, report: a sweep id
  std::string job_file;                // submit, plan: a path, or "-" for stdin
  std::string job_text;                // submit: the job itself, when a command made it (submit --tolerance)
  std::optional<double> plan_tolerance;  // plan, submit --tolerance: relative error to meet
  std::string plan_quantity = "taylor_D";  // plan, submit --tolerance: the final value it applies to
  bool submit_wait = false;
  bool dry_run = false;
  std::optional<int> priority;         // submit: higher runs sooner (the daemon's default: 0)
  WaitOptions wait;
  ListQuery list;                      // list, sweeps (the latter without status)
  bool as_json = false;                // list, status, sweeps, sweep, report: the daemon's JSON as is
  std::string what = "result";         // fetch: result | series | histograms | profiles | snapshots
  std::string format = "json";         // fetch: json | csv
  std::vector<std::string> fields;     // fetch series: columns to keep
  std::string output;                  // fetch, plot, report: file to write; "" is stdout (fetch)
  std::string input;                   // plot: a local result JSON instead of a job id
  bool cancel_sweep = false;           // sweep --cancel
  ReportOptions report;                // report: --quantity, --tolerance
  bool markdown = false;               // report: a GitHub Markdown table
  bool regimes = false;                // report --regimes: the children's motion regimes by Ca
  std::string svg;                     // report --regimes --svg: the regime map's SVG file
};

}  // namespace ghostflow::cli
