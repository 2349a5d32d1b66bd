#pragma once
// The live line of `ghostflow wait`: where the run is in gd*t, how fast it goes, when it ends.
// On a terminal it is redrawn in place; in a log (CI, a pipe) it becomes a plain line each time
// the status changes or another tenth of the run is done, so logs stay short.
#include "job_view.hpp"

#include <cstdio>
#include <string>

namespace ghostflow::cli {

// "[########------------]  42.0 %  gd*t 0.084/0.2  2150 steps/s  ETA 3.1 s": the ETA while the job
// runs, its wall time once it does not.
std::string progress_text(const ProgressView& p, bool running, int bar_width = 24);
// The status, then progress_text: "running  [####...".
std::string progress_line(const std::string& status, const ProgressView& p, int bar_width = 24);

class ProgressDisplay {
 public:
  // `tty`: redraw in place with '\r' (true when the stream is a terminal).
  ProgressDisplay(std::FILE* out, bool tty) : out_(out), tty_(tty) {}
  ~ProgressDisplay() { finish(); }

  void update(const std::string& status, const ProgressView& p);
  // Ends the in-place line so that what follows starts on a fresh one.
  void finish();

 private:
  std::FILE* out_;
  bool tty_;
  bool line_open_ = false;
  std::string last_status_;
  int last_tenth_ = -1;
};

// Whether `stream` is a terminal (stderr for the progress bar).
bool is_terminal(std::FILE* stream);

}  // namespace ghostflow::cli
