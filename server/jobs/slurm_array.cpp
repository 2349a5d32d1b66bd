#include "jobs/slurm_array.hpp"

#include "jobs/external_command.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

namespace ghostflow::server {

SlurmArray::SlurmArray(long long sweep_id, const std::vector<long long>& job_ids, SlurmSettings settings,
                       std::filesystem::path executable)
    : sweep_id_(sweep_id),
      size_(job_ids.size()),
      settings_(std::move(settings)),
      executable_(std::move(executable)),
      name_(array_submission_name(sweep_id, submission_token())),
      waiting_for_(job_ids.begin(), job_ids.end()) {}

std::string SlurmArray::join(long long job_id, const SlurmResources& resources) {
  std::unique_lock lock(mutex_);
  if (waiting_for_.erase(job_id) == 1) {
    joined_.push_back(job_id);
    resources_ = covering(resources_, resources);
  }
  submit_if_complete(lock);
  done_.wait(lock, [&] { return submitted_; });
  if (!error_.empty()) throw std::runtime_error(error_);
  const auto task = std::find(joined_.begin(), joined_.end(), job_id) - joined_.begin();
  return array_id_ + "_" + std::to_string(task);
}

void SlurmArray::leave(long long job_id) {
  std::unique_lock lock(mutex_);
  if (waiting_for_.erase(job_id) == 1) submit_if_complete(lock);
}

void SlurmArray::submit_if_complete(std::unique_lock<std::mutex>& lock) {
  if (!waiting_for_.empty() || submitted_) return;
  if (!joined_.empty()) {
    // Under the lock: the members that joined wait for this anyway, and nobody else may change
    // the list it submits.
    try {
      for (std::size_t task = 0; task < joined_.size(); ++task)
        write_submission_mark(SlurmJobFiles(settings_.dir, joined_[task]), {name_, task});
      const CommandOutput o =
          run_external("sbatch", sbatch_array_arguments(name_, sweep_id_, joined_, resources_, settings_, executable_));
      const std::string id = parsable_job_id(o.text);
      if (o.status != 0 || id.empty())
        error_ = "sbatch --array failed: " + o.text;
      else
        array_id_ = id;
    } catch (const std::exception& e) {
      error_ = std::string("could not submit the sweep's job array: ") + e.what();
    }
    spdlog::info("slurm.array_submitted sweep={} tasks={} array_id={}", sweep_id_, joined_.size(),
                 array_id_.empty() ? "-" : array_id_);
  }
  submitted_ = true;
  lock.unlock();
  done_.notify_all();
  lock.lock();
}

}  // namespace ghostflow::server
