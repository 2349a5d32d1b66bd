#include "store/unix_time.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

namespace ghostflow::server {

double unix_now() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

std::string iso8601(double unix_seconds) {
  // Whole microseconds first, so that .9999996 rounds into the next second, not to ".1000000".
  const long long us = std::llround(unix_seconds * 1e6);
  const std::time_t secs = std::time_t(us / 1000000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%06lldZ", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, us % 1000000);
  return buf;
}

}  // namespace ghostflow::server
