#pragma once
// How much room the filesystem of a path has (statvfs): what an unprivileged process may still
// write, and the whole.
#include <filesystem>
#include <optional>
#include <string>

namespace ghostflow::server {

struct DiskSpace {
  long long available_bytes = 0;  // free to this user (f_bavail)
  long long size_bytes = 0;
};

std::optional<DiskSpace> disk_space(const std::filesystem::path& path);

// "1.5 GiB", "730 MiB", "12 KiB": a size for a message (binary units, as the size options take).
std::string describe_bytes(long long bytes);

}  // namespace ghostflow::server
