// A running job checkpoints every --checkpoint-every seconds; after the daemon is killed (SIGKILL)
// or stopped (SIGTERM) it resumes from its last checkpoint, not from t = 0: every sample is stored
// once (seq contiguous) and the result is the uninterrupted run's to round-off.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <thread>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

json series(const Daemon& d, const std::string& id) {
  return d.get("/v1/jobs/" + id + "/series?fields=taylor_D,inclination_deg").json();
}

// seq 0..n-1, nothing missing or twice, and the same values as the uninterrupted run's.
void check_same_series(const json& got, const json& want) {
  REQUIRE(got.at("count") == want.at("count"));
  const long n = got.at("count").get<long>();
  for (long i = 0; i < n; ++i) {
    REQUIRE(got["series"]["seq"][i] == i);
    REQUIRE(got["series"]["t"][i].get<double>() == Approx(want["series"]["t"][i].get<double>()).margin(1e-12));
    for (const char* field : {"taylor_D", "inclination_deg"}) {
      const json& a = got["series"][field][i];
      const json& b = want["series"][field][i];
      REQUIRE(a.is_null() == b.is_null());
      if (!a.is_null()) REQUIRE(a.get<double>() == Approx(b.get<double>()).epsilon(1e-9).margin(1e-12));
    }
  }
}

std::string event_detail(const Daemon& d, const std::string& id, const std::string& event) {
  const json body = d.get("/v1/jobs/" + id + "/events").json();
  for (const auto& e : body.at("events"))
    if (e.at("event") == event) return e.at("detail").get<std::string>();
  return {};
}

}  // namespace

TEST_CASE("a job killed with the daemon resumes from its checkpoint, with every sample once and the same result",
          "[integration]") {
  TempDir dir;
  const double end = 40.0;  // 20,000 tiny steps: several seconds, many checkpoints
  std::string id;
  long checkpoint_step = 0;
  {
    Daemon d(dir.path(), {"--workers", "1", "--checkpoint-every", "0.2"});
    id = submit(d, tiny_job(end, "resumed"));
    REQUIRE(wait_for_checkpoint(d, id, 1000, 60s));
    checkpoint_step = job_status(d, id).at("checkpoint").at("step").get<long>();
    d.kill_hard();
  }
  REQUIRE(checkpoint_step < std::lround(end / 0.002));

  Daemon d(dir.path(), {"--workers", "1"});
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 120s));
  CHECK(job_status(d, id).at("attempts") == 2);
  CHECK_FALSE(job_status(d, id).contains("checkpoint"));  // gone with the finish
  CHECK_THAT(event_detail(d, id, "requeued after restart"), Catch::Contains("resumes from its checkpoint"));
  const json resumed = d.get("/v1/jobs/" + id + "/result").json();
  REQUIRE(resumed.at("runtime").contains("resumed_from"));
  CHECK(resumed["runtime"]["resumed_from"]["step"].get<long>() >= checkpoint_step);
  CHECK(resumed["runtime"]["steps"] == std::lround(end / 0.002));

  const std::string whole = submit_and_finish(d, tiny_job(end, "uninterrupted"), 120s);
  const json uninterrupted = d.get("/v1/jobs/" + whole + "/result").json();
  check_same_series(series(d, id), series(d, whole));
  // The result's own copy of the series is whole too (read back from the store on resume).
  CHECK(resumed.at("series").at("t").size() == uninterrupted.at("series").at("t").size());
  CHECK(resumed["final"]["taylor_D"].get<double>() ==
        Approx(uninterrupted["final"]["taylor_D"].get<double>()).epsilon(1e-9));
}

TEST_CASE("SIGTERM checkpoints the running job, which resumes where it stopped at the next start", "[integration]") {
  TempDir dir;
  const double end = 20.0;
  std::string id;
  {
    // No periodic checkpoints: the one it resumes from is the shutdown's.
    Daemon d(dir.path(), {"--workers", "1", "--checkpoint-every", "0"});
    id = submit(d, tiny_job(end, "stopped"));
    REQUIRE(wait_until_running(d, id, 50, 20s));
    CHECK(d.stop() == 0);
  }
  Daemon d(dir.path(), {"--workers", "1"});
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 60s));
  CHECK_THAT(event_detail(d, id, "interrupted by shutdown"), Catch::Contains("resumes from its checkpoint"));
  const json s = series(d, id);
  REQUIRE(s.at("count") == expected_samples(end));
  for (long i = 0; i < s.at("count").get<long>(); ++i) REQUIRE(s["series"]["seq"][i] == i);
  CHECK(d.get("/v1/jobs/" + id + "/result").json().at("runtime").contains("resumed_from"));
}
