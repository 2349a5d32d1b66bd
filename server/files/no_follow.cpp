#include "files/no_follow.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

namespace ghostflow::server {

FileDescriptor& FileDescriptor::operator=(FileDescriptor&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.release();
  }
  return *this;
}

FileDescriptor::~FileDescriptor() {
  if (fd_ >= 0) ::close(fd_);
}

int FileDescriptor::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

namespace {

// One path component: no separators, not "." or ".." (nothing that leaves the directory).
bool is_component(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

}  // namespace

FileDescriptor open_directory(const std::filesystem::path& dir) {
  return FileDescriptor(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
}

FileDescriptor open_directory_in(const FileDescriptor& dir, const std::string& name) {
  if (!dir || !is_component(name)) return {};
  return FileDescriptor(::openat(dir.get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
}

FileDescriptor open_file_in(const FileDescriptor& dir, const std::string& name) {
  if (!dir || !is_component(name)) return {};
  // O_NONBLOCK: a FIFO planted under the name must not block the open (it is refused below).
  FileDescriptor f(::openat(dir.get(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
  struct stat st {};
  if (!f || ::fstat(f.get(), &st) != 0 || !S_ISREG(st.st_mode)) return {};
  return f;
}

std::vector<DirectoryEntry> regular_files_in(const FileDescriptor& dir) {
  std::vector<DirectoryEntry> out;
  if (!dir) return out;
  // fdopendir takes the descriptor it is given: a duplicate, so that `dir` stays open.
  const int fd = ::fcntl(dir.get(), F_DUPFD_CLOEXEC, 0);
  if (fd < 0) return out;
  DIR* d = ::fdopendir(fd);
  if (!d) {
    ::close(fd);
    return out;
  }
  ::rewinddir(d);
  while (const dirent* e = ::readdir(d)) {
    struct stat st {};
    if (::fstatat(dir.get(), e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode)) continue;
    out.push_back({e->d_name, std::uintmax_t(st.st_size)});
  }
  ::closedir(d);
  return out;
}

std::optional<std::uintmax_t> size_of(const FileDescriptor& file) {
  struct stat st {};
  if (!file || ::fstat(file.get(), &st) != 0) return std::nullopt;
  return std::uintmax_t(st.st_size);
}

std::optional<std::string> read_all(const FileDescriptor& file, std::uintmax_t max_bytes) {
  const auto size = size_of(file);
  if (!size || *size > max_bytes) return std::nullopt;
  std::string text;
  text.reserve(*size);
  char buffer[1 << 16];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(file.get(), buffer, sizeof buffer, at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::nullopt;
    if (n == 0) break;
    text.append(buffer, std::size_t(n));
    at += n;
    if (text.size() > max_bytes) return std::nullopt;
  }
  return text;
}

}  // namespace ghostflow::server
