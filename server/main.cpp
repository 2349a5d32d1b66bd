// ghostflowd: the ghostflow daemon (`serve`, the HTTP job service) and its one-shot runner (`run`).
#include "fields_command.hpp"
#include "job_process_command.hpp"
#include "log_text.hpp"
#include "run_command.hpp"
#include "schema_command.hpp"
#include "serve_command.hpp"
#include "token_command.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <iostream>
#include <string_view>
#include <thread>

namespace {

// `ghostflowd serve ...`: argv[0] is "serve".
int serve_main(int argc, char** argv) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  ghostflow::server::ServeOptions options;
  CLI::App serve{"ghostflowd serve - the ghostflow HTTP job service (API under /v1, JSON everywhere)", "ghostflowd serve"};
  ghostflow::server::add_serve_options(serve, options, cores);
  CLI11_PARSE(serve, argc, argv);
  if (options.print_config) {
    std::cout << serve.config_to_str(true, true);
    return 0;
  }
  ghostflow::server::resolve_thread_defaults(options, cores);
  ghostflow::server::resolve_memory_defaults(options.limits);
  return ghostflow::server::serve_command(options);
}

struct TokenCommands {
  CLI::App* create = nullptr;
  CLI::App* list = nullptr;
  CLI::App* revoke = nullptr;
};

// `ghostflowd token create|list|revoke`, parsed into `o`.
TokenCommands add_token_commands(CLI::App& app, ghostflow::server::TokenOptions& o) {
  CLI::App* token = app.add_subcommand(
      "token", "Create, list or revoke the bearer tokens of a data directory (works while the daemon runs)");
  token->require_subcommand(1);
  token->footer(
      "Once a token exists, every API request (GET /v1/health excepted) needs 'Authorization: Bearer TOKEN'\n"
      "(the ghostflow CLI sends GHOSTFLOW_TOKEN); a daemon listening beyond loopback always needs one.\n"
      "Each job and sweep belongs to the user whose token submitted it; other users get 404 for it, admins see all.");
  TokenCommands c;
  c.create = token->add_subcommand("create", "Make a token for a user and print it on stdout, once");
  c.create->add_option("--data", o.data_dir, "the daemon's data directory")->capture_default_str();
  c.create->add_option("--user", o.user, "who the token stands for (letters, digits, . _ -)")->required();
  c.create->add_flag("--admin", o.admin, "may see, cancel and delete every user's jobs; no per-user quota");
  c.list = token->add_subcommand("list", "List the tokens (id, user, admin, created, last used, revoked)");
  c.list->add_option("--data", o.data_dir, "the daemon's data directory")->capture_default_str();
  c.revoke = token->add_subcommand("revoke", "Revoke a token by its id, or every token of a user");
  c.revoke->add_option("--data", o.data_dir, "the daemon's data directory")->capture_default_str();
  auto* revoke_id = c.revoke->add_option("id", o.id, "the token's id, as token list shows it");
  auto* revoke_user = c.revoke->add_option("--user", o.user, "revoke every token of this user");
  revoke_id->excludes(revoke_user);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  // stdout carries the result JSON and nothing else; logs go to stderr.
  spdlog::set_default_logger(spdlog::stderr_color_mt("ghostflowd"));
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  if (argc > 1 && std::string_view(argv[1]) == "serve") return serve_main(argc - 1, argv + 1);
  // The daemon's own child (one per job); not for people, so not in the help.
  // `job-process --daemon-pid PID` from the daemon; plain `job-process` as a Slurm job.
  if (argc >= 2 && std::string_view(argv[1]) == "job-process") {
    spdlog::set_pattern(ghostflow::server::daemon_log_pattern, spdlog::pattern_time_type::utc);
    long daemon_pid = 0;
    if (argc == 4 && std::string_view(argv[2]) == "--daemon-pid") daemon_pid = std::strtol(argv[3], nullptr, 10);
    else if (argc != 2) return 2;
    return ghostflow::server::job_process_command(daemon_pid);
  }

  CLI::App app{
      "ghostflowd - elastic capsules and red-cell ghosts in shear flow\n"
      "(immersed boundary method, FFT fluid solver, finite-element membrane)"};
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  ghostflowd serve --data ./ghostflow-data          # the job service on 127.0.0.1:8787\n"
      "  ghostflowd run schema/examples/quick.json > result.json\n"
      "  ghostflowd run - --threads 4 < job.json\n"
      "  ghostflowd token create --data ./ghostflow-data --user alice   # prints alice's bearer token\n"
      "Run 'ghostflowd serve --help' or 'ghostflowd run --help' for their options.");

  // `serve` is parsed by its own CLI::App (serve_main), so that its --config file holds serve's
  // options at the top level (CLI11 2.1 reads config files for the main app only). It is listed
  // here for the overview.
  app.add_subcommand("serve", "Run the HTTP job service: queue, workers and SQLite store in one data directory "
                              "(see 'ghostflowd serve --help')")
      ->allow_extras();

  ghostflow::server::RunOptions run_options;
  CLI::App* run = app.add_subcommand(
      "run", "Run one job in this process and print its result JSON on stdout (progress on stderr)");
  run->add_option("job", run_options.job_file, "job spec (JSON; see schema/examples), or - for stdin")
      ->required();
  run->add_option("--threads", run_options.threads, "threads for FFTW and the loops (overrides numerics.threads)")
      ->check(CLI::Range(1, 64));
  run->add_option("--output-dir", run_options.output_dir, "directory for VTK snapshots (<name>_t<time>.vtk)")
      ->capture_default_str();
  run->footer(
      "Exit status: 0 succeeded, 1 failed or cancelled (Ctrl-C stops the run within one step\n"
      "and still prints the partial result), 2 the job is unreadable, malformed or invalid\n"
      "(stdout then holds {\"error\": {code, message, path}, \"errors\": [...]}).");

  std::string fields_format = "markdown";
  CLI::App* fields = app.add_subcommand(
      "fields", "Print every job-spec field with its type, default, bounds, unit and help line");
  fields->add_option("--format", fields_format, "markdown (the table of docs/jobs.md) or json")
      ->check(CLI::IsMember({"markdown", "json"}))
      ->capture_default_str();

  std::string schema_dir = "schema";
  bool schema_check = false;
  CLI::App* schema = app.add_subcommand(
      "schema", "Write job.schema.json and the generated blocks of result.schema.json from the declarations");
  schema->add_option("dir", schema_dir, "the folder of the schemas")->capture_default_str();
  schema->add_flag("--check", schema_check, "write nothing; exit 1 naming each file that differs from what would be written");
  CLI::App* errors = app.add_subcommand("errors", "Print the table of error codes (status, code, source, meaning) as Markdown");

  ghostflow::server::TokenOptions token_options;
  const TokenCommands token = add_token_commands(app, token_options);

  CLI11_PARSE(app, argc, argv);

  if (*token.create) return ghostflow::server::token_create(token_options);
  if (*token.list) return ghostflow::server::token_list(token_options);
  if (*token.revoke) return ghostflow::server::token_revoke(token_options);
  if (*run) return ghostflow::server::run_command(run_options);
  if (*fields) return ghostflow::server::fields_command(fields_format);
  if (*schema) return ghostflow::server::schema_command(schema_dir, schema_check);
  if (*errors) return ghostflow::server::errors_command();
  return 0;
}
