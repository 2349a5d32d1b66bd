#pragma once
// HTTP/1.1 on Boost.Beast: accepts connections on its listeners (TCP endpoints and Unix sockets),
// up to a cap in all and per client (an address over TCP, a uid over a Unix socket; more: 503
// too_many_connections), and serves each as a Session (http_session.hpp). Cheap requests are
// answered on the io_context's thread, heavy ones on a small handler pool. stop() finishes the
// answers in flight before their connections close.
#include "http/api_message.hpp"
#include "http/http_session.hpp"
#include "listen_address.hpp"

#include <boost/asio/io_context.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ghostflow::server {

struct HttpServerSettings {
  SessionSettings session;
  std::size_t max_connections = 256;
  std::size_t max_connections_per_client = 32;  // per address over TCP, per uid over a Unix socket
  int handler_threads = 2;  // the pool that runs heavy requests
  // A Unix socket's file is made 0660 and given this group (nullopt: the daemon's own), so that
  // the operator chooses which local users may connect.
  std::optional<unsigned> socket_group;
};

class HttpServer {
 public:
  // Binds and listens on every address at once (port 0: an ephemeral port, see addresses()). A
  // socket file left by a daemon that died is replaced; one a live daemon listens on is not.
  // Throws std::runtime_error on failure.
  HttpServer(boost::asio::io_context& io, const std::vector<ListenAddress>& addresses,
             const HttpServerSettings& settings, ApiHandlers handlers);
  ~HttpServer();  // joins the handler pool; removes the socket files

  // As bound: "127.0.0.1:43210", "unix:/run/ghostflow/ghostflow.sock", in the order given.
  std::vector<std::string> addresses() const;
  void start();  // accept loops
  // No new connections; idle ones close, the others once their answer is written. The io_context
  // runs out of work when the last one has closed.
  void stop();

  // What the listeners share (connection caps, sessions, the handler pool): http_server.cpp's.
  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace ghostflow::server
