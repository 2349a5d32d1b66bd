// Disk on a real daemon: a user past --max-stored-per-user is refused with 507
// storage_quota_exceeded and sees why in GET /v1/users/me; below --min-free-disk nothing is
// accepted (503 insufficient_storage) or started; and a disk that fills up under a running job
// pauses it until space is freed, failing nothing.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <sys/mount.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <vector>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A tmpfs of `megabytes` mounted on `dir` for the test (root only), unmounted at the end.
class SmallDisk {
 public:
  SmallDisk(const fs::path& dir, int megabytes) : dir_(dir) {
    fs::create_directories(dir);
    const std::string size = "size=" + std::to_string(megabytes) + "m";
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, size.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// Writes `file` until the disk refuses more: the disk is then full.
void fill(const fs::path& file) {
  std::ofstream out(file, std::ios::binary);
  const std::vector<char> block(1 << 20, 'x');
  while (out.write(block.data(), std::streamsize(block.size()))) out.flush();
}

}  // namespace

TEST_CASE("a user past --max-stored-per-user is refused with 507 storage_quota_exceeded, and sees why",
          "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1", "--max-stored-per-user", "800k"});
  const Client alice{d, create_token(dir.path(), "alice")};
  const Client admin{d, create_token(dir.path(), "root", true)};
  // About 500 kB stored: 2,000 samples of four values, as rows and in the result (its estimate
  // says 540 kB).
  json job = tiny_job(10, "big");
  job["outputs"]["every"] = 0.005;
  std::string id = alice.submit(job);
  REQUIRE(wait_until([&] { return alice.get("/v1/jobs/" + id).json().at("status") == "succeeded"; }, 120s));
  const json me = alice.get("/v1/users/me").json();
  INFO(me.dump());
  CHECK(me.at("user") == "alice");
  CHECK(me.at("quotas").at("max_stored_bytes") == 800 * 1024);  // sizes are binary: 1k = 1024
  const long long used = me.at("usage").at("total_bytes");
  CHECK(used > 300000);
  CHECK(used < 800 * 1024);
  CHECK(me.at("usage").at("jobs") == 1);

  // More of the same would pass the quota: refused, naming it; an admin has none.
  const auto refused = alice.post("/v1/jobs", job.dump());
  INFO(refused.body);
  CHECK(refused.status == 507);
  CHECK(refused.json().at("error").at("code") == "storage_quota_exceeded");
  CHECK(refused.json().at("error").at("message").get<std::string>().find("--max-stored-per-user") != std::string::npos);
  CHECK(admin.post("/v1/jobs?dry_run=true", job.dump()).status == 200);
  CHECK(admin.get("/v1/users/me").json().at("quotas").is_null());
  // Deleting the finished job frees its room.
  REQUIRE(alice.del("/v1/jobs/" + id).status == 200);
  CHECK(alice.get("/v1/users/me").json().at("usage").at("total_bytes") == 0);
  id = alice.submit(job);
  alice.post("/v1/jobs/" + id + "/cancel");
}

TEST_CASE("below --min-free-disk submissions get 503 insufficient_storage and no queued job starts", "[integration]") {
  TempDir dir;
  std::string id;
  {
    Daemon d(dir.path(), {"--workers", "1"});
    const std::string busy = submit(d, tiny_job(30, "busy"));
    REQUIRE(wait_until_running(d, busy, 1, 60s));
    id = submit(d, tiny_job(0.02, "waiting"));
  }  // killed: both are running or queued in the store
  // A floor far above what any disk here has free: the disk is "full".
  Daemon low(dir.path(), {"--workers", "1", "--min-free-disk", "1000P"});
  const auto refused = low.post("/v1/jobs", tiny_job(0.02).dump());
  INFO(refused.body);
  CHECK(refused.status == 503);
  CHECK(refused.json().at("error").at("code") == "insufficient_storage");
  CHECK(refused.header("Retry-After") == "60");
  CHECK(low.get("/v1/health").status == 200);
  CHECK(wait_until([&] { return low.log().find("worker.disk_low") != std::string::npos; }, 30s));
  CHECK(job_status(low, id).at("status") == "queued");
  CHECK(job_status(low, id).at("attempts") == 0);
}

TEST_CASE("a disk that fills up under a running job pauses it until space is freed: it fails nothing",
          "[integration]") {
  if (::geteuid() != 0) {
    WARN("skipped: mounting a small tmpfs for the data directory needs root");
    return;
  }
  TempDir dir;
  SmallDisk disk(dir.path() / "disk", 48);
  if (!disk.mounted()) {
    WARN("skipped: this machine refuses to mount a tmpfs");
    return;
  }
  const fs::path data = dir.path() / "disk" / "data";
  Daemon d(data, {"--workers", "1", "--min-free-disk", "0", "--checkpoint-every", "0.5"}, {}, dir.path() / "daemon.log");
  const double end = 60;
  const std::string id = submit(d, tiny_job(end, "filler"));
  REQUIRE(wait_until_running(d, id, 50, 60s));
  fill(dir.path() / "disk" / "ballast");
  INFO(d.log());
  // The next store write is refused: the job waits (and is paused once its backlog is full).
  REQUIRE(wait_until([&] { return d.log().find("store.write_waiting id=" + id) != std::string::npos; }, 60s));
  CHECK(job_status(d, id).at("status") == "running");
  fs::remove(dir.path() / "disk" / "ballast");
  REQUIRE(wait_for_status(d, id, "succeeded", 180s));
  CHECK(d.log().find("store.write_recovered id=" + id) != std::string::npos);
  // One attempt, no requeue, and every sample once, in order.
  const json job = job_status(d, id);
  CHECK(job.at("attempts") == 1);
  for (const auto& e : d.get("/v1/jobs/" + id + "/events").json().at("events"))
    CHECK(e.at("event").get<std::string>().rfind("requeued", 0) != 0);
  const json series = d.get("/v1/jobs/" + id + "/series?limit=100000").json();
  CHECK(series.at("count") == expected_samples(end));
}
