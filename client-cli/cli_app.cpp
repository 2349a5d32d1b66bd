#include "cli_app.hpp"

#include "exit_codes.hpp"

#include <CLI/CLI.hpp>

namespace ghostflow::cli {

namespace {

void add_wait_options(CLI::App* sub, WaitOptions& w) {
  sub->add_option("--poll", w.poll_s, "seconds between status requests")->check(CLI::Range(0.05, 60.0))->capture_default_str();
  sub->add_option("--max-wait", w.max_wait_s, "give up after this many seconds (exit 4; the job keeps running); 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_flag("-q,--quiet", w.quiet, "no progress display; only the summary at the end");
}

void add_id(CLI::App* sub, std::string& id, bool required = true) {
  auto* opt = sub->add_option("id", id, "job id (as printed by submit and list)");
  if (required) opt->required();
}

void add_sweep_id(CLI::App* sub, std::string& id) {
  sub->add_option("id", id, "sweep id (the first line submit prints for a sweep; see `ghostflow sweeps`)")->required();
}

void add_page_options(CLI::App* sub, ListQuery& q, const char* what) {
  sub->add_option("-n,--limit", q.limit, std::string("at most this many ") + what)->check(CLI::Range(1, 1000))->capture_default_str();
  sub->add_option("--offset", q.offset, "skip this many of the newest")->check(CLI::NonNegativeNumber);
}

void define(CLI::App& app, CliOptions& o) {
  app.require_subcommand(1);
  app.fallthrough();  // --server and --timeout may follow the subcommand too
  app.add_option("--server", o.server, "daemon URL, http://HOST:PORT[/PREFIX], or unix:/PATH for its Unix socket on this machine (no token needed)")
      ->envname("GHOSTFLOW_URL")
      ->capture_default_str();
  app.add_option("--timeout", o.timeout_s, "seconds to wait for the daemon at each step of a request")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.footer(std::string("Examples:\n"
                         "  ghostflow submit schema/examples/quick.json --wait\n"
                         "  ghostflow list --status running\n"
                         "  ghostflow fetch ID --what series --format csv -o series.csv\n"
                         "  ghostflow fetch ID --what snapshots -o snapshots/   # VTK files and a ParaView .pvd\n"
                         "  ghostflow plot ID -o quick.svg\n"
                         "  ghostflow submit refine.json --wait     # a job with \"sweep\": {\"domain.grid\": [32, 64, 128]}\n"
                         "  ghostflow sweep SWEEP_ID\n"
                         "  ghostflow report SWEEP_ID --tolerance 0.01 -o errors.svg\n"
                         "  ghostflow plan job.json --tolerance 0.01     # which resolution, how long\n"
                         "  ghostflow submit job.json --tolerance 0.01 --wait\n"
                         "  ghostflow report SWEEP_ID --regimes --svg regimes.svg  # a sweep over capsule.membrane.G\n\n"
                         "A daemon with tokens needs one: the client sends GHOSTFLOW_TOKEN (from the environment only)\n"
                         "as Authorization: Bearer with every request.\n\n") +
             exit_code::help_text);

  auto* submit = app.add_subcommand("submit", "Submit a job (JSON file, or - for stdin); prints its id (a sweep's, then its jobs')");
  submit->add_option("job", o.job_file, "job spec, see schema/job.schema.json and schema/examples")->required();
  submit->add_flag("-w,--wait", o.submit_wait,
                   "then follow it as `wait` does; a sweep: follow every child, exit 0 only if all succeeded");
  submit->add_flag("--dry-run", o.dry_run, "validate only: print the normalised spec and the estimates");
  submit->add_option("--priority", o.priority, "higher runs sooner; -1000 to 1000, default 0")->check(CLI::Range(-1000, 1000));
  submit->add_option("--tolerance", o.plan_tolerance,
                     "plan first (as `plan` does), then submit the cheapest resolution predicted to meet this relative "
                     "error, with a companion estimate whose result says whether it was met")
      ->check(CLI::Range(0.0, 1.0));
  submit->add_option("--quantity", o.plan_quantity, "with --tolerance: the final value it applies to")->capture_default_str();
  add_wait_options(submit, o.wait);
  submit->callback([&o] {
    if (o.plan_tolerance && o.dry_run) throw CLI::ValidationError("--tolerance", "plans and submits: not with --dry-run (use `plan`)");
  });

  auto* plan = app.add_subcommand("plan", "The cheapest grid, mesh, dt and integrator predicted to meet a tolerance, and its cost");
  plan->add_option("job", o.job_file, "job spec; its own resolution is replaced")->required();
  plan->add_option("--tolerance", o.plan_tolerance, "relative error to meet (0.01 = 1 %)")->required()->check(CLI::Range(0.0, 1.0));
  plan->add_option("--quantity", o.plan_quantity, "the final value: taylor_D, inclination_deg, ...")->capture_default_str();
  plan->add_flag("--json", o.as_json, "print the daemon's JSON");

  auto* list = app.add_subcommand("list", "List jobs, newest first");
  list->add_option("--status", o.list.status, "only jobs in this state")
      ->check(CLI::IsMember({"queued", "running", "succeeded", "failed", "cancelled"}));
  add_page_options(list, o.list, "jobs");
  list->add_flag("--json", o.as_json, "print the daemon's JSON instead of a table");

  auto* status = app.add_subcommand("status", "Show a job's state and progress");
  add_id(status, o.id);
  status->add_flag("--json", o.as_json, "print the daemon's JSON");

  auto* wait = app.add_subcommand("wait", "Follow a job to its end; exit 0 only if it succeeded");
  add_id(wait, o.id);
  add_wait_options(wait, o.wait);

  auto* fetch = app.add_subcommand("fetch", "Download a job's result or one part of it");
  add_id(fetch, o.id);
  fetch->add_option("--what", o.what, "which part")
      ->check(CLI::IsMember({"result", "series", "histograms", "profiles", "snapshots"}))
      ->capture_default_str();
  fetch->add_option("--format", o.format, "json, or csv for series, histograms and profiles")
      ->check(CLI::IsMember({"json", "csv"}))
      ->capture_default_str();
  fetch->add_option("--fields", o.fields, "series columns to keep, e.g. taylor_D,area_ratio")->delimiter(',');
  fetch->add_option("-o,--output", o.output, "write to this file instead of stdout (snapshots: into this folder)");
  fetch->callback([&o] {
    if (o.what == "snapshots" && o.output.empty())
      throw CLI::ValidationError("--output", "--what snapshots writes several files: give the folder with -o DIR");
    if (o.what == "snapshots" && o.format == "csv") throw CLI::ValidationError("--format", "snapshots are VTK files");
    if (o.what == "result" && o.format == "csv")
      throw CLI::ValidationError("--format", "csv is for --what series, histograms or profiles; a result is JSON");
    if (!o.fields.empty() && o.what != "series") throw CLI::ValidationError("--fields", "applies to --what series only");
  });

  auto* whoami = app.add_subcommand("whoami", "Who the daemon takes you for: your quotas and what you use of them");
  whoami->add_flag("--json", o.as_json, "print the daemon's JSON");

  auto* cancel = app.add_subcommand("cancel", "Cancel a queued or running job");
  add_id(cancel, o.id);

  auto* plot = app.add_subcommand("plot", "Draw D(t) and the inclination of a job's result as SVG");
  add_id(plot, o.id, false);
  plot->add_option("--input", o.input, "plot a result JSON file (from `ghostflowd run` or fetch) instead of a job")
      ->check(CLI::ExistingFile);
  plot->add_option("-o,--output", o.output, "SVG file to write")->required();
  plot->callback([&o] {
    if (o.id.empty() == o.input.empty()) throw CLI::ValidationError("id", "give a job id or --input FILE (one of them)");
  });

  auto* sweeps = app.add_subcommand("sweeps", "List sweeps (jobs submitted with \"sweep\"), newest first");
  add_page_options(sweeps, o.list, "sweeps");
  sweeps->add_flag("--json", o.as_json, "print the daemon's JSON instead of a table");

  auto* sweep = app.add_subcommand("sweep", "Show a sweep's jobs: settings, status, progress or wall time");
  add_sweep_id(sweep, o.id);
  sweep->add_flag("--json", o.as_json, "print the daemon's JSON");
  sweep->add_flag("--cancel", o.cancel_sweep, "cancel every child still queued or running; prints how many");

  auto* report = app.add_subcommand("report", "Compare a sweep's jobs: a quantity, its error, the cheapest run within a tolerance");
  add_sweep_id(report, o.id);
  report->add_option("--quantity", o.report.quantity,
                     "the final value to compare, one the sweep reports: taylor_D, inclination_deg, area_change, ...")
      ->capture_default_str();
  report->add_option("--tolerance", o.report.tolerance, "relative error a run must meet to count (0.01 = 1 %)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  report->add_option("-o,--output", o.output, "also draw the error against wall time (log-log) to this SVG file");
  report->add_flag("--json", o.as_json, "print the daemon's table JSON instead");
  report->add_flag("--markdown", o.markdown, "print the table as GitHub Markdown");
  report->add_flag("--regimes", o.regimes,
                   "instead: each child's motion (regime, flips, flip and membrane periods, eqs 35-37 period, late "
                   "inclination, volume change, grid), sorted by Ca; for a sweep over capsule.membrane.G");
  report->add_option("--svg", o.svg, "with --regimes: also draw the regime map (periods against Ca, log axes) to this SVG file");
  report->callback([&o] {
    if (o.as_json && o.markdown) throw CLI::ValidationError("--markdown", "give --json or --markdown, not both");
    if (!o.svg.empty() && !o.regimes) throw CLI::ValidationError("--svg", "draws the regime map: give it with --regimes");
    if (o.regimes && (o.as_json || o.markdown || !o.output.empty()))
      throw CLI::ValidationError("--regimes", "prints its own table: not with --json, --markdown or -o (use --svg)");
  });
}

}  // namespace

int parse_command_line(int argc, const char* const* argv, CliOptions& o, std::ostream& out, std::ostream& err) {
  CLI::App app{"ghostflow - client of the ghostflowd capsule-in-shear-flow simulation service"};
  define(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? exit_code::ok : exit_code::usage;
  }
  for (const auto* sub : app.get_subcommands()) o.command = sub->get_name();
  return parsed_ok;
}

}  // namespace ghostflow::cli
