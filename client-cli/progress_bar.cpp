#include "progress_bar.hpp"

#include "text_format.hpp"

#include <algorithm>
#include <cmath>
#include <unistd.h>

namespace ghostflow::cli {

std::string progress_text(const ProgressView& p, bool running, int bar_width) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
  std::string text;
  const auto sep = [&text] { if (!text.empty()) text.append("  "); };
  if (p.fraction) {
    const double f = std::clamp(*p.fraction, 0.0, 1.0);
    const int filled = static_cast<int>(std::lround(f * bar_width));
    text.append("[").append(filled, '#').append(bar_width - filled, '-').append("]  ").append(format_percent(f));
  }
  if (p.t) {
    sep();
    // The companion's time once the job's own run is done: the job's stays at its end.
    if (p.companion_t) text.append("companion ");
    text.append("gd*t ").append(format_number(p.companion_t ? *p.companion_t : *p.t));
    if (p.end) text.append("/").append(format_number(*p.end));
  }
  if (p.steps_per_s) {
    sep();
    text.append(format_number(*p.steps_per_s, 3)).append(" steps/s");
  }
  if (p.eta_s && running) {
    sep();
    text.append("ETA ").append(format_duration(*p.eta_s));
  } else if (p.wall_s) {
    sep();
    text.append(format_duration(*p.wall_s));
  }
  return text;
}

std::string progress_line(const std::string& status, const ProgressView& p, int bar_width) {
  std::string line = status.empty() ? "?" : status;
  const std::string text = progress_text(p, status == "running", bar_width);
  if (!text.empty()) line.append("  ").append(text);
  return line;
}

void ProgressDisplay::update(const std::string& status, const ProgressView& p) {
  const std::string line = progress_line(status, p);
  if (tty_) {
    // \r back to column 0, draw, ESC[K clears what a longer previous line left behind.
    std::fprintf(out_, "\r%s\x1b[K", line.c_str());
    std::fflush(out_);
    line_open_ = true;
    return;
  }
  const int tenth = p.fraction ? static_cast<int>(std::floor(std::clamp(*p.fraction, 0.0, 1.0) * 10)) : -1;
  if (status == last_status_ && tenth == last_tenth_) return;
  last_status_ = status;
  last_tenth_ = tenth;
  std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
}

void ProgressDisplay::finish() {
  if (!line_open_) return;
  std::fputc('\n', out_);
  std::fflush(out_);
  line_open_ = false;
}

bool is_terminal(std::FILE* stream) { return ::isatty(::fileno(stream)) == 1; }

}  // namespace ghostflow::cli
