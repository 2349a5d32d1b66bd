#include "jobs/external_command.hpp"

#define BOOST_PROCESS_USE_STD_FS
#include <boost/process/args.hpp>
#include <boost/process/child.hpp>
#include <boost/process/extend.hpp>
#include <boost/process/io.hpp>
#include <boost/process/pipe.hpp>
#include <boost/process/search_path.hpp>

#include <csignal>
#include <iterator>

#include <sys/prctl.h>
#include <unistd.h>

namespace ghostflow::server {

CommandOutput run_external(const std::string& program, const std::vector<std::string>& args) {
  namespace bp = boost::process;
  CommandOutput out;
  try {
    bp::ipstream text;
    const pid_t daemon = ::getpid();
    // The command dies with the daemon's thread that waits for it: an sbatch still retrying when
    // the daemon is killed must not queue a job after the next start has looked for it
    // (slurm_executor.cpp's submission mark) and submitted a new one.
    const auto die_with_daemon = bp::extend::on_exec_setup([daemon](auto&) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != daemon) ::_exit(127);  // the daemon died before the line above
    });
    bp::child c(bp::search_path(program), bp::args = args, (bp::std_out & bp::std_err) > text, die_with_daemon);
    out.text.assign(std::istreambuf_iterator<char>(text), std::istreambuf_iterator<char>());
    c.wait();
    out.status = c.exit_code();
  } catch (const std::exception& e) {
    out.text = program + ": " + e.what();
  }
  while (!out.text.empty() && (out.text.back() == '\n' || out.text.back() == ' ')) out.text.pop_back();
  return out;
}

}  // namespace ghostflow::server
