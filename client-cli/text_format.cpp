#include "text_format.hpp"

#include <cmath>
#include <cstdio>

namespace ghostflow::cli {

std::string format_number(double v, int significant) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string format_count(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

std::string format_percent(double fraction, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f %%", decimals, 100 * fraction);
  return buf;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  char buf[32];
  if (seconds < 10) {
    std::snprintf(buf, sizeof buf, "%.2g s", seconds);
    return buf;
  }
  if (seconds < 60) {
    std::snprintf(buf, sizeof buf, "%.0f s", seconds);
    return buf;
  }
  const long s = std::lround(seconds);
  if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

std::string format_seconds(double seconds) {
  char buf[32];
  if (std::isfinite(seconds) && std::abs(seconds) >= 1000) std::snprintf(buf, sizeof buf, "%.0f", seconds);
  else std::snprintf(buf, sizeof buf, "%.3g", seconds);
  return buf;
}

}  // namespace ghostflow::cli
