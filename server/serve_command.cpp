// The daemon as a story: take the data directory, bring the store up to date, requeue what a
// crash left running, start the workers, listen, and on SIGTERM/SIGINT stop in the reverse order.
//
// Logs (stderr): "<UTC time> <level> <event> key=value ...", one event per line, so that grep
// and awk can read them: job.submitted, job.started, job.succeeded, store.recovered, ...
#include "serve_command.hpp"

#include "api/api_router.hpp"
#include "api/thread_context.hpp"
#include "auth/access_policy.hpp"
#include "data_directory.hpp"
#include "http/http_server.hpp"
#include "jobs/crash_recovery.hpp"
#include "jobs/retention.hpp"
#include "jobs/slurm_executor.hpp"
#include "jobs/snapshot_usage.hpp"
#include "files/disk_space.hpp"
#include "jobs/wisdom_file.hpp"
#include "jobs/worker_pool.hpp"
#include "listen_address.hpp"
#include "log_text.hpp"
#include "store/migrations.hpp"
#include "store/unix_time.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <spdlog/spdlog.h>

#include <grp.h>
#include <sys/stat.h>

#include <algorithm>

#include <chrono>
#include <csignal>

namespace ghostflow::server {

namespace {

// The threads that answer heavy requests (series, results, sweep tables): two keep a second large
// download from waiting behind the first; more would only compete with the jobs for the cores.
constexpr int api_handler_threads = 2;
// After SIGTERM, answers already being written get this long to finish; a client that reads
// slower than that is cut off, so that a shutdown is never held up for good.
constexpr auto shutdown_grace = std::chrono::seconds(10);

// The binary each job process runs: this one, as the kernel knows it (a relative argv[0] or a
// later rename of the file would not be).
std::filesystem::path this_executable() { return std::filesystem::read_symlink("/proc/self/exe"); }

void configure_logging(const std::string& level) {
  spdlog::set_pattern(daemon_log_pattern, spdlog::pattern_time_type::utc);
  spdlog::set_level(spdlog::level::from_str(level));
}

// Jobs that the database says are running cannot be: this daemon has just started and holds the
// data directory's lock. A crash (or SIGKILL) left them; they run again from their last
// checkpoint, up to --max-attempts such stops (crash_recovery.hpp), except those whose Slurm job
// went on without the daemon: those are followed again (slurm_executor.hpp).
void recover(JobStore& store, const ServeOptions& o) {
  std::function<bool(long long)> outlived;
  if (o.executor == "slurm" && !o.slurm_dir.empty())
    outlived = [dir = std::filesystem::absolute(o.slurm_dir)](long long id) { return slurm_job_outlived_daemon(dir, id); };
  const RecoveryReport r = recover_running_jobs(store, o.max_attempts, outlived);
  for (const long long id : r.to_reattach)
    spdlog::warn("store.reattaching id={} (its Slurm job went on while the daemon was away; followed again)", id);
  for (const auto& [id, scancel_argument] : r.left_on_slurm)
    spdlog::warn("store.left_on_slurm id={} slurm_job={} (its Slurm job may still run; not followed or cancelled under "
                 "--executor local: scancel {})",
                 id, scancel_argument, scancel_argument);
  for (const long long id : r.requeued) spdlog::warn("store.recovered id={} (was running when the daemon stopped; queued again)", id);
  for (const long long id : r.failed)
    spdlog::error("store.gave_up id={} (was running at {} unclean stops; failed with worker_crashed)", id, o.max_attempts);
  spdlog::info("store.ready queued={} requeued={} reattaching={} failed={}", store.count(JobStatus::queued), r.requeued.size(),
               r.to_reattach.size(), r.failed.size());
}

// --socket-group NAME as a gid; nullopt for "" (the daemon's own group). Throws for a name the
// system does not know.
std::optional<unsigned> group_named(const std::string& name) {
  if (name.empty()) return std::nullopt;
  std::vector<char> buffer(16384);
  group entry{};
  group* found = nullptr;
  if (::getgrnam_r(name.c_str(), &entry, buffer.data(), buffer.size(), &found) != 0 || !found)
    throw std::runtime_error("--socket-group '" + name + "': no such group on this machine");
  return unsigned(found->gr_gid);
}

// Who may use the API, said at start: a daemon that serves everyone, or no one, says so.
void report_access(JobStore& store, AuthMode mode, bool loopback_only) {
  TokenStore tokens(store.db());
  const bool any = tokens.any_active();
  if (mode == AuthMode::off)
    spdlog::warn("auth.off --auth off: every API request is served without a token, as an admin's{}",
                 loopback_only ? "; every local account that reaches the port may see, cancel and delete every job"
                               : ", to anyone who reaches the daemon's address");
  else if (!token_required(tokens, mode))
    spdlog::warn("auth.open no token was ever created: every API request is served without one, as an admin's, until "
                 "the first ghostflowd token create --data DIR --user NAME (from then on tokens are required)");
  else if (!any)
    spdlog::warn("auth.locked no token is active: every API request gets 401 until one is made with ghostflowd token "
                 "create --data DIR --user NAME");
  else
    spdlog::info("auth.tokens mode={} every API request needs a bearer token (GET /v1/health excepted)", to_string(mode));
}

// The disk limits as they hold for this data directory: the per-user quota's default is a quarter
// of its disk. Snapshot files are counted from disk at every start (store/storage_usage.hpp).
ServerLimits storage_limits_of(ServerLimits limits, const DataDirectory& data, JobStore& store) {
  const auto space = disk_space(data.root());
  if (limits.max_stored_per_user <= 0 && space) limits.max_stored_per_user = space->size_bytes / 4;
  const long long snapshots = recount_snapshot_usage(store, data.snapshots());
  spdlog::info("data.disk free={} size={} snapshots={} max_stored_per_user={} min_free_disk={}",
               describe_bytes(space ? space->available_bytes : 0), describe_bytes(space ? space->size_bytes : 0),
               describe_bytes(snapshots), describe_bytes(limits.max_stored_per_user), describe_bytes(limits.min_free_disk));
  if (space && space->available_bytes < limits.min_free_disk)
    spdlog::error("data.disk_low free={} floor={} (--min-free-disk): no job starts or is accepted until space is freed",
                  describe_bytes(space->available_bytes), describe_bytes(limits.min_free_disk));
  return limits;
}

// --executor slurm's options, checked before the store is touched: the crash recovery that
// follows depends on them.
void check_slurm_options(const ServeOptions& o) {
  if (o.executor != "slurm") return;
  if (o.slurm_dir.empty()) throw std::runtime_error("--executor slurm needs --slurm-dir (a directory the compute nodes share)");
  if (o.in_process_jobs) throw std::runtime_error("--executor slurm runs jobs as Slurm jobs: not with --in-process-jobs");
}

// --executor slurm: the settings of jobs/slurm_executor.hpp (its options checked at the start).
std::optional<SlurmSettings> slurm_settings_of(const ServeOptions& o, const CostConstants& cost) {
  if (o.executor != "slurm") return std::nullopt;
  std::filesystem::create_directories(o.slurm_dir);  // 0700 (umask 077)
  // Job requests and their frames pass through it: nobody else may write there.
  if (const auto problem = DataDirectory::ownership_problem(o.slurm_dir)) throw std::runtime_error("--slurm-dir " + *problem);
  spdlog::info("serve.executor slurm dir={} partition={} account={}", o.slurm_dir, log_quoted(o.slurm_partition),
               log_quoted(o.slurm_account));
  return SlurmSettings{std::filesystem::absolute(o.slurm_dir), o.slurm_partition, o.slurm_account, o.slurm_extra, cost};
}

// The store brought to this binary's schema before any connection uses it.
void migrate_store(const DataDirectory& data) {
  Database db(data.database());
  spdlog::info("store.open file={} schema_version={}", data.database().string(), migrate(db));
}

// FFTW's wisdom for the plans the cost model knows; the known plans are forgotten when the wisdom
// the jobs will read is gone. Slurm jobs read the compute nodes' wisdom, not the daemon's.
void load_fft_wisdom(JobStore& store, const DataDirectory& data, const ServeOptions& o) {
  const bool local_wisdom = load_wisdom(data.wisdom());
  if (o.executor == "slurm") {
    const auto nodes_wisdom = std::filesystem::absolute(o.slurm_dir) / "fftw_wisdom";
    std::error_code ec;
    forget_fft_plans_unless(store.db(), std::filesystem::exists(nodes_wisdom, ec), nodes_wisdom);
  } else {
    forget_fft_plans_unless(store.db(), local_wisdom, data.wisdom());
  }
}

HttpServerSettings http_settings_of(const ServeOptions& o, const ServerLimits& limits, bool loopback_only,
                                    std::optional<unsigned> socket_group) {
  HttpServerSettings h;
  h.session.body_limit = limits.max_body_bytes;
  h.session.loopback_only = loopback_only;
  h.session.reply_budget = std::make_shared<ReplyBudget>(std::size_t(o.max_reply_memory));
  h.max_connections = std::size_t(o.max_connections);
  h.max_connections_per_client = std::size_t(o.max_connections_per_client);
  h.handler_threads = api_handler_threads;
  h.socket_group = socket_group;
  return h;
}

// The addresses go to the data directory (for the CLI on this machine) and to the log.
void announce_listening(const std::vector<std::string>& addresses, DataDirectory& data, const ServeOptions& o,
                        const ServerLimits& limits) {
  std::string address;
  for (const auto& a : addresses) address += (address.empty() ? "" : "\n") + a;
  data.write_listen_address(address);
  std::replace(address.begin(), address.end(), '\n', ',');
  spdlog::info("serve.listening address={} data={} workers={} threads_per_job={} max_connections={} "
               "max_connections_per_client={} retain_days={} checkpoint_every={} max_running_per_user={} "
               "max_job_wall={}",
               address, data.root().string(), o.workers, o.threads_per_job, o.max_connections,
               o.max_connections_per_client, o.retain_days, o.checkpoint_every, limits.max_running_per_user,
               limits.max_job_wall_s);
}

}  // namespace

int serve_command(const ServeOptions& o) {
  configure_logging(o.log_level);
  // Everything the daemon and its job processes create (store, snapshots, checkpoints, Slurm
  // requests) is this user's alone: it holds every user's specs and results.
  ::umask(077);
  try {
    // Typos fail before anything is touched.
    std::vector<ListenAddress> addresses;
    for (const auto& text : o.listen) addresses.push_back(parse_listen_address(text));
    const std::optional<unsigned> socket_group = group_named(o.socket_group);
    check_slurm_options(o);
    DataDirectory data(o.data_dir);
    data.remove_listen_address();  // a stale one would send clients to a dead port
    migrate_store(data);
    JobStore store(data.database());  // the HTTP thread's connection (this thread)
    recover(store, o);
    const ServerLimits limits = storage_limits_of(o.limits, data, store);
    purge_expired_jobs(store, data.snapshots(), o.retain_days, unix_now());
    load_fft_wisdom(store, data, o);

    // Measured before any job runs, so the timings are not disturbed; kept for later starts.
    const CostConstants cost = load_or_calibrate(data.root());

    // A job process that dies closes its pipes: the worker writing its request must get EPIPE, not
    // a signal that ends the daemon (job_process.cpp).
    std::signal(SIGPIPE, SIG_IGN);
    WorkerPool pool({data.database(), data.snapshots(), data.wisdom(), o.workers, limits.memory_budget,
                     o.checkpoint_every, o.in_process_jobs ? std::filesystem::path() : this_executable(),
                     o.job_memory_limit, o.max_attempts, slurm_settings_of(o, cost), limits.max_running_per_user,
                     limits.max_job_wall_s, data.root(), limits.min_free_disk});
    // Reached from this machine only: every TCP address is a loopback one (a socket is local).
    const bool loopback_only = std::all_of(addresses.begin(), addresses.end(), [](const ListenAddress& a) {
      return a.is_socket() || a.tcp->address().is_loopback();
    });
    const AuthMode auth = o.auth.empty() ? default_auth_mode(loopback_only) : *auth_mode_named(o.auth);
    report_access(store, auth, loopback_only);
    ApiContext ctx{store, pool, limits, o.workers, o.threads_per_job, unix_now(), cost, data.snapshots(), auth};
    RetentionSweeper retention(data.database(), data.snapshots(), o.retain_days);

    boost::asio::io_context io(1);
    ApiHandlers handlers{is_heavy_request, [&ctx](const ApiRequest& r) { return handle_api(ctx, r); },
                         [&ctx, db = data.database()](const ApiRequest& r) {
                           auto own = on_this_thread(ctx, db);
                           return handle_api(own, r);
                         }};
    HttpServer http(io, addresses, http_settings_of(o, limits, loopback_only, socket_group), std::move(handlers));
    // Before anyone can know the address (listen.addr), so that a signal is never missed.
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code& ec, int sig) {
      if (ec) return;
      spdlog::info("serve.stopping signal={} (no new requests; answers in flight are finished; running jobs are "
                   "stopped and queued again)",
                   sig);
      pool.request_stop();  // no job starts during the grace below
      http.stop();
      io.stop();
    });

    pool.start();
    retention.start();
    http.start();
    announce_listening(http.addresses(), data, o, limits);
    io.run();
    // http.stop() posted the closing of the listener and of the idle connections; this runs those
    // and the answers in flight to their end (or to the grace's).
    io.restart();
    io.run_for(shutdown_grace);

    retention.stop();
    pool.shutdown();
    save_wisdom(data.wisdom(), "main");
    data.remove_listen_address();
    spdlog::info("serve.stopped");
    return 0;
  } catch (const std::exception& e) {
    spdlog::critical("serve.failed error={}", log_quoted(e.what()));
    return 1;
  }
}

}  // namespace ghostflow::server
