#include "files/disk_space.hpp"

#include <sys/statvfs.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace ghostflow::server {

std::optional<DiskSpace> disk_space(const std::filesystem::path& path) {
  struct statvfs st {};
  if (::statvfs(path.c_str(), &st) != 0) return std::nullopt;
  return DiskSpace{(long long)st.f_bavail * (long long)st.f_frsize, (long long)st.f_blocks * (long long)st.f_frsize};
}

std::string describe_bytes(long long bytes) {
  // Binary units, as the size options read them (512M is 512 MiB).
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB"};
  double v = double(bytes);
  int u = 0;
  while (std::fabs(v) >= 1024 && u < 5) {
    v /= 1024;
    ++u;
  }
  char text[32];
  if (u == 0) std::snprintf(text, sizeof text, "%lld bytes", bytes);
  else std::snprintf(text, sizeof text, v < 10 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return text;
}

}  // namespace ghostflow::server
