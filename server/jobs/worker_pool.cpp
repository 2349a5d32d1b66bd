#include "jobs/worker_pool.hpp"

#include "admission/cost_model.hpp"
#include "files/disk_space.hpp"
#include "jobs/job_runner.hpp"
#include "jobs/slurm_array.hpp"
#include "jobs/wisdom_file.hpp"
#include "log_text.hpp"
#include "spec/job_spec.hpp"
#include "spec/normalised_spec.hpp"
#include "wire/error_result.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>

namespace ghostflow::server {

namespace {

// An idle worker looks at the queue at least this often, even if a wake-up was somehow missed.
constexpr auto idle_poll = std::chrono::seconds(5);
// After a store error (disk full, locked database) a worker waits this long before trying again.
constexpr auto error_backoff = std::chrono::seconds(1);

// The store failed while a job ran or while its outcome was recorded (disk full, database
// locked for longer than busy_timeout). Try once more to end the job as failed, so it does not
// stay `running`; if even that fails, the next start of the daemon requeues it: delayed, not lost.
void record_store_failure(JobStore& store, const JobRecord& job, int worker, const std::string& what) {
  spdlog::error("job.store_failed id={} worker={} error={}", job.id, worker, log_quoted(what));
  try {
    const nlohmann::json error = wire::error_json("store_error", "the job store failed: " + what);
    const nlohmann::json result = wire::error_result(job.id, "failed", nlohmann::json::parse(job.normalised_spec), error);
    store.finish(job.id, JobStatus::failed, {}, job.progress.value_or("{}"), error.dump(), result.dump());
  } catch (const std::exception& again) {
    spdlog::critical("job.unrecorded id={} error={} (left running; requeued at the next start)", job.id,
                     log_quoted(again.what()));
  }
}

// The memory a stored job will need (its normalised spec is valid; an unreadable one is left to
// run_job, which fails it, so it costs nothing here).
long long memory_of(const JobRecord& job) {
  try {
    return estimate_memory(spec::parse_normalised(nlohmann::json::parse(job.normalised_spec)));
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

WorkerPool::WorkerPool(WorkerPoolSettings settings) : settings_(std::move(settings)) {}

WorkerPool::~WorkerPool() { shutdown(); }

void WorkerPool::start() {
  for (int i = 0; i < settings_.workers; ++i) threads_.emplace_back([this, i] { work(i + 1); });
  if (settings_.max_job_wall_s > 0) threads_.emplace_back([this] { watch_wall_time(); });
}

void WorkerPool::watch_wall_time() {
  const auto limit = std::chrono::duration<double>(settings_.max_job_wall_s);
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    const auto now = std::chrono::steady_clock::now();
    for (const auto& [id, flag] : running_)
      if (now - started_[id] > limit && flag->request(StopFlag::Reason::wall_limit))
        spdlog::warn("job.stopping id={} reason=wall_time_exceeded limit_s={} (--max-job-wall; after a checkpoint)",
                     id, settings_.max_job_wall_s);
    wake_.wait_for(lock, std::chrono::milliseconds(250));
  }
}

void WorkerPool::notify() {
  // Taking the mutex orders this wake-up after a worker's empty claim and before its wait: none
  // is lost.
  std::lock_guard lock(mutex_);
  wake_.notify_all();
}

WorkerPool::CancelRequest WorkerPool::request_cancel(long long id) {
  std::lock_guard lock(mutex_);
  const auto it = running_.find(id);
  if (it == running_.end()) return CancelRequest::not_running;
  return it->second->request(StopFlag::Reason::cancel) ? CancelRequest::requested : CancelRequest::already_stopping;
}

bool WorkerPool::runs(long long id) const {
  std::lock_guard lock(mutex_);
  return running_.count(id) > 0;
}

int WorkerPool::running() const {
  std::lock_guard lock(mutex_);
  return int(running_.size());
}

long long WorkerPool::reserved_memory() const {
  std::lock_guard lock(mutex_);
  return reserved_total_;
}

void WorkerPool::request_stop() {
  std::lock_guard lock(mutex_);
  stopping_ = true;
  for (auto& [id, flag] : running_) flag->request(StopFlag::Reason::shutdown);
  wake_.notify_all();
}

void WorkerPool::shutdown() {
  request_stop();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  threads_.clear();
}

bool WorkerPool::fits_locked(const JobRecord& next, long long& needed) const {
  needed = memory_of(next);
  const bool ok = settings_.memory_budget <= 0 || reserved_total_ == 0 || reserved_total_ + needed <= settings_.memory_budget;
  if (!ok)
    spdlog::debug("job.waiting_for_memory id={} needs={} reserved={} budget={}", next.id, needed, reserved_total_,
                  settings_.memory_budget);
  return ok;
}

void WorkerPool::register_locked(long long id, StopFlag& flag, long long needed) {
  running_[id] = &flag;
  started_[id] = std::chrono::steady_clock::now();
  reserved_[id] = needed;
  reserved_total_ += needed;
}

bool WorkerPool::disk_has_room() {
  if (settings_.min_free_disk <= 0) return true;
  const auto space = disk_space(settings_.data_dir);
  const bool low = space && space->available_bytes < settings_.min_free_disk;
  if (low != disk_was_low_) {
    if (low)
      spdlog::error("worker.disk_low free={} floor={} (--min-free-disk): no job starts until space is freed",
                    describe_bytes(space->available_bytes), describe_bytes(settings_.min_free_disk));
    else
      spdlog::info("worker.disk_ok free={}: jobs start again", describe_bytes(space ? space->available_bytes : 0));
    disk_was_low_ = low;
  }
  return !low;
}

std::optional<JobRecord> WorkerPool::wait_for_job(JobStore& store, int index, StopFlag& flag) {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    if (!disk_has_room()) {
      wake_.wait_for(lock, idle_poll);
      continue;
    }
    try {
      long long needed = 0;
      // The queue's head runs when its estimate fits beside the running jobs, or alone.
      if (auto job = store.claim_next_if("worker " + std::to_string(index),
                                         [&](const JobRecord& next) { return fits_locked(next, needed); },
                                         ClaimRules{.max_running_per_owner = settings_.max_running_per_user, .sweep = std::nullopt})) {
        register_locked(job->id, flag, needed);
        return job;
      }
      wake_.wait_for(lock, idle_poll);
    } catch (const std::exception& e) {
      spdlog::error("worker.claim_failed worker={} error={}", index, log_quoted(e.what()));
      wake_.wait_for(lock, error_backoff);
    }
  }
  return std::nullopt;
}

std::vector<std::unique_ptr<WorkerPool::Claimed>> WorkerPool::claim_siblings(JobStore& store, int index,
                                                                             const JobRecord& job) {
  std::vector<std::unique_ptr<Claimed>> siblings;
  std::lock_guard lock(mutex_);
  if (stopping_) return siblings;  // a job claimed now would miss the stop request's flags
  try {
    for (;;) {
      long long needed = 0;
      // The sweep's own children, whoever else waits: the cluster runs the array, not --workers.
      auto next = store.claim_next_if("worker " + std::to_string(index) + ", with its sweep's job array",
                                      [&](const JobRecord& n) { return fits_locked(n, needed); },
                                      ClaimRules{.sweep = job.sweep_id});
      if (!next) break;
      siblings.push_back(std::make_unique<Claimed>(std::move(*next)));
      register_locked(siblings.back()->job.id, siblings.back()->flag, needed);
    }
  } catch (const std::exception& e) {
    spdlog::error("worker.claim_failed worker={} error={}", index, log_quoted(e.what()));  // run those claimed so far
  }
  return siblings;
}

void WorkerPool::run_claimed(JobStore& store, int index, const JobRecord& job, const StopFlag& flag,
                             const std::shared_ptr<SlurmArray>& array) {
  spdlog::info("job.started id={} name={} worker={} attempt={}", job.id, log_quoted(job.name), index, job.attempts);
  try {
    const RunOutcome outcome = run_job(job, store, flag,
                                       {settings_.snapshots_root, settings_.checkpoint_every_s, settings_.job_executable,
                                        settings_.job_memory_limit, settings_.wisdom_file, settings_.max_attempts,
                                        settings_.slurm, array, settings_.max_job_wall_s});
    spdlog::info("job.{} id={} worker={}", to_string(outcome), job.id, index);
  } catch (const std::exception& e) {
    record_store_failure(store, job, index, e.what());
  }
  if (array) array->leave(job.id);  // it never got as far as joining: the others must not wait for it
  unregister(job.id);
}

void WorkerPool::unregister(long long id) {
  std::lock_guard lock(mutex_);
  running_.erase(id);
  started_.erase(id);
  reserved_total_ -= reserved_[id];
  reserved_.erase(id);
  wake_.notify_all();  // memory is free again: a waiting queue head may fit now
}

void WorkerPool::work(int index) {
  // A worker's commits need not survive a power cut: the outputs of a running job are discarded
  // when it is requeued, and a lost finish only means the job runs again. Without an fsync per
  // batch, writing samples costs next to nothing beside a step.
  JobStore store(settings_.db_file, Durability::normal);
  for (;;) {
    StopFlag flag;
    const auto job = wait_for_job(store, index, flag);
    if (!job) return;
    std::vector<std::unique_ptr<Claimed>> siblings;
    if (settings_.slurm && job->sweep_id) siblings = claim_siblings(store, index, *job);
    if (siblings.empty()) {
      run_claimed(store, index, *job, flag, nullptr);
    } else {
      std::vector<long long> ids = {job->id};
      for (const auto& s : siblings) ids.push_back(s->job.id);
      const auto array = std::make_shared<SlurmArray>(*job->sweep_id, ids, *settings_.slurm, settings_.job_executable);
      std::vector<std::thread> followers;
      for (const auto& s : siblings)
        followers.emplace_back([this, index, array, c = s.get()] {
          try {
            JobStore own(settings_.db_file, Durability::normal);  // a connection per thread
            run_claimed(own, index, c->job, c->flag, array);
          } catch (const std::exception& e) {  // the store would not even open: requeued at the next start
            array->leave(c->job.id);
            unregister(c->job.id);  // its flag dies with this worker's list
            spdlog::critical("job.unrecorded id={} error={}", c->job.id, log_quoted(e.what()));
          }
        });
      run_claimed(store, index, *job, flag, array);
      for (auto& t : followers) t.join();
    }
    save_wisdom(settings_.wisdom_file, "worker" + std::to_string(index));
  }
}

}  // namespace ghostflow::server
