#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <ctime>
#include <fstream>
#include <thread>

namespace ghostflow::test {

using json = nlohmann::json;

json tiny_job(double end, const std::string& name) {
  std::ifstream in(std::string(GHOSTFLOW_SOURCE_DIR) + "/schema/examples/quick.json");
  json job = json::parse(in);
  job["name"] = name;
  job["capsule"]["mesh"]["n"] = 8;
  job["time"]["end"] = end;
  return job;
}

long expected_samples(double end, double every) { return std::lround(end / every) + 1; }

std::string submit(const Daemon& d, const json& job, const std::string& query) {
  const auto r = d.post("/v1/jobs" + query, job.dump());
  INFO(r.body);
  REQUIRE(r.status == 201);
  return r.json().at("id").get<std::string>();
}

std::string submit_and_finish(const Daemon& d, const json& job, std::chrono::milliseconds timeout) {
  const std::string id = submit(d, job);
  INFO("job " << id << " did not succeed in time; daemon log:\n" << d.log());
  REQUIRE(wait_for_status(d, id, "succeeded", timeout));
  return id;
}

json job_status(const Daemon& d, const std::string& id) {
  const auto r = d.get("/v1/jobs/" + id);
  INFO(r.body);
  REQUIRE(r.status == 200);
  return r.json();
}

bool wait_for_status(const Daemon& d, const std::string& id, const std::string& status,
                     std::chrono::milliseconds timeout) {
  return wait_until([&] { return job_status(d, id).at("status") == status; }, timeout);
}

long stored_samples(const Daemon& d, const std::string& id) {
  return d.get("/v1/jobs/" + id + "/series").json().at("count").get<long>();
}

bool wait_until_running(const Daemon& d, const std::string& id, long samples, std::chrono::milliseconds timeout) {
  return wait_until([&] { return job_status(d, id).at("status") == "running" && stored_samples(d, id) >= samples; },
                    timeout);
}

bool wait_for_checkpoint(const Daemon& d, const std::string& id, long step, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const nlohmann::json s = job_status(d, id);
    if (s.at("status") != "running" && s.at("status") != "queued") return false;
    if (s.contains("checkpoint") && s.at("checkpoint").at("step").get<long>() >= step) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

double parse_iso8601(const std::string& s) {
  std::tm tm{};
  int micro = 0;
  REQUIRE(std::sscanf(s.c_str(), "%d-%d-%dT%d:%d:%d.%dZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                      &tm.tm_min, &tm.tm_sec, &micro) == 7);
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return double(timegm(&tm)) + micro * 1e-6;
}

std::string create_token(const std::filesystem::path& data, const std::string& user, bool admin) {
  const std::string command = std::string(GHOSTFLOWD_PATH) + " token create --data '" + data.string() + "' --user " +
                              user + (admin ? " --admin" : "") + " 2>/dev/null";
  FILE* out = ::popen(command.c_str(), "r");
  if (!out) throw std::runtime_error("popen failed");
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, out)) text += buffer;
  const int status = ::pclose(out);
  if (status != 0) throw std::runtime_error("token create failed: " + command);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

int revoke_user(const std::filesystem::path& data, const std::string& user) {
  const std::string command = std::string(GHOSTFLOWD_PATH) + " token revoke --data '" + data.string() + "' --user " +
                              user + " >/dev/null 2>&1";
  return std::system(command.c_str());
}

std::string Client::submit(const json& job, const std::string& query) const {
  const auto r = post("/v1/jobs" + query, job.dump());
  INFO(r.body);
  REQUIRE(r.status == 201);
  return r.json().at("id").get<std::string>();
}

}  // namespace ghostflow::test
