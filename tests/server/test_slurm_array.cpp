// The job array's rendezvous against a stand-in sbatch on PATH (a script that records its
// arguments and answers an array id), so that no cluster is needed.
#include "jobs/slurm_array.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <set>
#include <string>
#include <unistd.h>

using namespace ghostflow::server;
namespace fs = std::filesystem;

namespace {

// A directory with an `sbatch` that appends its arguments (one call a line) to calls.txt and
// prints `answer`; PATH points at it while this lives.
class FakeSbatch {
 public:
  explicit FakeSbatch(const std::string& answer, int status = 0)
      : dir_(fs::temp_directory_path() / ("gf-fake-sbatch-" + std::to_string(::getpid()) + "-" + std::to_string(++count_))) {
    fs::create_directories(dir_);
    const fs::path script = dir_ / "sbatch";
    std::ofstream(script) << "#!/bin/sh\necho \"$*\" >> '" << calls().string() << "'\necho '" << answer << "'\nexit "
                          << status << "\n";
    fs::permissions(script, fs::perms::owner_all);
    old_path_ = std::getenv("PATH") ? std::getenv("PATH") : "";
    ::setenv("PATH", (dir_.string() + ":" + old_path_).c_str(), 1);
  }
  ~FakeSbatch() {
    ::setenv("PATH", old_path_.c_str(), 1);
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path calls() const { return dir_ / "calls.txt"; }
  // Settings whose shared directory (under this one) holds the files of `job_ids`, as the
  // children's runners create them before they join.
  SlurmSettings settings_for(const std::vector<long long>& job_ids) const {
    SlurmSettings s{dir_ / "shared", "", "", {}, {}};
    for (const long long id : job_ids) fs::create_directories(SlurmJobFiles(s.dir, id).dir);
    return s;
  }
  std::vector<std::string> call_lines() const {
    std::ifstream in(calls());
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }

 private:
  static inline int count_ = 0;
  fs::path dir_;
  std::string old_path_;
};

}  // namespace

TEST_CASE("the last child to join submits one array, and each child gets its own task's id", "[slurm_array]") {
  FakeSbatch sbatch("4242");
  const SlurmSettings settings = sbatch.settings_for({10, 11, 12});
  SlurmArray array(3, {10, 11, 12}, settings, "/opt/ghostflowd");
  auto a = std::async(std::launch::async, [&] { return array.join(11, {1, 600, 11}); });
  auto b = std::async(std::launch::async, [&] { return array.join(10, {2, 700, 20}); });
  // Neither can be answered before the third child has joined: no sbatch yet.
  CHECK(a.wait_for(std::chrono::milliseconds(50)) == std::future_status::timeout);
  const std::string c = array.join(12, {1, 800, 15});
  const std::string ida = a.get(), idb = b.get();
  CHECK(std::set<std::string>{ida, idb, c} == std::set<std::string>{"4242_0", "4242_1", "4242_2"});
  const auto calls = sbatch.call_lines();
  REQUIRE(calls.size() == 1);
  CHECK_THAT(calls[0], Catch::Contains("--array=0-2"));
  CHECK_THAT(calls[0], Catch::Contains("--cpus-per-task=2"));
  CHECK_THAT(calls[0], Catch::Contains("--mem=800M"));
  CHECK_THAT(calls[0], Catch::Contains("--time=20"));
  // Task i runs the i-th id of the wrap's list.
  std::string list(3, ' ');
  list[std::stoi(ida.substr(5))] = '1';
  list[std::stoi(idb.substr(5))] = '0';
  list[std::stoi(c.substr(5))] = '2';
  CHECK_THAT(calls[0], Catch::Contains(std::string("set -- 1") + list[0] + " 1" + list[1] + " 1" + list[2] + ";"));
  // Before sbatch each child was marked with the array's name and its own task, so that a daemon
  // that dies before the children write their ids down finds them again.
  for (const auto& [job, id] : {std::pair{10LL, idb}, std::pair{11LL, ida}, std::pair{12LL, c}}) {
    const auto mark = read_submission_mark(SlurmJobFiles(settings.dir, job));
    REQUIRE(mark);
    CHECK(mark->name.rfind("ghostflow-sweep-3-", 0) == 0);
    CHECK_THAT(calls[0], Catch::Contains("--job-name=" + mark->name));
    CHECK(mark->task == std::optional<std::size_t>(std::stoul(id.substr(5))));
  }
}

TEST_CASE("a child that leaves before joining is left out of the array, and nobody waits for it", "[slurm_array]") {
  FakeSbatch sbatch("77");
  const SlurmSettings settings = sbatch.settings_for({1, 2, 3});
  SlurmArray array(1, {1, 2, 3}, settings, "ghostflowd");
  auto a = std::async(std::launch::async, [&] { return array.join(1, {1, 100, 11}); });
  array.leave(2);
  array.leave(2);  // idempotent
  const std::string three = array.join(3, {1, 100, 11}), one = a.get();
  CHECK(std::set<std::string>{one, three} == std::set<std::string>{"77_0", "77_1"});
  const auto calls = sbatch.call_lines();
  REQUIRE(calls.size() == 1);
  CHECK_THAT(calls[0], Catch::Contains("--array=0-1"));
  CHECK_THAT(calls[0], Catch::Contains(one == "77_0" ? "set -- 1 3;" : "set -- 3 1;"));
  array.leave(1);  // after joining: nothing happens
  CHECK(sbatch.call_lines().size() == 1);
}

TEST_CASE("when every child leaves nothing is submitted", "[slurm_array]") {
  FakeSbatch sbatch("1");
  const SlurmSettings settings = sbatch.settings_for({1, 2});
  SlurmArray array(1, {1, 2}, settings, "ghostflowd");
  array.leave(1);
  array.leave(2);
  CHECK(sbatch.call_lines().empty());
}

TEST_CASE("a refused array submission reaches every child that joined as sbatch's answer", "[slurm_array]") {
  FakeSbatch sbatch("sbatch: error: Batch job submission failed: Invalid partition name specified", 1);
  const SlurmSettings settings = sbatch.settings_for({1, 2});
  SlurmArray array(1, {1, 2}, settings, "ghostflowd");
  auto a = std::async(std::launch::async, [&] { return array.join(1, {1, 100, 11}); });
  CHECK_THROWS_WITH(array.join(2, {1, 100, 11}), Catch::Contains("Invalid partition name"));
  CHECK_THROWS_WITH(a.get(), Catch::Contains("sbatch --array failed"));
}
