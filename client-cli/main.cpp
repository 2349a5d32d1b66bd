// ghostflow: the command-line client of ghostflowd. Parse, pick the command, report what failed.
#include "access_token.hpp"
#include "api_client.hpp"
#include "cli_app.hpp"
#include "commands.hpp"
#include "error_report.hpp"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>

using namespace ghostflow::cli;

int main(int argc, char** argv) {
  CliOptions o;
  if (const int code = parse_command_line(argc, argv, o); code != parsed_ok) return code;

  using Command = int (*)(const ApiClient&, const CliOptions&);
  static const std::map<std::string, Command> commands{
      {"submit", cmd_submit}, {"list", cmd_list},     {"status", cmd_status}, {"wait", cmd_wait},
      {"fetch", cmd_fetch},   {"cancel", cmd_cancel}, {"plot", cmd_plot},     {"sweeps", cmd_sweeps},
      {"sweep", cmd_sweep},   {"report", cmd_report}, {"plan", cmd_plan},     {"whoami", cmd_whoami},
  };
  try {
    const auto timeout = std::chrono::milliseconds(static_cast<long>(o.timeout_s * 1000));
    const ApiClient api(HttpClient(parse_server_url(o.server), timeout, access_token_from(std::getenv(token_variable))));
    return commands.at(o.command)(api, o);
  } catch (...) {
    return report_error(std::current_exception(), std::cerr);
  }
}
