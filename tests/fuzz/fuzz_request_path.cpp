// libFuzzer target: the daemon's request handling, ghostflow::server::handle_api, against a real
// JobStore on a temporary SQLite file (created and migrated once per process, emptied before
// every input so that an input's outcome does not depend on the inputs before it).
//
// Input format: one or more requests separated by the line "%%" (bytes "\n%%\n"), at most 8.
// Each request is
//   byte 0        what to do: 'G' GET, 'P' POST, 'D' DELETE, 'W' worker (below); any other byte
//                 picks one of the four by its value modulo 4
//   up to '\n'    the request target ("/v1/jobs?dry_run=true"); for 'W' the seed of the outputs
//   the rest      the body
// e.g. "P/v1/jobs\n{...job...}\n%%\nW\n\n%%\nG/v1/jobs/1/series?format=csv\n".
//
// A target that Beast's parser would refuse never reaches handle_api in the daemon (empty, or a
// byte 0x00-0x20 or 0x7F: see boost/beast/http/detail/basic_parser.ipp, is_pathchar), so such a
// request is skipped here too; every other byte, 0x80-0xFF included, is passed on.
//
// No simulation ever runs: the WorkerPool is constructed but never started (no threads, running()
// is 0, request_cancel() finds nothing), so submitted jobs stay queued. 'W' stands in for a worker
// without the engine: it claims the next queued job as WorkerPool::work does, feeds the daemon's
// own StoreSink a few fabricated samples, histograms and profiles (finite numbers derived from the
// seed, only those the job's outputs ask for), builds the result with wire::result_json and ends
// the job succeeded, failed or cancelled with JobStore::finish, or requeues it as a shutdown
// would. That makes the result, series, histograms, profiles and sweep-table paths reachable.
//
// GHOSTFLOW_FUZZ_TRACE=1 in the environment prints each request's method, target and status (to
// read what a corpus file or a finding does: ./fuzz_request_path FILE).
//
// Findings (each printed, then abort()): an exception escaping handle_api (the daemon would answer
// 500 internal_error), a status other than 2xx, 4xx or 503, a JSON response whose body does not
// parse or is not an object, an error response without {"error": {code, message, path}}, a header
// with CR, LF or NUL, a 201 without Location, a 405 without Allow, a 503 without Retry-After.
#include "api/api_context.hpp"
#include "api/api_router.hpp"
#include "api/series_table.hpp"
#include "http/api_message.hpp"
#include "jobs/stop_flag.hpp"
#include "jobs/store_sink.hpp"
#include "jobs/worker_pool.hpp"
#include "run_sink.hpp"
#include "sim/run/simulation.hpp"
#include "spec/job_spec.hpp"
#include "store/job_store.hpp"
#include "store/migrations.hpp"
#include "store/unix_time.hpp"
#include "wire/result_json.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace {

using json = nlohmann::json;
namespace gs = ghostflow::server;
namespace sim = ghostflow::sim;

constexpr std::string_view separator = "\n%%\n";
constexpr std::size_t max_requests = 8;
bool trace = false;

[[noreturn]] void finding(const char* what, const gs::ApiRequest& r, const std::string& detail) {
  std::fprintf(stderr, "fuzz_request_path finding: %s\nrequest: %s %s (body %zu bytes)\n%s\n", what,
               r.method.c_str(), r.target.c_str(), r.body.size(), detail.substr(0, 4000).c_str());
  std::abort();
}

// The store, the pool and the context, made once per process.
struct Service {
  std::filesystem::path dir;
  std::unique_ptr<gs::JobStore> store;
  std::unique_ptr<gs::WorkerPool> pool;
  std::unique_ptr<gs::ApiContext> ctx;

  Service() {
    dir = std::filesystem::temp_directory_path() / ("ghostflow-fuzz-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "snapshots");
    const auto db_file = dir / "ghostflow.db";
    {
      gs::Database db(db_file);
      gs::migrate(db);
    }
    // Durability only decides fsyncs, which nothing here depends on; normal keeps inputs fast.
    store = std::make_unique<gs::JobStore>(db_file, gs::Durability::normal);
    // Never started: no worker thread exists, no job ever runs.
    pool = std::make_unique<gs::WorkerPool>(
        gs::WorkerPoolSettings{.db_file = db_file, .snapshots_root = dir / "snapshots", .wisdom_file = dir / "wisdom", .workers = 1});
    gs::ServerLimits limits;
    limits.max_queue = 300;  // a sweep of 256 and a few jobs fill it: the 503 path is reachable
    ctx = std::make_unique<gs::ApiContext>(
        gs::ApiContext{*store, *pool, limits, /*workers=*/1, /*threads_per_job=*/2, gs::unix_now(), {}, dir / "snapshots"});
  }
  ~Service() {
    ctx.reset();
    pool.reset();
    store.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }

  // Every job, sweep, output and event gone, and ids counting from 1 again.
  void reset() { store->db().exec("DELETE FROM jobs; DELETE FROM sweeps; DELETE FROM sqlite_sequence;"); }
};

Service& service() {
  static Service s;
  return s;
}

// Beast's is_pathchar: visible ASCII and every byte >= 0x80.
bool beast_would_accept(std::string_view target) {
  if (target.empty()) return false;
  for (const char c : target) {
    const auto b = static_cast<unsigned char>(c);
    if (b <= 0x20 || b == 0x7f) return false;
  }
  return true;
}

struct Seed {
  std::string_view bytes;
  std::size_t i = 0;
  unsigned next() { return bytes.empty() ? 0u : static_cast<unsigned char>(bytes[i++ % bytes.size()]); }
  // A finite value near `base`.
  double near(double base, double scale) { return base + (double(next()) - 128.0) * scale; }
};

double base_of(const std::string& column) {
  if (column == "taylor_D") return 0.2;
  if (column == "inclination_deg") return 30;
  if (column == "energy") return 0.01;
  return 1.0;  // area_ratio, volume_ratio, element_area_min/max
}

// `path` under the job's capsule: "/capsule..." of a one-capsule spec, else "/capsules/0...".
template <class T>
T first_capsule_value(const json& normalised, const std::string& path, T fallback) {
  for (const char* root : {"/capsule", "/capsules/0"}) {
    const json::json_pointer p(root + path);
    if (normalised.contains(p) && normalised.at(p).is_number()) return normalised.at(p).get<T>();
  }
  return fallback;
}

// What a worker does with a claimed job, minus the engine (see the top of this file).
void fake_worker(gs::JobStore& store, const std::filesystem::path& snapshots, std::string_view seed_bytes) {
  const auto job = store.claim_next("fuzz worker");
  if (!job) return;
  Seed seed{seed_bytes};
  const json normalised = json::parse(job->normalised_spec);
  const sim::Scene scene = ghostflow::spec::parse_job(json::parse(job->spec));  // admitted: it parses
  const long steps_total = std::lround(scene.time.end / scene.time.dt);
  gs::StopFlag stop;
  gs::StoreSink sink(store, job->id, scene.time.end, steps_total, snapshots / std::to_string(job->id),
                     gs::file_stem_of(scene.name), stop, gs::FlushPolicy{2, 1e9});

  const unsigned mode = seed.next();
  const int samples = 1 + int(seed.next() % 5);
  const auto columns = gs::series_columns(normalised);
  double t = 0;
  for (int k = 0; k < samples; ++k) {
    t = std::min(scene.time.end, k * scene.outputs.every);
    sim::Sample s{t, {}};
    for (const auto& c : columns) s.values[c] = seed.near(base_of(c), 1e-3);
    sink.on_sample(s);
    sink.on_progress({long(t / scene.time.dt), steps_total, t, 0.01 * (k + 1)});
  }
  const double bw = scene.outputs.histogram_bin_width;
  for (std::size_t k = 0; k < scene.outputs.histogram_times.size() && k < 3; ++k)
    sink.on_histogram(scene.outputs.histogram_times[k], {bw, {-bw, 0.0, bw}, {0.25, 0.5, 0.25}});
  for (std::size_t k = 0; k < scene.outputs.profile_times.size() && k < 3; ++k) {
    sim::Profile p;
    p.t = scene.outputs.profile_times[k];
    p.loops = {{Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(2.0, 2.0), Eigen::Vector2d(seed.near(1.5, 1e-3), 2.5)}};
    sink.on_profile(p);
  }

  if (mode % 8 == 7) {  // a shutdown interrupted it: back to the queue, outputs discarded
    store.requeue(job->id, "interrupted by shutdown");
    return;
  }
  sim::RunSummary summary;
  summary.status = mode % 8 == 5 ? sim::RunSummary::Status::failed
                   : mode % 8 == 6 ? sim::RunSummary::Status::cancelled
                                   : sim::RunSummary::Status::succeeded;
  if (summary.status == sim::RunSummary::Status::failed) {
    summary.error_code = "numerical_instability";
    summary.error_message = "the membrane blew up (fabricated by the fuzzer)";
  } else if (summary.status == sim::RunSummary::Status::cancelled) {
    summary.error_code = "cancelled";
    summary.error_message = "cancelled while running";
  }
  // Mesh and modulus from the normalised spec (first capsule), not from sim::Scene's layout.
  const int n = first_capsule_value(normalised, "/mesh/n", 0);
  summary.nodes = 6 * n * n + 2;
  summary.elements = 12 * n * n;
  summary.G = first_capsule_value(normalised, "/membrane/G", 0.0);
  summary.h = scene.domain.box / scene.domain.grid;
  summary.steps = long(t / scene.time.dt);
  summary.final_t = t;
  summary.wall_s = 0.01 * samples;
  summary.step_ms = 0.1;
  const json result = ghostflow::wire::result_json(std::to_string(job->id), normalised, summary, sink, sink.snapshot_files());
  std::optional<std::string> error;
  if (result.contains("error")) error = result["error"].dump();
  const gs::OutputBatch last = sink.take_pending();
  const gs::JobStatus status = summary.status == sim::RunSummary::Status::succeeded ? gs::JobStatus::succeeded
                               : summary.status == sim::RunSummary::Status::failed  ? gs::JobStatus::failed
                                                                                    : gs::JobStatus::cancelled;
  store.finish(job->id, status, last, sink.progress_json(), error, result.dump());
}

bool bad_header_text(const std::string& s) {
  for (const char c : s)
    if (c == '\r' || c == '\n' || c == '\0') return true;
  return false;
}

bool has_header(const gs::ApiResponse& r, const char* name) {
  for (const auto& [n, v] : r.headers)
    if (n == name) return true;
  return false;
}

void check_response(const gs::ApiRequest& req, const gs::ApiResponse& res) {
  const int s = res.status;
  if (!((s >= 200 && s < 300) || (s >= 400 && s < 500) || s == 503))
    finding("status outside 2xx, 4xx and 503", req, std::to_string(s) + " " + res.body);
  for (const auto& [name, value] : res.headers)
    if (name.empty() || bad_header_text(name) || bad_header_text(value)) finding("header with CR, LF or NUL", req, name + ": " + value);
  if (bad_header_text(res.content_type)) finding("content type with CR, LF or NUL", req, res.content_type);
  if (s == 201 && !has_header(res, "Location")) finding("201 without Location", req, res.body);
  if (s == 405 && !has_header(res, "Allow")) finding("405 without Allow", req, res.body);
  if (s == 503 && !has_header(res, "Retry-After")) finding("503 without Retry-After", req, res.body);

  if (res.content_type == "text/csv; charset=utf-8") {
    if (s != 200) finding("CSV with a status other than 200", req, res.body);
    return;
  }
  // The web page's files (GET / and /static/...): a page type, served with its security headers,
  // and nothing but the tag on a 304.
  static const std::set<std::string> page_types = {"text/html; charset=utf-8", "text/javascript; charset=utf-8",
                                                   "text/css; charset=utf-8", "image/svg+xml",
                                                   "text/plain; charset=utf-8"};
  if (page_types.count(res.content_type)) {
    if (s != 200 && s != 304) finding("a page file with a status other than 200 or 304", req, std::to_string(s));
    if (s == 304 && !res.body.empty()) finding("a 304 with a body", req, res.body);
    for (const char* header : {"ETag", "Content-Security-Policy", "X-Content-Type-Options"})
      if (!has_header(res, header)) finding("a page file without its security headers", req, header);
    return;
  }
  // Snapshot downloads: VTK XML, or the raw bytes of a legacy file.
  if (res.content_type == "application/xml" || res.content_type == "application/octet-stream") {
    if (s != 200) finding("a download with a status other than 200", req, std::to_string(s));
    if (!has_header(res, "Content-Disposition")) finding("a download without Content-Disposition", req, res.content_type);
    return;
  }
  if (res.content_type != "application/json") finding("unexpected content type", req, res.content_type);
  // Strict: json::parse also refuses bytes that are not UTF-8.
  const json body = json::parse(res.body, nullptr, /*allow_exceptions=*/false);
  if (body.is_discarded()) finding("response body is not valid JSON", req, res.body);
  if (!body.is_object()) finding("response body is not a JSON object", req, res.body);
  if (s >= 400) {
    const auto it = body.find("error");
    if (it == body.end() || !it->is_object()) finding("error response without an error object", req, res.body);
    for (const char* key : {"code", "message", "path"})
      if (!it->contains(key) || !(*it)[key].is_string()) finding("error object lacks a string field", req, res.body);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::off);  // job.submitted etc. on every input would drown the output
  const char* t = std::getenv("GHOSTFLOW_FUZZ_TRACE");
  trace = t && *t && std::string_view(t) != "0";
  service();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Service& svc = service();
  svc.reset();
  std::string_view input(reinterpret_cast<const char*>(data), size);
  for (std::size_t n = 0; n < max_requests && !input.empty(); ++n) {
    const std::size_t end = std::min(input.find(separator), input.size());
    std::string_view one = input.substr(0, end);
    input = end < input.size() ? input.substr(end + separator.size()) : std::string_view();
    if (one.empty()) continue;

    const char selector = one[0];
    const std::size_t newline = std::min(one.find('\n'), one.size());
    const std::string_view line = one.substr(1, newline - 1);
    const std::string_view body = newline < one.size() ? one.substr(newline + 1) : std::string_view();
    char op = selector;
    if (op != 'G' && op != 'P' && op != 'D' && op != 'W') op = "GPDW"[static_cast<unsigned char>(selector) % 4];

    if (op == 'W') {
      if (trace) std::fprintf(stderr, "W (fake worker)\n");
      fake_worker(*svc.store, svc.dir / "snapshots", line);  // a failure here is the harness's, not handle_api's
      continue;
    }
    if (!beast_would_accept(line)) continue;
    gs::ApiRequest req{op == 'G' ? "GET" : op == 'P' ? "POST" : "DELETE", std::string(line), std::string(body)};
    gs::ApiResponse res;
    try {
      res = gs::handle_api(*svc.ctx, req);
    } catch (const std::exception& e) {
      finding("exception escaped handle_api (the daemon answers 500 internal_error)", req, e.what());
    } catch (...) {
      finding("non-standard exception escaped handle_api", req, "");
    }
    if (trace)
      std::fprintf(stderr, "%s %s -> %d %.200s\n", req.method.c_str(), req.target.c_str(), res.status, res.body.c_str());
    check_response(req, res);
  }
  return 0;
}
