#pragma once
// --listen HOST:PORT -> an endpoint ("127.0.0.1:8787", "0.0.0.0:8787", "[::1]:0", "localhost:8787";
// port 0 asks the kernel for a free port), and back to text for <data>/listen.addr and the log.
#include <boost/asio/ip/tcp.hpp>

#include <string>

namespace ghostflow::server {

// Throws std::invalid_argument with a message naming the expected form.
boost::asio::ip::tcp::endpoint resolve_listen_address(const std::string& host_port);
std::string to_text(const boost::asio::ip::tcp::endpoint& e);

}  // namespace ghostflow::server
