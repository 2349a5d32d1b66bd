#pragma once
// Files under the data directory, opened without following symbolic links. The data directory's
// own path is resolved once at start (data_directory.hpp); below it every component is opened with
// O_NOFOLLOW, one at a time (openat), so a link planted anywhere under it (snapshots/7 -> /etc, a
// snapshot -> /etc/shadow) is refused, never served or read.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ghostflow::server {

// An open file descriptor, closed with its owner.
class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(other.release()) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept;
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor();

  int get() const { return fd_; }
  explicit operator bool() const { return fd_ >= 0; }
  int release();

 private:
  int fd_ = -1;
};

// The directory `dir` itself (a link there is refused; its parents are taken as they are).
FileDescriptor open_directory(const std::filesystem::path& dir);
// The directory `name` (one component) inside `dir`; empty for a link, a file or nothing.
FileDescriptor open_directory_in(const FileDescriptor& dir, const std::string& name);
// The regular file `name` inside `dir`, for reading; empty for a link, a directory, a device or
// nothing.
FileDescriptor open_file_in(const FileDescriptor& dir, const std::string& name);

struct DirectoryEntry {
  std::string name;
  std::uintmax_t bytes = 0;
};
// The regular files inside `dir` (links and everything else left out), unsorted.
std::vector<DirectoryEntry> regular_files_in(const FileDescriptor& dir);

// The whole of an open file, or nullopt when it is larger than `max_bytes` or cannot be read.
std::optional<std::string> read_all(const FileDescriptor& file, std::uintmax_t max_bytes);
// Its size now, or nullopt.
std::optional<std::uintmax_t> size_of(const FileDescriptor& file);

}  // namespace ghostflow::server
