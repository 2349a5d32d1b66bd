#pragma once
// A job as the store keeps it: one row of `jobs`, with the JSON columns left as text (the API
// parses only what a response needs).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ghostflow::server {

enum class JobStatus { queued, running, succeeded, failed, cancelled };

const char* to_string(JobStatus s);
std::optional<JobStatus> job_status_from(std::string_view s);
// succeeded, failed and cancelled: the job has a result and will not run again.
bool is_finished(JobStatus s);

struct JobRecord {
  long long id = 0;
  std::string name;
  JobStatus status = JobStatus::queued;
  int priority = 0;
  std::string spec;             // JSON as submitted
  std::string normalised_spec;  // JSON as it runs
  double created_at = 0;        // Unix seconds
  std::optional<double> started_at, finished_at;
  std::optional<std::string> error;     // JSON {"code", "message", ...}
  std::optional<std::string> progress;  // JSON, see jobs/store_sink.hpp
  int attempts = 0;
  std::optional<long long> sweep_id;          // the sweep this job is a child of
  std::optional<std::string> sweep_settings;  // JSON {"domain.grid": 64, ...} of this child
  std::optional<std::string> owner;           // the token user who submitted it; nullopt: anonymous
};

// A sweep: one submission expanded into child jobs (see spec/sweep.hpp).
struct SweepRecord {
  long long id = 0;
  std::string name;
  std::string spec;  // JSON as submitted, with "sweep"
  std::string axes;  // JSON [{"path", "values"}, ...]
  double created_at = 0;
  std::optional<std::string> owner;  // as for a job; its children have the same
};

struct JobEvent {
  double at = 0;
  std::string event;   // "submitted", "started", "requeued after restart", ...
  std::string detail;
};

// What a run produced since the last write, each item already serialised for its table.
struct SampleRow {
  long long seq = 0;
  double t = 0;
  std::string values_json;  // {"taylor_D": ..., "taylor_D@1": ..., ...}: capsule c > 0 as "column@c"
};
struct HistogramRow {
  long long seq = 0;
  double t = 0;
  double bin_width = 0;
  std::string centres, weights;  // JSON arrays
  int capsule = 0;
};
struct ProfileRow {
  long long seq = 0;
  double t = 0;
  std::string loops;  // JSON [[[x, y], ...], ...]
  int capsule = 0;
};
struct OutputBatch {
  std::vector<SampleRow> samples;
  std::vector<HistogramRow> histograms;
  std::vector<ProfileRow> profiles;
  bool empty() const { return samples.empty() && histograms.empty() && profiles.empty(); }
  void clear() {
    samples.clear();
    histograms.clear();
    profiles.clear();
  }
};

}  // namespace ghostflow::server
