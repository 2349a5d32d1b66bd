#pragma once
// --listen values: HOST:PORT for TCP ("127.0.0.1:8787", "0.0.0.0:8787", "[::1]:0",
// "localhost:8787"; port 0 asks the kernel for a free port) or unix:PATH for a Unix socket
// ("unix:/run/ghostflow/ghostflow.sock", for the users of this machine: each is known by their uid,
// no token needed). And back to text for <data>/listen.addr and the log.
#include <boost/asio/ip/tcp.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace ghostflow::server {

struct ListenAddress {
  std::optional<boost::asio::ip::tcp::endpoint> tcp;  // HOST:PORT
  std::filesystem::path socket;                      // unix:PATH (absolute)
  bool is_socket() const { return !tcp; }
};

// Throws std::invalid_argument with a message naming the expected forms.
ListenAddress parse_listen_address(const std::string& text);
std::string to_text(const boost::asio::ip::tcp::endpoint& e);
std::string to_text(const ListenAddress& a);

}  // namespace ghostflow::server
