#include "data_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace ghostflow::server {

DataDirectory::DataDirectory(std::filesystem::path root) : root_(std::move(root)) {
  std::error_code ec;
  std::filesystem::create_directories(root_, ec);
  if (ec) throw std::runtime_error("cannot create the data directory " + root_.string() + ": " + ec.message());
  const auto lock = root_ / "ghostflowd.lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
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

void DataDirectory::write_listen_address(const std::string& host_port) const {
  const auto file = listen_address();
  auto tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp);
    out << host_port << "\n";
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

void DataDirectory::remove_listen_address() const {
  std::error_code ec;
  std::filesystem::remove(listen_address(), ec);
}

}  // namespace ghostflow::server
