// The listeners: each accepts on its address, admits or refuses each connection against the
// connection caps, and the server keeps a list of the live sessions so that stop() can reach them.
#include "http/http_server.hpp"

#include "http/connection_limits.hpp"
#include "log_text.hpp"

#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core/bind_handler.hpp>
#include <pwd.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace ghostflow::server {

namespace net = boost::asio;
using tcp = net::ip::tcp;
using local = net::local::stream_protocol;
using boost::system::error_code;

namespace {

// accept() fails mostly when the process is out of file descriptors (EMFILE) or the kernel is out
// of memory: trying again at once would spin on the same error. Wait, doubling, up to a second.
constexpr auto first_backoff = std::chrono::milliseconds(10);
constexpr auto max_backoff = std::chrono::milliseconds(1000);
// A refused client may try again after this many seconds.
constexpr const char* refused_retry_after_s = "5";

ApiResponse too_many_connections(ConnectionRefusal why, const ConnectionLimits& limits, const std::string& client) {
  const std::string message =
      why == ConnectionRefusal::total
          ? "the daemon holds its limit of " + std::to_string(limits.max_total()) +
                " open connections (--max-connections); retry later"
          : "this client (" + client + ") holds its limit of " + std::to_string(limits.max_per_client()) +
                " open connections (--max-connections-per-client); close one or retry later";
  auto r = transport_error("too_many_connections", message);
  r.headers.emplace_back("Retry-After", refused_retry_after_s);
  r.headers.emplace_back("Connection", "close");
  return r;
}

// Who is at the other end of a Unix-socket connection, as the kernel says (SO_PEERCRED).
std::optional<LocalPeer> peer_of(local::socket& socket) {
  ucred cred{};
  socklen_t size = sizeof cred;
  if (::getsockopt(socket.native_handle(), SOL_SOCKET, SO_PEERCRED, &cred, &size) != 0) return std::nullopt;
  LocalPeer peer{unsigned(cred.uid), "uid" + std::to_string(cred.uid)};
  std::vector<char> buffer(16384);
  passwd entry{};
  passwd* found = nullptr;
  if (::getpwuid_r(cred.uid, &entry, buffer.data(), buffer.size(), &found) == 0 && found && found->pw_name)
    peer.user = found->pw_name;
  return peer;
}

// A socket file at `path` that no daemon listens on any more (one that died) is removed; a live
// one, or anything that is not a socket, is left alone and refused.
void clear_stale_socket(const std::filesystem::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;
  if (!S_ISSOCK(st.st_mode))
    throw std::runtime_error("cannot listen on unix:" + path.string() + ": the path exists and is not a socket");
  net::io_context io;
  local::socket probe(io);
  error_code ec;
  probe.connect(local::endpoint(path.string()), ec);
  if (!ec)
    throw std::runtime_error("cannot listen on unix:" + path.string() + ": another daemon listens there (stop it, or "
                             "give this one another socket)");
  std::filesystem::remove(path);
}

}  // namespace

struct HttpServer::State : std::enable_shared_from_this<HttpServer::State> {
  State(net::io_context& io, const HttpServerSettings& s, ApiHandlers h)
      : io(io),
        settings(s),
        handlers(std::make_shared<const ApiHandlers>(std::move(h))),
        limits(std::make_shared<ConnectionLimits>(s.max_connections, s.max_connections_per_client)),
        // Refusals hold a socket too (while the 503 is written and the request drained): at most
        // as many as the cap, past that a refused connection is closed without a word.
        refusals(std::make_shared<ConnectionLimits>(s.max_connections, s.max_connections)),
        pool(std::size_t(std::max(1, s.handler_threads))) {}

  // Admits or refuses one connection from `client` (an address, or "uid N").
  template <class Socket, class... Peer>
  void admit(Socket socket, const std::string& client, Peer... peer) {
    ConnectionRefusal why = ConnectionRefusal::none;
    if (auto slot = limits->admit(client, why)) {
      auto session = make_session(std::move(socket), settings.session, handlers, pool.get_executor(), std::move(slot),
                                  std::move(peer)...);
      track(session);
      return run(session);
    }
    spdlog::debug("http.connection_refused client={} reason={} open={}", log_quoted(client),
                  why == ConnectionRefusal::total ? "max_connections" : "max_connections_per_client", limits->open());
    ConnectionRefusal ignored;
    if (auto slot = refusals->admit(client, ignored)) {
      auto session = make_session(std::move(socket), settings.session, handlers, pool.get_executor(), std::move(slot),
                                  std::move(peer)...);
      track(session);
      refuse(session, too_many_connections(why, *limits, client));
    }
  }

  void track(const std::shared_ptr<Session>& s) {
    std::lock_guard lock(sessions_mutex);
    std::erase_if(sessions, [](const std::weak_ptr<Session>& w) { return w.expired(); });
    sessions.push_back(s);
  }

  void close_sessions() {
    std::vector<std::weak_ptr<Session>> open;
    {
      std::lock_guard lock(sessions_mutex);
      open.swap(sessions);
    }
    for (const auto& w : open)
      if (const auto s = w.lock()) finish_and_close(s);
  }

  net::io_context& io;
  HttpServerSettings settings;
  std::shared_ptr<const ApiHandlers> handlers;
  std::shared_ptr<ConnectionLimits> limits, refusals;
  std::mutex sessions_mutex;  // the listeners run on strands of their own
  std::vector<std::weak_ptr<Session>> sessions;
  net::thread_pool pool;
  std::vector<std::function<void()>> starts, stops;  // one of each per listener
  std::vector<std::string> addresses;
  std::vector<std::filesystem::path> socket_files;
};

namespace {

// One accepting socket, on a strand of its own. `Protocol` is tcp or local::stream_protocol.
template <class Protocol>
class Listener : public std::enable_shared_from_this<Listener<Protocol>> {
 public:
  Listener(net::io_context& io, std::weak_ptr<HttpServer::State> state)
      : io_(io), acceptor_(net::make_strand(io)), backoff_timer_(acceptor_.get_executor()), state_(std::move(state)) {}

  typename Protocol::acceptor& acceptor() { return acceptor_; }

  void do_accept() {
    acceptor_.async_accept(net::make_strand(io_),
                           boost::beast::bind_front_handler(&Listener::on_accept, this->shared_from_this()));
  }

  void stop() {
    net::post(acceptor_.get_executor(), [self = this->shared_from_this()] {
      error_code ec;
      self->acceptor_.close(ec);
      self->backoff_timer_.cancel();
    });
  }

 private:
  void on_accept(error_code ec, typename Protocol::socket socket) {
    if (ec == net::error::operation_aborted || !acceptor_.is_open()) return;  // stop() closed the acceptor
    if (ec) return back_off(ec);
    backoff_ = {};
    if (const auto state = state_.lock()) admit(*state, std::move(socket));
    do_accept();
  }

  static void admit(HttpServer::State& state, tcp::socket socket) {
    error_code ec;
    const auto peer = socket.remote_endpoint(ec);
    if (ec) return;  // gone already
    state.admit(std::move(socket), peer.address().to_string());
  }

  static void admit(HttpServer::State& state, local::socket socket) {
    const auto peer = peer_of(socket);
    if (!peer) return;  // gone already
    // Each local user is a client of their own: the caps count per uid.
    state.admit(std::move(socket), "uid " + std::to_string(peer->uid) + " (" + peer->user + ")", *peer);
  }

  void back_off(error_code ec) {
    backoff_ = backoff_.count() == 0 ? first_backoff : std::min(backoff_ * 2, max_backoff);
    spdlog::warn("http.accept_failed error={} retry_in_ms={}", log_quoted(ec.message()), backoff_.count());
    backoff_timer_.expires_after(backoff_);
    backoff_timer_.async_wait([self = this->shared_from_this()](error_code wait_ec) {
      if (!wait_ec && self->acceptor_.is_open()) self->do_accept();
    });
  }

  net::io_context& io_;
  typename Protocol::acceptor acceptor_;
  net::steady_timer backoff_timer_;
  std::chrono::milliseconds backoff_{0};
  std::weak_ptr<HttpServer::State> state_;
};

template <class Protocol>
void listen_on(typename Protocol::acceptor& a, const typename Protocol::endpoint& endpoint, bool reuse_address) {
  a.open(endpoint.protocol());
  // A restart may bind the port again while the old connections are in TIME_WAIT.
  if (reuse_address) a.set_option(net::socket_base::reuse_address(true));
  a.bind(endpoint);
  a.listen(net::socket_base::max_listen_connections);
}

// The socket file: readable and writable by its owner and its group (0660), the group the
// operator chose, so that only those local users may connect.
void open_socket_file(const std::filesystem::path& path, const std::optional<unsigned>& group) {
  if (::chmod(path.c_str(), 0660) != 0)
    throw std::runtime_error("cannot make unix:" + path.string() + " 0660: " + std::strerror(errno));
  if (group && ::chown(path.c_str(), uid_t(-1), gid_t(*group)) != 0)
    throw std::runtime_error("cannot give unix:" + path.string() + " the group " + std::to_string(*group) + ": " +
                             std::strerror(errno));
}

}  // namespace

HttpServer::HttpServer(net::io_context& io, const std::vector<ListenAddress>& addresses,
                       const HttpServerSettings& settings, ApiHandlers handlers)
    : state_(std::make_shared<State>(io, settings, std::move(handlers))) {
  for (const auto& address : addresses) {
    try {
      if (address.tcp) {
        auto l = std::make_shared<Listener<tcp>>(io, state_);
        listen_on<tcp>(l->acceptor(), *address.tcp, true);
        state_->addresses.push_back(to_text(l->acceptor().local_endpoint()));
        state_->starts.push_back([l] { l->do_accept(); });
        state_->stops.push_back([l] { l->stop(); });
      } else {
        const auto dir = address.socket.parent_path();
        std::error_code ec;
        // The folder others reach the socket through: made traversable, not listable (0711).
        if (!std::filesystem::exists(dir, ec) && std::filesystem::create_directories(dir, ec))
          std::filesystem::permissions(dir, std::filesystem::perms(0711), ec);
        clear_stale_socket(address.socket);
        auto l = std::make_shared<Listener<local>>(io, state_);
        listen_on<local>(l->acceptor(), local::endpoint(address.socket.string()), false);
        state_->socket_files.push_back(address.socket);
        open_socket_file(address.socket, settings.socket_group);
        state_->addresses.push_back(to_text(address));
        state_->starts.push_back([l] { l->do_accept(); });
        state_->stops.push_back([l] { l->stop(); });
      }
    } catch (const boost::system::system_error& e) {
      throw std::runtime_error("cannot listen on " + to_text(address) + ": " + e.code().message());
    }
  }
}

HttpServer::~HttpServer() {
  state_->pool.join();
  std::error_code ec;
  for (const auto& f : state_->socket_files) std::filesystem::remove(f, ec);
}

std::vector<std::string> HttpServer::addresses() const { return state_->addresses; }

void HttpServer::start() {
  for (const auto& s : state_->starts) s();
}

void HttpServer::stop() {
  // Each listener closes on its own strand (close must not race its accept handler); the sessions
  // are told to finish.
  for (const auto& s : state_->stops) s();
  net::post(state_->io, [s = state_] { s->close_sessions(); });
}

}  // namespace ghostflow::server
