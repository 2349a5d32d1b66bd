// Structured as Beast's example/http/server/async: a listener that accepts and hands each socket
// to a session; the session reads a request, calls the handler, writes the response, repeats.
#include "http/http_server.hpp"

#include "wire/error_codes.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <array>
#include <chrono>
#include <optional>
#include <stdexcept>

namespace ghostflow::server {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

// A client has this long to send each request (headers and body).
constexpr auto read_timeout = std::chrono::seconds(30);
constexpr auto write_timeout = std::chrono::seconds(30);
// After a 413 we read and discard what the client is still sending, at most this much and this
// long, so that closing the socket does not reset the connection before it reads the 413.
constexpr std::size_t drain_limit = 64u << 20;
constexpr auto drain_timeout = std::chrono::seconds(5);

std::string error_body(const std::string& code, const std::string& message) {
  return nlohmann::json{{"error", {{"code", code}, {"message", message}, {"path", ""}}}}.dump(
      -1, ' ', false, nlohmann::json::error_handler_t::replace);
}

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket&& socket, std::size_t body_limit, std::shared_ptr<const ApiHandler> handler)
      : stream_(std::move(socket)), body_limit_(body_limit), handler_(std::move(handler)) {}

  void run() {
    // Start on the session's strand: every handler of this connection runs in order.
    net::dispatch(stream_.get_executor(), beast::bind_front_handler(&Session::do_read, shared_from_this()));
  }

 private:
  void do_read() {
    parser_.emplace();
    parser_->body_limit(body_limit_);
    stream_.expires_after(read_timeout);
    // The header first: a client that sent "Expect: 100-continue" (curl does for bodies over
    // 1 KiB) waits for our go-ahead, and an oversized Content-Length is refused before the body.
    http::async_read_header(stream_, buffer_, *parser_, beast::bind_front_handler(&Session::on_header, shared_from_this()));
  }

  void on_header(beast::error_code ec, std::size_t) {
    if (ec) return on_read_error(ec);
    const auto expect = parser_->get()[http::field::expect];
    if (beast::iequals(expect, "100-continue")) {
      continue_.emplace(http::status::continue_, parser_->get().version());
      stream_.expires_after(write_timeout);
      return http::async_write(stream_, *continue_, beast::bind_front_handler(&Session::on_continue, shared_from_this()));
    }
    read_body();
  }

  void on_continue(beast::error_code ec, std::size_t) {
    if (ec) return;
    read_body();
  }

  void read_body() {
    stream_.expires_after(read_timeout);
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&Session::on_read, shared_from_this()));
  }

  void on_read_error(beast::error_code ec) {
    // This means they closed the connection.
    if (ec == http::error::end_of_stream) return do_close();
    if (ec == http::error::body_limit) return refuse_too_large();
    if (ec != beast::error::timeout && ec != net::error::operation_aborted)
      spdlog::debug("http.read_failed error=\"{}\"", ec.message());
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) return on_read_error(ec);
    auto req = parser_->release();
    ApiRequest request{std::string(req.method_string()), std::string(req.target()), std::move(req.body())};
    ApiResponse response;
    try {
      response = (*handler_)(request);
    } catch (const std::exception& e) {
      // A bug or a resource failure, not the client's doing: the detail goes to the log, the
      // client gets our shape without a library's text.
      spdlog::error("http.handler_failed method={} target={} error=\"{}\"", request.method, request.target, e.what());
      response = {wire::http_status_of("internal_error"), "application/json",
                  error_body("internal_error", "the daemon failed to answer this request; its log has the details"), {}};
    }
    spdlog::debug("http.request method={} target={} status={}", request.method, request.target, response.status);
    send(std::move(response), req.version(), req.keep_alive());
  }

  void send(ApiResponse r, unsigned version, bool keep_alive) {
    res_ = {};
    res_.version(version);
    res_.result(static_cast<http::status>(r.status));
    res_.set(http::field::server, "ghostflowd");
    res_.set(http::field::content_type, r.content_type);
    for (const auto& [name, value] : r.headers) res_.set(name, value);
    res_.keep_alive(keep_alive);
    res_.body() = std::move(r.body);
    res_.prepare_payload();
    stream_.expires_after(write_timeout);
    http::async_write(stream_, res_, beast::bind_front_handler(&Session::on_write, shared_from_this(), keep_alive));
  }

  void on_write(bool keep_alive, beast::error_code ec, std::size_t) {
    if (ec) return;
    if (draining_) return drain();
    // The response said "Connection: close": close it.
    if (!keep_alive) return do_close();
    do_read();
  }

  void refuse_too_large() {
    draining_ = true;
    const auto& req = parser_->get();
    send({wire::http_status_of("body_too_large"), "application/json",
          error_body("body_too_large", "the request body exceeds the limit of " + std::to_string(body_limit_) +
                                           " bytes (--max-body); the limit applies to every request"),
          {}},
         req.version(), false);
  }

  // Reads and discards the rest of an oversized upload, then closes.
  void drain() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.expires_after(drain_timeout);
    read_and_discard();
  }

  void read_and_discard() {
    stream_.async_read_some(net::buffer(scratch_), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      self->drained_ += n;
      if (ec || self->drained_ > drain_limit) return self->stream_.close();
      self->read_and_discard();
    });
  }

  void do_close() {
    // Send a TCP shutdown; the socket closes when the last handler releases the session.
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::size_t body_limit_;
  std::shared_ptr<const ApiHandler> handler_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::optional<http::response<http::empty_body>> continue_;
  http::response<http::string_body> res_;
  bool draining_ = false;
  std::size_t drained_ = 0;
  std::array<char, 64 * 1024> scratch_;
};

}  // namespace

struct HttpServer::State : std::enable_shared_from_this<HttpServer::State> {
  State(net::io_context& io, std::size_t limit, ApiHandler h)
      : io(io), acceptor(net::make_strand(io)), body_limit(limit), handler(std::make_shared<const ApiHandler>(std::move(h))) {}

  void do_accept() {
    acceptor.async_accept(net::make_strand(io), beast::bind_front_handler(&State::on_accept, shared_from_this()));
  }

  void on_accept(beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted || !acceptor.is_open()) return;  // stop() closed the acceptor
    if (ec)
      spdlog::warn("http.accept_failed error=\"{}\"", ec.message());
    else
      std::make_shared<Session>(std::move(socket), body_limit, handler)->run();
    do_accept();
  }

  net::io_context& io;
  tcp::acceptor acceptor;
  std::size_t body_limit;
  std::shared_ptr<const ApiHandler> handler;
};

HttpServer::HttpServer(net::io_context& io, const tcp::endpoint& endpoint, std::size_t body_limit, ApiHandler handler)
    : state_(std::make_shared<State>(io, body_limit, std::move(handler))) {
  auto& a = state_->acceptor;
  try {
    a.open(endpoint.protocol());
    // A restart may bind the port again while the old connections are in TIME_WAIT.
    a.set_option(net::socket_base::reuse_address(true));
    a.bind(endpoint);
    a.listen(net::socket_base::max_listen_connections);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot listen on " + endpoint.address().to_string() + ":" +
                             std::to_string(endpoint.port()) + ": " + e.code().message());
  }
}

HttpServer::~HttpServer() = default;

tcp::endpoint HttpServer::local_endpoint() const { return state_->acceptor.local_endpoint(); }

void HttpServer::start() { state_->do_accept(); }

void HttpServer::stop() {
  // Posted to the acceptor's strand: close must not race the accept handler.
  net::post(state_->acceptor.get_executor(), [s = state_] {
    beast::error_code ec;
    s->acceptor.close(ec);
  });
}

}  // namespace ghostflow::server
