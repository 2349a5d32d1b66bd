#include "data_directory.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace ghostflow::server {

namespace {

namespace fs = std::filesystem;

std::string octal(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", unsigned(mode & 07777));
  return text;
}

// The files a daemon keeps in its data directory (their -wal, -shm and temporaries included):
// none may be a link, and none readable by others.
const char* const data_files[] = {"ghostflow.db",    "ghostflow.db-wal", "ghostflow.db-shm", "fftw.wisdom",
                                  "cost_model.json", "listen.addr",      "listen.addr.tmp",  "ghostflowd.lock"};

// A file or folder of the data directory that is a link is refused; one that others may read is
// narrowed to this user (`mode`: 0600 for files, 0700 for folders).
void check_entry(const fs::path& path, mode_t mode) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;  // not there yet: it will be made 0600 (umask 077)
  if (S_ISLNK(st.st_mode))
    throw std::runtime_error(path.string() + " is a symbolic link; ghostflowd follows none in its data directory "
                             "(remove it: rm " + path.string() + ")");
  if (st.st_uid != ::geteuid())
    throw std::runtime_error(path.string() + " belongs to uid " + std::to_string(st.st_uid) + ", not to this daemon's "
                             "user (uid " + std::to_string(::geteuid()) + "): chown " + std::to_string(::geteuid()) +
                             " " + path.string());
  if ((st.st_mode & 077) == 0) return;
  if (::chmod(path.c_str(), mode) != 0)
    throw std::runtime_error("cannot narrow " + path.string() + " to " + octal(mode) + ": " + std::strerror(errno));
  spdlog::warn("data.permissions_narrowed path={} from={} to={} (other local users could read it)", path.string(),
               octal(st.st_mode), octal(mode));
}

}  // namespace

std::optional<std::string> DataDirectory::ownership_problem(const fs::path& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) return "cannot read " + dir.string() + ": " + std::strerror(errno);
  if (!S_ISDIR(st.st_mode)) return dir.string() + " is not a directory";
  if (st.st_uid != ::geteuid())
    return dir.string() + " belongs to uid " + std::to_string(st.st_uid) + ", not to this daemon's user (uid " +
           std::to_string(::geteuid()) + "); every user's jobs and results are kept there: give the daemon a directory "
           "of its own user, or chown " + std::to_string(::geteuid()) + " " + dir.string();
  if (st.st_mode & 022)
    return dir.string() + " is writable by group or others (mode " + octal(st.st_mode) +
           "), who could replace the store or plant links: chmod 700 " + dir.string();
  return std::nullopt;
}

DataDirectory::DataDirectory(const fs::path& root) {
  std::error_code ec;
  // Made 0700 (the daemon's umask is 077): nobody else lists or reads it.
  fs::create_directories(root, ec);
  if (ec) throw std::runtime_error("cannot create the data directory " + root.string() + ": " + ec.message());
  // Its path resolved once: below it nothing is followed (files/no_follow.hpp, the store's
  // SQLITE_OPEN_NOFOLLOW), so the links of an operator's path (/srv -> /data/srv) are taken here.
  root_ = fs::canonical(root, ec);
  if (ec) throw std::runtime_error("cannot resolve the data directory " + root.string() + ": " + ec.message());
  if (const auto problem = ownership_problem(root_)) throw std::runtime_error("the data directory " + *problem);
  check_entry(root_, 0700);
  for (const char* name : data_files) check_entry(root_ / name, 0600);
  check_entry(snapshots(), 0700);

  const auto lock = root_ / "ghostflowd.lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (lock_fd_ < 0) throw std::runtime_error("cannot open " + lock.string() + ": " + std::strerror(errno));
  // flock is released by the kernel when the process dies, SIGKILL included: no stale locks.
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    throw std::runtime_error("another ghostflowd is using the data directory " + root_.string() +
                             " (stop it, or give this one another --data)");
  }
}

DataDirectory::~DataDirectory() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void DataDirectory::write_listen_address(const std::string& lines) const {
  const auto file = listen_address();
  auto tmp = file;
  tmp += ".tmp";
  // A fresh file, never through a link or into one left behind.
  ::unlink(tmp.c_str());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(errno));
  const std::string line = lines + "\n";
  const bool written = ::write(fd, line.data(), line.size()) == ssize_t(line.size());
  ::close(fd);
  if (!written) throw std::runtime_error("cannot write " + tmp.string());
  // Readable by the clients of this user (the CLI and the tests find the port there).
  fs::rename(tmp, file);
}

void DataDirectory::remove_listen_address() const {
  std::error_code ec;
  std::filesystem::remove(listen_address(), ec);
}

}  // namespace ghostflow::server
