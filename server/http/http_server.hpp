#pragma once
// HTTP/1.1 on Boost.Beast: accepts connections on one endpoint and, for each request, calls the
// ApiHandler on the io_context's thread. Requests whose body exceeds `body_limit` get 413 without
// reaching the handler; every read has a timeout, so an idle or stalled client cannot hold a
// connection forever.
#include "http/api_message.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include <memory>

namespace ghostflow::server {

class HttpServer {
 public:
  // Binds and listens at once (port 0: an ephemeral port, see local_endpoint()). Throws on failure.
  HttpServer(boost::asio::io_context& io, const boost::asio::ip::tcp::endpoint& endpoint, std::size_t body_limit,
             ApiHandler handler);
  ~HttpServer();

  boost::asio::ip::tcp::endpoint local_endpoint() const;
  void start();  // accept loop
  void stop();   // no new connections; those open finish their current request

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace ghostflow::server
