#pragma once
// Runs a program found on PATH (sbatch, scontrol, scancel) to its end and keeps what it printed.
// The program is killed if the daemon dies first (PR_SET_PDEATHSIG).
#include <string>
#include <vector>

namespace ghostflow::server {

struct CommandOutput {
  int status = -1;   // its exit status; -1 when it could not be started
  std::string text;  // stdout and stderr together, trailing newlines and spaces cut
};

CommandOutput run_external(const std::string& program, const std::vector<std::string>& args);

}  // namespace ghostflow::server
