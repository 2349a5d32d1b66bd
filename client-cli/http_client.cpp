#include "http_client.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <exception>
#include <optional>

namespace ghostflow::cli {

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

// Results and profiles of a long run are big, but not this big: a runaway answer is a bug.
constexpr std::uint64_t body_limit = 1ull << 30;

// Beast's blocking calls cannot time out; its async calls on a tcp_stream can. So the exchange is
// written as a coroutine and the caller blocks on io_context::run: sequential code, bounded waits.
template <class Stream>
asio::awaitable<void> exchange_on(Stream& stream, std::chrono::milliseconds timeout,
                                  http::request<http::string_body>& request,
                                  http::response<http::string_body>& response) {
  stream.expires_after(timeout);
  co_await http::async_write(stream, request, asio::use_awaitable);

  stream.expires_after(timeout);
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(body_limit);
  co_await http::async_read(stream, buffer, parser, asio::use_awaitable);
  response = parser.release();

  // The daemon may have closed first; a failed shutdown changes nothing for us.
  beast::error_code ignored;
  stream.socket().shutdown(asio::socket_base::shutdown_both, ignored);
}

asio::awaitable<void> exchange(const ServerUrl& server, std::chrono::milliseconds timeout,
                               http::request<http::string_body>& request,
                               http::response<http::string_body>& response) {
  const auto executor = co_await asio::this_coro::executor;
  if (!server.socket.empty()) {
    beast::basic_stream<asio::local::stream_protocol> stream(executor);
    stream.expires_after(timeout);
    co_await stream.async_connect(asio::local::stream_protocol::endpoint(server.socket), asio::use_awaitable);
    co_await exchange_on(stream, timeout, request, response);
    co_return;
  }
  tcp::resolver resolver(executor);
  beast::tcp_stream stream(executor);
  stream.expires_after(timeout);
  const auto endpoints = co_await resolver.async_resolve(server.host, server.port, asio::use_awaitable);
  co_await stream.async_connect(endpoints, asio::use_awaitable);
  co_await exchange_on(stream, timeout, request, response);
}

std::string describe(const boost::system::system_error& e, std::chrono::milliseconds timeout) {
  if (e.code() == beast::error::timeout) {
    const auto ms = timeout.count();
    return "no answer within " + (ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms");
  }
  return e.code().message();
}

}  // namespace

HttpClient::HttpClient(ServerUrl server, std::chrono::milliseconds timeout, std::optional<std::string> bearer_token)
    : server_(std::move(server)), timeout_(timeout), bearer_token_(std::move(bearer_token)) {}

HttpResponse HttpClient::request(Method method, const std::string& target, const std::string& body,
                                 const std::string& content_type) const {
  http::request<http::string_body> req{method == Method::post ? http::verb::post : http::verb::get, target, 11};
  // Host header: an IPv6 address goes back into the brackets the URL had.
  const std::string host = server_.host.find(':') != std::string::npos ? "[" + server_.host + "]" : server_.host;
  req.set(http::field::host, server_.port == "80" ? host : host + ":" + server_.port);
  req.set(http::field::user_agent, "ghostflow-cli");
  req.set(http::field::accept, "application/json, text/csv");
  if (bearer_token_) req.set(http::field::authorization, "Bearer " + *bearer_token_);
  if (method == Method::post) {
    req.set(http::field::content_type, content_type);
    req.body() = body;
  }
  req.prepare_payload();

  http::response<http::string_body> res;
  std::exception_ptr failure;
  asio::io_context ioc;
  asio::co_spawn(ioc, exchange(server_, timeout_, req, res), [&](std::exception_ptr e) { failure = e; });
  ioc.run();

  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const boost::system::system_error& e) {
      ConnectionError error(server_.text, describe(e, timeout_));
      // Nothing listens there (or, for a socket, no socket file): most often the daemon is not started.
      error.refused = e.code() == asio::error::connection_refused ||
                      (!server_.socket.empty() && e.code() == boost::system::errc::no_such_file_or_directory);
      throw error;
    }
  }
  return {static_cast<int>(res.result_int()), std::string(res[http::field::content_type]), std::move(res.body())};
}

}  // namespace ghostflow::cli
