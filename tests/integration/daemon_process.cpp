#include "daemon_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace ghostflow::test {

namespace {

using namespace std::chrono_literals;

constexpr auto start_timeout = 20s;
constexpr auto stop_timeout = 20s;

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                std::chrono::milliseconds interval) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return done();
    std::this_thread::sleep_for(interval);
  }
}

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "ghostflow-it-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

Daemon::Daemon(std::filesystem::path data_dir, std::vector<std::string> extra_args, std::vector<std::string> launcher,
               std::filesystem::path log_file)
    : data_(std::move(data_dir)), log_file_(log_file.empty() ? data_ / "daemon.log" : std::move(log_file)) {
  std::filesystem::create_directories(data_);
  const auto addr_file = data_ / "listen.addr";
  std::filesystem::remove(addr_file);

  std::vector<std::string> args = {GHOSTFLOWD_PATH, "serve", "--listen", "127.0.0.1:0", "--data", data_.string(),
                                   "--log-level", "debug"};
  // One FFTW thread per job unless a test asks otherwise: tests run in parallel on few cores, and
  // oversubscribed OpenMP threads spin instead of working.
  if (std::find(extra_args.begin(), extra_args.end(), "--threads-per-job") == extra_args.end())
    args.insert(args.end(), {"--threads-per-job", "1"});
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  args.insert(args.begin(), launcher.begin(), launcher.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const std::string log_path = log_file_.string();
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    // The child: only async-signal-safe calls until exec. PDEATHSIG: if the test process dies
    // (a crash, Ctrl-C), the kernel kills its daemons too; none is left behind.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
    const int in = ::open("/dev/null", O_RDONLY);
    const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (in < 0 || log < 0) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }

  int status = 0;
  const bool listening = wait_until(
      [&] {
        if (pid_ > 0 && ::waitpid(pid_, &status, WNOHANG) == pid_) pid_ = -1;  // it died
        return pid_ < 0 || std::filesystem::exists(addr_file);
      },
      start_timeout);
  if (!listening || pid_ < 0) {
    if (pid_ > 0) kill_hard();
    throw std::runtime_error("ghostflowd did not start; its log:\n" + log());
  }
  // The first line is the TCP address the harness gave (a test may add a unix: one after it).
  std::string addr = read_file(addr_file);
  addr = addr.substr(0, addr.find('\n'));
  port_ = static_cast<unsigned short>(std::stoi(addr.substr(addr.rfind(':') + 1)));
}

Daemon::~Daemon() {
  if (pid_ > 0) kill_hard();
}

HttpResponse Daemon::get(const std::string& target) const { return http_request(port_, "GET", target); }
HttpResponse Daemon::post(const std::string& target, const std::string& body) const {
  return http_request(port_, "POST", target, body);
}

HttpResponse Daemon::del(const std::string& target) const { return http_request(port_, "DELETE", target); }

void Daemon::terminate() {
  if (pid_ > 0) ::kill(pid_, SIGTERM);
}

bool Daemon::wait_exit(std::chrono::milliseconds timeout, int& status) {
  return wait_until([&] { return ::waitpid(pid_, &status, WNOHANG) == pid_; }, timeout);
}

int Daemon::stop() {
  terminate();
  return wait_exit_status();
}

int Daemon::wait_exit_status() {
  if (pid_ <= 0) return -1;
  int status = 0;
  if (!wait_exit(stop_timeout, status)) {
    kill_hard();
    return -1;
  }
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void Daemon::kill_hard() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
}

std::string Daemon::log() const { return read_file(log_file_); }

}  // namespace ghostflow::test
