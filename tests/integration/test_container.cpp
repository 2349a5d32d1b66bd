// The daemon as a container runs it: PID 1 of a pid namespace of its own (the image's exec-form
// ENTRYPOINT without an init), and the image and compose file it ships with.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Why a new pid namespace cannot be made here (not root, a kernel or sandbox that refuses), or ""
// when it can.
std::string pid_namespace_refusal() {
  const int status = std::system("unshare --pid --fork --mount-proc true >/dev/null 2>&1");
  if (status == 0) return "";
  return "unshare --pid --fork --mount-proc exited with status " + std::to_string(status) +
         " (it needs root, or user namespaces)";
}

// The compose file's value of `key` under the ghostflowd service ("" when absent).
std::string compose_value(const std::string& compose, const std::string& key) {
  std::smatch m;
  if (std::regex_search(compose, m, std::regex("\n    " + key + ":[ ]*\"?([^\"\n#]*)\"?"))) return m[1];
  return "";
}

}  // namespace

TEST_CASE("the daemon as PID 1 of a new pid namespace (a container's) runs quick.json to succeeded", "[integration]") {
  if (const std::string why = pid_namespace_refusal(); !why.empty()) {
    WARN("skipped: " << why);
    return;
  }
  TempDir dir;
  // --kill-child: the namespace (the daemon and its job processes) dies with unshare.
  Daemon d(dir.path(), {}, {"unshare", "--pid", "--fork", "--mount-proc", "--kill-child"});
  std::ifstream in(std::string(GHOSTFLOW_SOURCE_DIR) + "/schema/examples/quick.json");
  const json quick = json::parse(in);
  const std::string id = submit(d, quick);
  INFO(d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", 90s));
  // One attempt, in a job process (not the worker thread): the process-per-job isolation holds in
  // a container too.
  const json events = d.get("/v1/jobs/" + id + "/events").json();
  int processes = 0, requeues = 0;
  for (const auto& e : events.at("events")) {
    processes += e.at("event") == "process started";
    requeues += e.at("event").get<std::string>().rfind("requeued", 0) == 0;
  }
  CHECK(processes == 1);
  CHECK(requeues == 0);
  CHECK(job_status(d, id).at("attempts") == 1);
}

TEST_CASE("the image runs as a user of its own, published on loopback, under an init, with time to checkpoint",
          "[integration]") {
  const fs::path docker = fs::path(GHOSTFLOW_SOURCE_DIR) / "docker";
  const std::string dockerfile = read_text(docker / "Dockerfile");
  const std::string compose = read_text(docker / "compose.yaml");
  REQUIRE(!dockerfile.empty());
  REQUIRE(!compose.empty());

  // The runtime stage (after the last FROM) switches to a user that is not root.
  const std::string runtime = dockerfile.substr(dockerfile.rfind("\nFROM "));
  std::smatch user;
  REQUIRE(std::regex_search(runtime, user, std::regex("\nUSER ([^\\s]+)")));
  CHECK(user[1] != "root");
  CHECK(user[1] != "0");
  CHECK(user[1] != "0:0");
  // So does the compose file, even for an image rebuilt without USER.
  const std::string compose_user = compose_value(compose, "user");
  REQUIRE(!compose_user.empty());
  CHECK(compose_user.rfind("0:", 0) != 0);
  CHECK(compose_user != "0");
  CHECK(compose_user != "root");

  // Every published port is bound to the host's loopback.
  std::smatch ports;
  REQUIRE(std::regex_search(compose, ports, std::regex("\n    ports:\n((?:      - [^\n]*\n)+)")));
  const std::string port_lines = ports[1];
  std::istringstream lines(port_lines);
  int published = 0;
  for (std::string line; std::getline(lines, line);) {
    ++published;
    INFO(line);
    CHECK(std::regex_search(line, std::regex("- \"?127\\.0\\.0\\.1:")));
  }
  CHECK(published >= 1);

  // An init reaps and forwards signals, so the daemon is not PID 1 under compose.
  CHECK(compose_value(compose, "init") == "true");

  // docker stop waits this long before SIGKILL: the daemon's shutdown finishes the answers in
  // flight (up to 10 s), then stops each job with a checkpoint (a step and the state's write).
  const std::string grace = compose_value(compose, "stop_grace_period");
  std::smatch g;
  REQUIRE(std::regex_match(grace, g, std::regex("([0-9]+)(s|m)")));
  const int seconds = std::stoi(g[1]) * (g[2] == "m" ? 60 : 1);
  CHECK(seconds >= 60);
}
