#include "http/http_session.hpp"

#include "http/request_origin.hpp"
#include "log_text.hpp"
#include "wire/error_codes.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <fcntl.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <utility>

namespace ghostflow::server {

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
// A client has this long to send a request's line and headers (a connection kept alive for the
// next request waits this long for it, then closes: idle connections do not hold slots), then this
// long for its body, and to take each response.
constexpr auto header_timeout = std::chrono::seconds(5);
constexpr auto read_timeout = std::chrono::seconds(30);
constexpr auto write_timeout = std::chrono::seconds(30);
// After a refusal (413, 431, 503) we read and discard what the client is still sending, at most
// this much and this long, so that closing the socket does not reset the connection before the
// client reads the refusal.
constexpr std::size_t drain_limit = 64u << 20;
constexpr auto drain_timeout = std::chrono::seconds(5);

// A handler that throws is a bug or a resource failure, not the client's doing: the detail goes
// to the log, the client gets our shape without a library's text.
ApiResponse call_handler(const ApiHandler& handler, const ApiRequest& request) {
  try {
    return handler(request);
  } catch (const std::exception& e) {
    spdlog::error("http.handler_failed method={} target={} error={}", log_quoted(request.method),
                  log_quoted(request.target), log_quoted(e.what()));
    return transport_error("internal_error", "the daemon failed to answer this request; its log has the details");
  }
}

// A heavy answer waits this long for room in the reply budget before it is refused.
constexpr auto reply_wait = std::chrono::seconds(10);

ApiResponse server_busy(const ReplyBudget& budget) {
  auto r = transport_error("server_busy", "the daemon holds " + std::to_string(budget.held() >> 20) +
                                              " MiB of answers its clients have not taken yet, its limit (--max-reply-memory " +
                                              std::to_string(budget.limit() >> 20) + " MiB); retry in a moment");
  r.headers.emplace_back("Retry-After", "2");
  return r;
}

}  // namespace

ApiResponse transport_error(const std::string& code, const std::string& message) {
  return {wire::http_status_of(code), "application/json",
          nlohmann::json{{"error", {{"code", code}, {"message", message}, {"path", ""}}}}.dump(
              -1, ' ', false, nlohmann::json::error_handler_t::replace),
          {}};
}

// Over TCP (net::ip::tcp) or a Unix socket (net::local::stream_protocol).
template <class Protocol>
class StreamSession : public Session, public std::enable_shared_from_this<StreamSession<Protocol>> {
  using Socket = typename Protocol::socket;
  using std::enable_shared_from_this<StreamSession<Protocol>>::shared_from_this;

 public:
  StreamSession(Socket&& socket, const SessionSettings& settings, std::shared_ptr<const ApiHandlers> handlers,
                net::any_io_executor pool, ConnectionSlot slot, std::optional<LocalPeer> peer)
      : stream_(std::move(socket)),
        settings_(settings),
        handlers_(std::move(handlers)),
        pool_(std::move(pool)),
        slot_(std::move(slot)),
        peer_(std::move(peer)) {}

  void start() override {
    // On the session's strand: every handler of this connection runs in order.
    net::dispatch(stream_.get_executor(), beast::bind_front_handler(&StreamSession::do_read, shared_from_this()));
  }

  void start_refusing(ApiResponse refusal) override {
    net::dispatch(stream_.get_executor(), [self = shared_from_this(), r = std::move(refusal)]() mutable {
      self->draining_ = true;
      self->send(std::move(r), 11, false);
    });
  }

  void stop() override {
    net::dispatch(stream_.get_executor(), [self = shared_from_this()] {
      self->stopping_ = true;
      // Waiting for a request (or part of one): nothing is in flight, close now. A request being
      // answered keeps its connection until the answer is written (send() then says close).
      if (!self->answering_ && !self->draining_) self->stream_.close();
    });
  }

 private:
  void do_read() {
    if (stopping_) return do_close();
    parser_.emplace();
    parser_->body_limit(settings_.body_limit);
    parser_->header_limit(std::uint32_t(settings_.header_limit));
    stream_.expires_after(header_timeout);
    // The header first: a client that sent "Expect: 100-continue" (curl does for bodies over
    // 1 KiB) waits for our go-ahead, and an oversized Content-Length is refused before the body.
    http::async_read_header(stream_, buffer_, *parser_,
                            beast::bind_front_handler(&StreamSession::on_header, shared_from_this()));
  }

  void on_header(beast::error_code ec, std::size_t) {
    if (ec) return on_read_error(ec);
    // Web pages are refused before the body is read (request_origin.hpp says why).
    const auto& head = parser_->get();
    // The parser reads any "HTTP/d.d"; this daemon speaks 1.0 and 1.1.
    if (head.version() != 10 && head.version() != 11)
      return refuse_and_drain("malformed_request", "the request is not HTTP/1.0 or HTTP/1.1");
    // RFC 9112, 3.2: an HTTP/1.1 request has exactly one Host (the origin check reads it).
    if (const auto hosts = head.count(http::field::host); hosts > 1 || (hosts == 0 && head.version() == 11))
      return refuse_and_drain("malformed_request", hosts ? "the request has more than one Host header"
                                                         : "the request has no Host header (HTTP/1.1 needs one)");
    if (auto refusal = refuse_foreign_request(head[http::field::host], head[http::field::origin], settings_.loopback_only))
      return refuse_and_drain(refusal->code, refusal->message);
    const auto expect = parser_->get()[http::field::expect];
    if (beast::iequals(expect, "100-continue")) {
      continue_.emplace(http::status::continue_, parser_->get().version());
      stream_.expires_after(write_timeout);
      return http::async_write(stream_, *continue_, beast::bind_front_handler(&StreamSession::on_continue, shared_from_this()));
    }
    read_body();
  }

  void on_continue(beast::error_code ec, std::size_t) {
    if (ec) return;
    read_body();
  }

  void read_body() {
    stream_.expires_after(read_timeout);
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&StreamSession::on_read, shared_from_this()));
  }

  void on_read_error(beast::error_code ec) {
    // This means they closed the connection.
    if (ec == http::error::end_of_stream) return do_close();
    if (ec == http::error::body_limit)
      return refuse_and_drain("body_too_large", "the request body exceeds the limit of " +
                                                    std::to_string(settings_.body_limit) +
                                                    " bytes (--max-body); the limit applies to every request");
    if (ec == http::error::header_limit)
      return refuse_and_drain("headers_too_large", "the request line and headers exceed the limit of " +
                                                       std::to_string(settings_.header_limit) + " bytes");
    if (const auto what = malformed(ec)) return refuse_and_drain("malformed_request", "the request " + *what);
    if (ec != beast::error::timeout && ec != net::error::operation_aborted)
      spdlog::debug("http.read_failed error={}", log_quoted(ec.message()));
  }

  // What is wrong with a request the HTTP parser refused, in our words (RFC 9112: a server
  // answers an invalid message with 400 before it closes); nullopt for what is not the client's
  // message (a closed or timed-out connection).
  static std::optional<std::string> malformed(const beast::error_code& ec) {
    if (ec.category() != http::make_error_code(http::error::bad_method).category()) return std::nullopt;
    switch (static_cast<http::error>(ec.value())) {
      case http::error::bad_content_length:
      case http::error::multiple_content_length: return "has an invalid or repeated Content-Length";
      case http::error::bad_transfer_encoding: return "has an invalid Transfer-Encoding";
      case http::error::bad_chunk:
      case http::error::bad_chunk_extension: return "has an invalid chunked body";
      case http::error::bad_version: return "is not HTTP/1.0 or HTTP/1.1";
      case http::error::bad_method:
      case http::error::bad_target:
      case http::error::bad_line_ending: return "line is not 'METHOD /target HTTP/1.1'";
      case http::error::bad_field:
      case http::error::bad_value:
      case http::error::bad_obs_fold: return "has an invalid header";
      default: return std::nullopt;  // partial_message (the client went away), limits, ...
    }
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) return on_read_error(ec);
    auto req = parser_->release();
    version_ = req.version();
    keep_alive_ = req.keep_alive();
    answering_ = true;
    // HEAD is GET without the body (RFC 9110): the same handler, the same headers (probes ask it).
    head_only_ = req.method() == http::verb::head;
    auto request = std::make_shared<ApiRequest>(
        ApiRequest{head_only_ ? std::string("GET") : std::string(req.method_string()), std::string(req.target()),
                   std::move(req.body()), std::string(req[http::field::authorization]),
                   std::string(req[http::field::if_none_match]), peer_});
    if (!handlers_->is_heavy(*request)) return answer(*request, call_handler(handlers_->on_io_thread, *request));
    // Off the I/O thread; the answer comes back to this connection's strand. The work guard keeps
    // the io_context running meanwhile: at shutdown it runs only until the answers in flight are
    // written, and this one is in flight.
    // The pool's lambda hands its reference to the session on to the strand (moved, not copied):
    // the last reference then always dies on the strand, so the session's socket and timer are
    // never destroyed on a pool thread beside a pending handler.
    net::post(pool_, [self = shared_from_this(), request, work = net::make_work_guard(stream_.get_executor())]() mutable {
      auto response = call_handler(self->handlers_->on_pool, *request);
      // Its bytes count against the reply budget until the client has taken them.
      std::optional<ReplyBudget::Hold> hold;
      if (const auto& budget = self->settings_.reply_budget) {
        hold = budget->reserve(response.body.size(), reply_wait);
        if (!hold) response = server_busy(*budget);
      }
      auto ex = self->stream_.get_executor();
      net::post(ex, [self = std::move(self), request, r = std::move(response), h = std::move(hold)]() mutable {
        self->hold_ = std::move(h);
        self->answer(*request, std::move(r));
      });
    });
  }

  void answer(const ApiRequest& request, ApiResponse response) {
    spdlog::debug("http.request method={} target={} status={}", log_quoted(request.method), log_quoted(request.target),
                  response.status);
    send(std::move(response), version_, keep_alive_);
  }

  void send(ApiResponse r, unsigned version, bool keep_alive) {
    keep_alive = keep_alive && !stopping_;  // a shutdown answers this request, then closes
    if (std::exchange(head_only_, false)) {
      // The length the GET's body would have, and no body.
      const auto length = r.file ? size_of(*r.file).value_or(0) : r.body.size();
      res_ = {};
      return write(res_, r, version, keep_alive, std::uint64_t(length));
    }
    if (r.file) {
      // A file is streamed from disk in pieces as the client takes them, never read whole; the
      // body reads a descriptor of its own, from the start.
      beast::error_code ec;
      beast::file handle;
      handle.native_handle(::fcntl(r.file->get(), F_DUPFD_CLOEXEC, 0));
      if (handle.native_handle() >= 0) handle.seek(0, ec);
      http::file_body::value_type file;
      if (handle.native_handle() < 0 || ec) ec = beast::errc::make_error_code(beast::errc::bad_file_descriptor);
      else file.reset(std::move(handle), ec);
      if (!ec) {
        file_res_.emplace();
        file_res_->body() = std::move(file);
        return write(*file_res_, r, version, keep_alive);
      }
      r = transport_error("not_found", "the file is not there any more (deleted or rewritten meanwhile)");
    }
    res_ = {};
    res_.body() = std::move(r.body);
    write(res_, r, version, keep_alive);
  }

  // `head_length`: the answer to a HEAD, whose Content-Length is that of the body it does not carry.
  template <class Message>
  void write(Message& res, const ApiResponse& r, unsigned version, bool keep_alive,
             std::optional<std::uint64_t> head_length = std::nullopt) {
    res.version(version);
    res.result(static_cast<http::status>(r.status));
    res.set(http::field::server, "ghostflowd");
    res.set(http::field::content_type, r.content_type);
    for (const auto& [name, value] : r.headers) res.set(name, value);
    res.keep_alive(keep_alive);
    if (head_length)
      res.content_length(*head_length);
    else
      res.prepare_payload();
    stream_.expires_after(write_timeout);
    http::async_write(stream_, res, beast::bind_front_handler(&StreamSession::on_write, shared_from_this(), keep_alive));
  }

  void on_write(bool keep_alive, beast::error_code ec, std::size_t) {
    answering_ = false;
    file_res_.reset();  // closes the file
    res_ = {};          // the answer's bytes go, and its hold on the reply budget
    hold_.reset();
    if (ec) return;
    if (draining_) return drain();
    // The response said "Connection: close": close it.
    if (!keep_alive || stopping_) return do_close();
    do_read();
  }

  void refuse_and_drain(const std::string& code, const std::string& message) {
    draining_ = true;
    // Answered in the client's version if we speak it (an HTTP/2.0 request line gets HTTP/1.1).
    send(transport_error(code, message), parser_->get().version() == 10 ? 10 : 11, false);
  }

  // Reads and discards the rest of what the client sends, then closes.
  void drain() {
    beast::error_code ec;
    stream_.socket().shutdown(Socket::shutdown_send, ec);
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
    stream_.socket().shutdown(Socket::shutdown_send, ec);
  }

  beast::basic_stream<Protocol> stream_;
  beast::flat_buffer buffer_;
  SessionSettings settings_;
  std::shared_ptr<const ApiHandlers> handlers_;
  net::any_io_executor pool_;
  ConnectionSlot slot_;  // released with the session: the connection no longer counts
  std::optional<LocalPeer> peer_;  // a Unix socket's user
  std::optional<ReplyBudget::Hold> hold_;  // the answer being written, on the reply budget
  std::optional<http::request_parser<http::string_body>> parser_;
  std::optional<http::response<http::empty_body>> continue_;
  http::response<http::string_body> res_;
  std::optional<http::response<http::file_body>> file_res_;  // a response that streams a file
  unsigned version_ = 11;
  bool keep_alive_ = true;
  bool head_only_ = false;  // the request being answered is a HEAD
  bool answering_ = false;  // a request was read and its answer is not yet written
  bool draining_ = false;
  bool stopping_ = false;
  std::size_t drained_ = 0;
  std::array<char, 64 * 1024> scratch_;
};

std::shared_ptr<Session> make_session(net::ip::tcp::socket&& socket, const SessionSettings& settings,
                                      std::shared_ptr<const ApiHandlers> handlers, net::any_io_executor handler_pool,
                                      ConnectionSlot slot) {
  return std::make_shared<StreamSession<net::ip::tcp>>(std::move(socket), settings, std::move(handlers),
                                                       std::move(handler_pool), std::move(slot), std::nullopt);
}

std::shared_ptr<Session> make_session(net::local::stream_protocol::socket&& socket, const SessionSettings& settings,
                                      std::shared_ptr<const ApiHandlers> handlers, net::any_io_executor handler_pool,
                                      ConnectionSlot slot, LocalPeer peer) {
  return std::make_shared<StreamSession<net::local::stream_protocol>>(
      std::move(socket), settings, std::move(handlers), std::move(handler_pool), std::move(slot), std::move(peer));
}

void run(const std::shared_ptr<Session>& session) { session->start(); }
void refuse(const std::shared_ptr<Session>& session, ApiResponse refusal) { session->start_refusing(std::move(refusal)); }
void finish_and_close(const std::shared_ptr<Session>& session) { session->stop(); }

}  // namespace ghostflow::server
