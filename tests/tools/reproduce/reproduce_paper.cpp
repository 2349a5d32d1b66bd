// ghostflow_reproduce: runs the paper's scenes (schema/examples/paper) through the engine, keeps
// each result as JSON, and writes the reproduction record: a Markdown table of the paper's number,
// ours, the difference and our wall time (paper_record.hpp). Jobs on grids larger than --max-grid
// are left out (128^3 runs to gd*t = 10 take hours on 2 cores), and the record says which.
//
//   ghostflow_reproduce --examples schema/examples/paper --results DIR [--max-grid 64]
//                       [--threads 2] [--reuse] [--only SUBSTRING] [-o record.md]
// --reuse reads the results already in DIR (and runs only the jobs that have none), so the record
// can be rewritten without running anything again.
#include "paper_record.hpp"

#include "sim/run/simulation.hpp"
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"
#include "wire/result_json.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

std::string utc_date() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&now));
  return buf;
}

// The record: a header that describes the runs in it (reused ones included, not just this
// invocation), the table, and what was not run.
std::string record_text(const std::map<std::string, json>& results, const std::vector<std::string>& skipped, int max_grid) {
  double total_wall = 0;
  std::set<int> thread_counts;
  for (const auto& [stem, r] : results) {
    total_wall += r.value("/accuracy/wall_s"_json_pointer, 0.0);
    thread_counts.insert(r.value("/spec/numerics/threads"_json_pointer, 0));
  }
  std::string threads_text;
  for (const int t : thread_counts) threads_text += (threads_text.empty() ? "" : "/") + std::to_string(t);

  std::ostringstream md;
  md << "Reproduction record, " << utc_date() << ": `ghostflow_reproduce --max-grid " << max_grid << "`, "
     << results.size() << " jobs of schema/examples/paper, " << threads_text << " thread(s) per job on a machine with "
     << std::thread::hardware_concurrency() << " hardware threads, " << std::lround(total_wall) << " s of runs";
  md << ". Difference: relative (ours - paper)/|paper|, or absolute where the paper's value is 0 or a percentage.\n\n";
  md << ghostflow::validation::record_markdown(ghostflow::validation::record_rows(results));
  if (!skipped.empty()) {
    md << "\nNot run (grid above --max-grid " << max_grid << "):";
    for (std::size_t i = 0; i < skipped.size(); ++i) md << (i ? ", " : " ") << skipped[i];
    md << ".\n";
  }
  return md.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string examples = "schema/examples/paper", results_dir = "build/paper-results", output, only;
  int max_grid = 64, threads = 2;
  bool reuse = false;
  CLI::App app{"Run the paper's scenes and write the reproduction record (Markdown)"};
  app.add_option("--examples", examples, "folder of the paper's job files")->check(CLI::ExistingDirectory)->capture_default_str();
  app.add_option("--results", results_dir, "folder for the result JSON of each job")->capture_default_str();
  app.add_option("--max-grid", max_grid, "skip jobs on a larger grid")->check(CLI::Range(8, 512))->capture_default_str();
  app.add_option("--threads", threads, "threads per job")->check(CLI::Range(1, 64))->capture_default_str();
  app.add_flag("--reuse", reuse, "read a job's result from --results instead of running it again, where present");
  app.add_option("--only", only, "run only the jobs whose file name contains this");
  app.add_option("-o,--output", output, "write the Markdown here (default: stdout)");
  CLI11_PARSE(app, argc, argv);

  fs::create_directories(results_dir);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(examples))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());

  std::map<std::string, json> results;
  std::vector<std::string> skipped;
  for (const auto& file : files) {
    const std::string stem = file.stem().string();
    const fs::path saved = fs::path(results_dir) / (stem + ".result.json");
    const json job = read_json(file);
    if (job.contains("sweep")) {  // a sweep is many jobs: submit it to the daemon instead
      std::cerr << stem << ": a sweep, skipped\n";
      continue;
    }
    ghostflow::sim::Scene scene = ghostflow::spec::parse_job(job);
    if (scene.domain.grid > max_grid) {
      skipped.push_back(stem + " (" + std::to_string(scene.domain.grid) + "^3)");
      continue;
    }
    const bool selected = only.empty() || stem.find(only) != std::string::npos;
    if (reuse && fs::exists(saved)) {  // --only then picks what runs again when it has no result yet
      results[stem] = read_json(saved);
      std::cerr << stem << ": reused " << saved << "\n";
      continue;
    }
    if (!selected) continue;
    scene.numerics.threads = threads;
    std::cerr << stem << ": running " << scene.domain.grid << "^3 to gd*t " << scene.time.end << " ..." << std::flush;
    ghostflow::sim::MemorySink sink;
    const auto summary = ghostflow::sim::run_simulation_reporting_errors(scene, sink);
    const json result = ghostflow::wire::result_json(stem, ghostflow::spec::normalised_spec(scene, job), summary, sink, {});
    std::ofstream(saved) << result.dump() << "\n";
    std::cerr << " " << ghostflow::wire::to_string(summary.status) << " in " << summary.wall_s << " s\n";
    results[stem] = result;
  }

  const std::string md = record_text(results, skipped, max_grid);
  if (output.empty()) {
    std::cout << md;
  } else {
    std::ofstream(output) << md;
    std::cerr << "wrote " << output << "\n";
  }
  return 0;
}
