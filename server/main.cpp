// ghostflowd: the ghostflow daemon and its one-shot runner. Today it has `run`; `serve` (the HTTP
// job service) will sit beside it as a second subcommand.
#include "run_command.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

int main(int argc, char** argv) {
  // stdout carries the result JSON and nothing else; logs go to stderr.
  spdlog::set_default_logger(spdlog::stderr_color_mt("ghostflowd"));
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");

  CLI::App app{
      "ghostflowd - elastic capsules and red-cell ghosts in shear flow\n"
      "(immersed boundary method, FFT fluid solver, finite-element membrane)"};
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  ghostflowd run schema/examples/quick.json > result.json\n"
      "  ghostflowd run - --threads 4 < job.json\n"
      "Run 'ghostflowd run --help' for the options of a run.");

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

  CLI11_PARSE(app, argc, argv);

  if (*run) return ghostflow::server::run_command(run_options);
  return 0;
}
