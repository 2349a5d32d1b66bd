// `ghostflow whoami`'s text (client-cli/user_view): the user, their usage against their quota,
// and what binds everyone.
#include "user_view.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::cli;
using json = nlohmann::json;

TEST_CASE("whoami shows the user, their storage against the quota and the fair-share limits", "[cli][view]") {
  const json me = json::parse(R"({"user": "alice", "admin": false, "auth": "on",
      "usage": {"queued": 2, "running": 1, "jobs": 17, "stored_bytes": 805306368, "snapshot_bytes": 268435456,
                "total_bytes": 1073741824},
      "quotas": {"max_jobs": 256, "max_stored_bytes": 4294967296, "max_priority": 0},
      "fair_share": {"max_running": 1, "max_job_wall_s": 86400}})");
  const std::string text = user_text(me);
  INFO(text);
  CHECK(text.find("user:     alice\n") != std::string::npos);
  CHECK(text.find("2 queued, 1 running, 17 kept in all") != std::string::npos);
  CHECK(text.find("storage:  1.0 GiB of 4.0 GiB (25.0 %): 768 MiB in the store, 256 MiB of snapshots") != std::string::npos);
  CHECK(text.find("256 jobs queued or running, priority at most 0") != std::string::npos);
  CHECK(text.find("at most 1 of the workers while another user waits; runs of at most") != std::string::npos);
}

TEST_CASE("whoami on a daemon without tokens says the caller is anonymous, with no quotas", "[cli][view]") {
  const json me = json::parse(R"({"user": null, "admin": false, "auth": "off", "usage": {"total_bytes": 1500},
      "quotas": null, "fair_share": {"max_running": 1, "max_job_wall_s": 0}})");
  const std::string text = user_text(me);
  INFO(text);
  CHECK(text.find("anonymous") != std::string::npos);
  CHECK(text.find("quotas:   none") != std::string::npos);
  CHECK(text.find("runs of any length") != std::string::npos);
  CHECK(format_bytes(1536) == "1.5 KiB");
  CHECK(format_bytes(12) == "12 bytes");
}
