// The daemon with --executor slurm against a real one-node Slurm cluster (start_cluster.sh, which
// ctest runs first as a fixture; SLURM_CONF points at it). Registered only with
// -DGHOSTFLOW_SLURM_TESTS=ON, under the label `slurm` (README: Running on a cluster).
#include "../integration/daemon_process.hpp"
#include "../integration/job_helpers.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

using namespace ghostflow::test;
using json = nlohmann::json;
using namespace std::chrono_literals;

namespace {

std::string shell_output(const std::string& command) {
  FILE* out = ::popen(command.c_str(), "r");
  if (!out) throw std::runtime_error("popen failed");
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, out)) text += buffer;
  ::pclose(out);
  return text;
}

std::vector<std::string> slurm_args(const TempDir& shared) {
  return {"--executor", "slurm", "--slurm-dir", (shared.path() / "slurm").string()};
}

// The Slurm job id the daemon recorded for job `id` (<slurm dir>/<id>/slurm_id), or "".
std::string slurm_id_of(const TempDir& shared, const std::string& id) {
  std::ifstream f(shared.path() / "slurm" / id / "slurm_id");
  std::string slurm_id;
  f >> slurm_id;
  return slurm_id;
}

bool in_squeue(const std::string& slurm_id, const std::string& state) {
  return shell_output("squeue -h -j " + slurm_id + " -o %T 2>/dev/null").find(state) != std::string::npos;
}

// Submits `job` and waits until the daemon has handed it to Slurm: its Slurm job id.
std::string submit_to_slurm(const Daemon& d, const TempDir& shared, const json& job, std::string& id) {
  id = submit(d, job);
  std::string slurm_id;
  REQUIRE(wait_until([&] { return !(slurm_id = slurm_id_of(shared, id)).empty(); }, 60s));
  return slurm_id;
}

}  // namespace

TEST_CASE("a job on the slurm executor runs through sbatch, shows in squeue, and stores the local executor's series",
          "[slurm]") {
  const json job = tiny_job(20.0);
  TempDir local_dir;
  Daemon local(local_dir.path());
  const std::string local_id = submit_and_finish(local, job, 120s);
  const std::string local_series = local.get("/v1/jobs/" + local_id + "/series?format=csv").body;

  TempDir dir;
  Daemon d(dir.path() / "data", slurm_args(dir));
  std::string id;
  const std::string slurm_id = submit_to_slurm(d, dir, job, id);
  CHECK(wait_until([&] { return in_squeue(slurm_id, "RUNNING") || job_status(d, id).at("status") != "running"; }, 60s));
  CHECK(in_squeue(slurm_id, "RUNNING"));
  REQUIRE(wait_for_status(d, id, "succeeded", 120s));
  CHECK(d.get("/v1/jobs/" + id + "/series?format=csv").body == local_series);
  CHECK(stored_samples(d, id) == expected_samples(20.0));
}

TEST_CASE("a scancel from outside the daemon shows up as cancelled", "[slurm]") {
  TempDir dir;
  Daemon d(dir.path() / "data", slurm_args(dir));
  std::string id;
  const std::string slurm_id = submit_to_slurm(d, dir, tiny_job(40.0), id);
  REQUIRE(wait_until_running(d, id, 5, 60s));
  shell_output("scancel " + slurm_id);
  REQUIRE(wait_for_status(d, id, "cancelled", 60s));
  CHECK_FALSE(in_squeue(slurm_id, "RUNNING"));
}

TEST_CASE("a cancel through the API becomes a scancel of the job's Slurm job", "[slurm]") {
  TempDir dir;
  Daemon d(dir.path() / "data", slurm_args(dir));
  std::string id;
  const std::string slurm_id = submit_to_slurm(d, dir, tiny_job(40.0), id);
  REQUIRE(wait_until_running(d, id, 5, 60s));
  REQUIRE(d.post("/v1/jobs/" + id + "/cancel").status / 100 == 2);
  REQUIRE(wait_for_status(d, id, "cancelled", 60s));
  CHECK(wait_until([&] { return !in_squeue(slurm_id, "RUNNING"); }, 60s));
}
