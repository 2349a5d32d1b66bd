// --listen unix:PATH: the users of this machine reach the daemon over a Unix socket, each known by
// the uid the kernel names (SO_PEERCRED), with no token: their own jobs, their own quotas and
// connection cap; the daemon's own account (and root) is an admin. The socket file is 0660 with the
// operator's group. Other local users are played by `nobody`, in a child process.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;
namespace fs = std::filesystem;
namespace net = boost::asio;

namespace {

constexpr unsigned nobody = 65534;  // Debian's nobody and nogroup

// A daemon with a Unix socket (and its TCP port, for the harness), in a folder `nobody` may
// traverse to reach the socket.
struct SocketDaemon {
  explicit SocketDaemon(std::vector<std::string> extra = {}) : socket((dir.path() / "run" / "ghostflow.sock").string()) {
    fs::permissions(dir.path(), fs::perms(0711));
    extra.insert(extra.end(), {"--listen", "unix:" + socket, "--socket-group", "nogroup"});
    d = std::make_unique<Daemon>(dir.path() / "data", extra);
  }
  HttpResponse get(const std::string& target) const { return http_request_unix(socket, "GET", target); }
  HttpResponse post(const std::string& target, const std::string& body) const {
    return http_request_unix(socket, "POST", target, body);
  }
  TempDir dir;
  std::string socket;
  std::unique_ptr<Daemon> d;
};

// Runs `requests` as the user `nobody` (a child process that gives up root) and returns what it
// wrote: one line per request, "STATUS BODY".
std::vector<std::string> as_nobody(const std::function<std::vector<std::string>()>& requests) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::close(fds[0]);
    if (::setgid(nobody) != 0 || ::setuid(nobody) != 0) ::_exit(3);
    std::string out;
    try {
      for (const auto& line : requests()) out += line + "\n";
    } catch (const std::exception& e) {
      out += std::string("0 ") + e.what() + "\n";
    }
    const bool written = ::write(fds[1], out.data(), out.size()) == ssize_t(out.size());
    ::_exit(written ? 0 : 4);
  }
  ::close(fds[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, std::size_t(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  std::vector<std::string> lines;
  for (std::size_t at = 0, end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
    lines.push_back(text.substr(at, end - at));
  return lines;
}

std::string line_of(const HttpResponse& r) { return std::to_string(r.status) + " " + r.body; }
int status_of(const std::string& line) { return std::stoi(line.substr(0, line.find(' '))); }
json body_of(const std::string& line) { return json::parse(line.substr(line.find(' ') + 1)); }

bool can_play_nobody() { return ::geteuid() == 0; }

}  // namespace

TEST_CASE("over the Unix socket each local user is their uid's, with no token: their own jobs, and root sees all",
          "[integration]") {
  if (!can_play_nobody()) {
    WARN("skipped: playing another local user (nobody) needs root");
    return;
  }
  SocketDaemon s;
  struct stat st {};
  REQUIRE(::stat(s.socket.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0660);
  CHECK(st.st_gid == nobody);

  const json me = s.get("/v1/users/me").json();
  CHECK(me.at("user") == "root");
  CHECK(me.at("admin") == true);
  const auto mine = s.post("/v1/jobs", tiny_job(0.02, "roots").dump());
  REQUIRE(mine.status == 201);
  const std::string root_job = mine.json().at("id");

  const std::string socket = s.socket;
  const auto lines = as_nobody([&] {
    return std::vector<std::string>{line_of(http_request_unix(socket, "GET", "/v1/users/me")),
                                    line_of(http_request_unix(socket, "POST", "/v1/jobs", tiny_job(0.02, "theirs").dump())),
                                    line_of(http_request_unix(socket, "GET", "/v1/jobs/" + root_job)),
                                    line_of(http_request_unix(socket, "GET", "/v1/jobs"))};
  });
  REQUIRE(lines.size() == 4);
  INFO(lines[0] << "\n" << lines[1] << "\n" << lines[2] << "\n" << lines[3]);
  CHECK(body_of(lines[0]).at("user") == "nobody");
  CHECK(body_of(lines[0]).at("admin") == false);
  CHECK(body_of(lines[0]).at("quotas").at("max_jobs") == 256);  // a user's quotas bind them
  REQUIRE(status_of(lines[1]) == 201);
  const std::string their_job = body_of(lines[1]).at("id");
  CHECK(status_of(lines[2]) == 404);  // root's job: as if it did not exist
  CHECK(body_of(lines[3]).at("total") == 1);  // their own only

  // Root, the daemon's own account, sees both, and whose each is.
  CHECK(s.get("/v1/jobs/" + their_job).json().at("owner") == "nobody");
  CHECK(s.get("/v1/jobs").json().at("total") == 2);
}

TEST_CASE("with the default caps, one uid holding every connection it may have leaves another uid served",
          "[integration]") {
  if (!can_play_nobody()) {
    WARN("skipped: playing another local user (nobody) needs root");
    return;
  }
  SocketDaemon s;
  net::io_context io;
  std::vector<std::unique_ptr<net::local::stream_protocol::socket>> held;
  // The default per-client cap is 32; the daemon accepts in order, so these are all counted
  // before the next.
  for (int i = 0; i < 32; ++i) {
    held.push_back(std::make_unique<net::local::stream_protocol::socket>(io));
    held.back()->connect(net::local::stream_protocol::endpoint(s.socket));
  }
  const auto refused = s.get("/v1/health");
  INFO(refused.body);
  CHECK(refused.status == 503);
  CHECK(refused.json().at("error").at("code") == "too_many_connections");
  CHECK(refused.json().at("error").at("message").get<std::string>().find("uid 0") != std::string::npos);

  const std::string socket = s.socket;
  const auto lines = as_nobody([&] { return std::vector<std::string>{line_of(http_request_unix(socket, "GET", "/v1/users/me"))}; });
  REQUIRE(lines.size() == 1);
  INFO(lines[0]);
  CHECK(status_of(lines[0]) == 200);
  CHECK(body_of(lines[0]).at("user") == "nobody");
}

TEST_CASE("100 local clients polling over the Unix socket while a job runs are all served", "[load]") {
  SocketDaemon s({"--workers", "1", "--max-connections-per-client", "128"});
  const auto r = s.post("/v1/jobs", tiny_job(40, "busy").dump());
  REQUIRE(r.status == 201);
  const std::string id = r.json().at("id");
  REQUIRE(wait_until([&] { return s.get("/v1/jobs/" + id).json().at("status") == "running"; }, 60s));

  std::mutex m;
  std::vector<double> latencies;
  std::atomic<int> refused{0}, failed{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < 100; ++c)
    clients.emplace_back([&] {
      for (int k = 0; k < 90; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        try {
          const auto answer = http_request_unix(s.socket, "GET", "/v1/jobs/" + id);
          const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
          if (answer.status == 503) ++refused;
          else if (answer.status != 200) ++failed;
          std::lock_guard lock(m);
          latencies.push_back(ms);
        } catch (const std::exception&) {
          ++failed;
        }
      }
    });
  for (auto& t : clients) t.join();
  std::sort(latencies.begin(), latencies.end());
  const auto at = [&](double q) { return latencies[std::size_t(q * double(latencies.size() - 1))]; };
  WARN("100 clients x 90 requests over the Unix socket: p50 " << at(0.5) << " ms, p99 " << at(0.99) << " ms, max "
                                                               << latencies.back() << " ms");
  CHECK(refused == 0);
  CHECK(failed == 0);
  CHECK(latencies.size() == 9000);
}
