#pragma once
// One client connection, as in Beast's example/http/server/async: read a request, answer it,
// repeat while the client keeps the connection alive. Every read and write has a timeout, so an
// idle or stalled client cannot hold the connection (and its slot) for ever: 5 s to send a
// request's headers (an idle keep-alive connection closes then), 30 s for its body and for each
// answer.
#include "http/api_message.hpp"
#include "http/connection_limits.hpp"
#include "http/reply_budget.hpp"

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/local/stream_protocol.hpp>

#include <memory>
#include <optional>

namespace ghostflow::server {

struct SessionSettings {
  std::size_t body_limit = 1 << 20;     // larger bodies: 413 body_too_large
  std::size_t header_limit = 16 << 10;  // a longer request line plus headers: 431 headers_too_large
  bool loopback_only = false;           // listening on loopback: foreign Host names are refused
  // What heavy answers may hold in memory, all connections together (empty: no bound).
  std::shared_ptr<ReplyBudget> reply_budget;
};

// A connection, over TCP or a Unix socket (the same HTTP either way).
class Session {
 public:
  virtual ~Session() = default;
  virtual void start() = 0;
  virtual void start_refusing(ApiResponse refusal) = 0;
  virtual void stop() = 0;
};

// Creates a session for an admitted connection; run() starts it on the socket's strand.
// `handler_pool` runs the handlers of heavy requests.
std::shared_ptr<Session> make_session(boost::asio::ip::tcp::socket&& socket, const SessionSettings& settings,
                                      std::shared_ptr<const ApiHandlers> handlers,
                                      boost::asio::any_io_executor handler_pool, ConnectionSlot slot);
// A Unix-socket connection from `peer`, whose uid every request carries (ApiRequest::local_peer).
std::shared_ptr<Session> make_session(boost::asio::local::stream_protocol::socket&& socket,
                                      const SessionSettings& settings, std::shared_ptr<const ApiHandlers> handlers,
                                      boost::asio::any_io_executor handler_pool, ConnectionSlot slot, LocalPeer peer);
void run(const std::shared_ptr<Session>& session);
// Answers `refusal` at once (without reading a request), then closes the connection.
void refuse(const std::shared_ptr<Session>& session, ApiResponse refusal);
// For a clean shutdown: a connection waiting for its next request closes now; one whose request
// is being answered closes once the answer is written.
void finish_and_close(const std::shared_ptr<Session>& session);

// Our error shape, for the refusals that the transport makes itself (413, 431, 503, 500).
ApiResponse transport_error(const std::string& code, const std::string& message);

}  // namespace ghostflow::server
