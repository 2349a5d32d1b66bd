#pragma once
// A sweep's children submitted to Slurm together, as one job array (`ghostflowd serve --executor
// slurm`): one sbatch for the sweep instead of one per child, one array id the cluster's users and
// `scancel` see, and the scheduler free to start the tasks as nodes free up. Each child's runner
// (its own thread, jobs/worker_pool.cpp) writes its request file as for a single job, then
// join()s; the last child to join submits `sbatch --array` for the children that joined, with
// resources that cover every one of them, and each gets its task's Slurm id,
// "<array id>_<task>". Before sbatch, each child's files get its SubmissionMark (the array's
// name and the child's task), so that a daemon that dies before the children have written their
// Slurm ids finds the array again at its next start. A child that ends before it joins (its stored spec no longer parses,
// say) leave()s, so that the others do not wait for it.
#include "jobs/slurm_job.hpp"

#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace ghostflow::server {

class SlurmArray {
 public:
  SlurmArray(long long sweep_id, const std::vector<long long>& job_ids, SlurmSettings settings,
             std::filesystem::path executable);

  // Blocks until the array is submitted; returns this child's Slurm id. Throws with sbatch's
  // answer when the submission failed.
  std::string join(long long job_id, const SlurmResources& resources);
  // This child will not join (idempotent; nothing after a join).
  void leave(long long job_id);

  std::size_t size() const { return size_; }
  // The array's submission name (--job-name), chosen when the array is made, so that each child
  // can write it down before the array exists (SlurmJobNotes::submitting).
  const std::string& name() const { return name_; }

 private:
  void submit_if_complete(std::unique_lock<std::mutex>& lock);

  const long long sweep_id_;
  const std::size_t size_;
  const SlurmSettings settings_;
  const std::filesystem::path executable_;
  const std::string name_;
  std::mutex mutex_;
  std::condition_variable done_;
  std::set<long long> waiting_for_;  // neither joined nor left yet
  std::vector<long long> joined_;    // task i runs joined_[i]
  SlurmResources resources_;
  bool submitted_ = false;
  std::string array_id_, error_;
};

}  // namespace ghostflow::server
