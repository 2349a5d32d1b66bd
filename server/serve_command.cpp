// The daemon as a story: take the data directory, bring the store up to date, requeue what a
// crash left running, start the workers, listen, and on SIGTERM/SIGINT stop in the reverse order.
//
// Logs (stderr): "<UTC time> <level> <event> key=value ...", one event per line, so that grep
// and awk can read them: job.submitted, job.started, job.succeeded, store.recovered, ...
#include "serve_command.hpp"

#include "api/api_router.hpp"
#include "data_directory.hpp"
#include "http/http_server.hpp"
#include "jobs/wisdom_file.hpp"
#include "jobs/worker_pool.hpp"
#include "listen_address.hpp"
#include "store/migrations.hpp"
#include "store/unix_time.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <spdlog/spdlog.h>

#include <csignal>

namespace ghostflow::server {

namespace {

void configure_logging(const std::string& level) {
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%fZ %l %v", spdlog::pattern_time_type::utc);
  spdlog::set_level(spdlog::level::from_str(level));
}

// Jobs that the database says are running cannot be: this daemon has just started and holds the
// data directory's lock. A crash (or SIGKILL) left them; they run again from the start.
void recover(JobStore& store) {
  const auto ids = store.requeue_all_running("requeued after restart");
  for (const long long id : ids) spdlog::warn("store.recovered id={} (was running when the daemon stopped; queued again)", id);
  spdlog::info("store.ready queued={} requeued={}", store.count(JobStatus::queued), ids.size());
}

}  // namespace

int serve_command(const ServeOptions& o) {
  configure_logging(o.log_level);
  try {
    const auto endpoint = resolve_listen_address(o.listen);  // a typo fails before anything is touched
    DataDirectory data(o.data_dir);
    data.remove_listen_address();  // a stale one would send clients to a dead port
    {
      Database db(data.database());
      spdlog::info("store.open file={} schema_version={}", data.database().string(), migrate(db));
    }
    JobStore store(data.database());  // the HTTP thread's connection (this thread)
    recover(store);
    load_wisdom(data.wisdom());

    // Measured before any job runs, so the timings are not disturbed; kept for later starts.
    const CostConstants cost = load_or_calibrate(data.root());

    WorkerPool pool({data.database(), data.snapshots(), data.wisdom(), o.workers, o.limits.memory_budget});
    ApiContext ctx{store, pool, o.limits, o.workers, o.threads_per_job, unix_now(), cost};

    boost::asio::io_context io(1);
    HttpServer http(io, endpoint, o.limits.max_body_bytes, [&ctx](const ApiRequest& r) { return handle_api(ctx, r); });
    // Before anyone can know the address (listen.addr), so that a signal is never missed.
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code& ec, int sig) {
      if (ec) return;
      spdlog::info("serve.stopping signal={} (no new requests; running jobs are stopped and queued again)", sig);
      http.stop();
      io.stop();
    });

    pool.start();
    http.start();
    const std::string address = to_text(http.local_endpoint());
    data.write_listen_address(address);
    spdlog::info("serve.listening address={} data={} workers={} threads_per_job={}", address, data.root().string(),
                 o.workers, o.threads_per_job);
    io.run();

    pool.shutdown();
    save_wisdom(data.wisdom(), "main");
    data.remove_listen_address();
    spdlog::info("serve.stopped");
    return 0;
  } catch (const std::exception& e) {
    spdlog::critical("serve.failed error=\"{}\"", e.what());
    return 1;
  }
}

}  // namespace ghostflow::server
