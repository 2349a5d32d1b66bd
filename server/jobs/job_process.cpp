#include "jobs/job_process.hpp"

#include "jobs/frame_relay.hpp"
#include "jobs/job_process_protocol.hpp"
#include "log_text.hpp"

#define BOOST_PROCESS_USE_STD_FS
#include <boost/process/args.hpp>
#include <boost/process/child.hpp>
#include <boost/process/exe.hpp>
#include <boost/process/io.hpp>
#include <boost/process/pipe.hpp>
#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>

namespace ghostflow::server {

namespace {

namespace bp = boost::process;
namespace jp = job_process;
using json = nlohmann::json;

// How long the relay waits for the child's output before it looks at the stop flag again.
constexpr int poll_ms = 100;

std::string ending_of(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "its job process was killed by signal " + std::to_string(sig) + " (" + sigabbrev_np(sig) + ")";
  }
  if (WIFEXITED(status)) return "its job process exited with status " + std::to_string(WEXITSTATUS(status)) + " before it sent a result";
  return "its job process ended before it sent a result";
}

}  // namespace

long long file_size_limit(long long snapshot_bytes) { return std::max(256LL << 20, 4 * snapshot_bytes); }

long long address_space_limit(long long estimate, int threads) {
  constexpr long long GiB = 1LL << 30, MiB = 1LL << 20;
  return 2 * estimate + GiB + (256 * MiB) * std::max(1, threads);
}

JobProcessOutcome run_job_process(const JobProcessRequest& request, StoreSink& sink, const StopFlag& stop) {
  JobProcessOutcome out;
  bp::pipe to_child, from_child;
  // The child closes every descriptor but its standard streams first thing (job_process_command),
  // so that it holds none of the daemon's sockets or database files. (Boost's limit_handles
  // would do it before exec, but in Boost 1.81 it also closes the redirected stdout.)
  // The child checks that its parent is still this daemon (a daemon that is PID 1 in a container
  // cannot be told from a reaper by its pid alone).
  bp::child child(bp::exe = request.executable.string(),
                  bp::args = {"job-process", "--daemon-pid", std::to_string(::getpid())}, bp::std_in < to_child,
                  bp::std_out > from_child);
  out.pid = child.id();
  if (request.started) request.started(out.pid);

  {
    const std::string line = request.request.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
    // A child that died at once closes its stdin: the writes fail (the daemon ignores SIGPIPE,
    // serve_command.cpp), and the relay below sees it end.
    const int fd = to_child.native_sink();
    if (jp::write_all(fd, line)) jp::write_all(fd, request.resume_state);
    to_child.close();
  }

  FrameRelay relay(sink);
  bool signalled = false;
  std::string protocol_error;
  std::vector<char> chunk(1 << 16);
  const int fd = from_child.native_source();
  for (;;) {
    if (stop.requested() && !signalled) {
      ::kill(child.id(), stop.checkpoint_first() ? SIGUSR1 : SIGTERM);
      signalled = true;
    }
    if (relay.store_backlogged()) {  // the store refuses writes: the child waits on its pipe
      ::poll(nullptr, 0, poll_ms);
      continue;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, poll_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;
    const ssize_t n = ::read(fd, chunk.data(), chunk.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its stdout: it has ended
    try {
      relay.feed(chunk.data(), std::size_t(n));
    } catch (const std::exception& e) {
      // A child that sends garbage is broken: it is treated as crashed.
      protocol_error = e.what();
      ::kill(child.id(), SIGKILL);
      break;
    }
  }
  from_child.close();
  child.wait();
  out.result = relay.result();
  if (!protocol_error.empty()) {
    out.result.reset();
    out.what = "its job process sent what the daemon could not read (" + protocol_error + ") and was killed";
  } else if (!out.result) {
    out.what = ending_of(child.native_exit_code());
  }
  return out;
}

}  // namespace ghostflow::server
