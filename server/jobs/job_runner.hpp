#pragma once
// One claimed job, start to end: the stored spec -> a scene, the engine run through a StoreSink,
// and the outcome recorded (finished with its result, or requeued when the daemon is stopping).
#include "jobs/stop_flag.hpp"
#include "store/job_store.hpp"

#include <filesystem>

namespace ghostflow::server {

enum class RunOutcome { succeeded, failed, cancelled, requeued };
const char* to_string(RunOutcome o);

// VTK snapshots go to snapshots_root/<id>/ (emptied first: a requeued job starts over).
RunOutcome run_job(const JobRecord& job, JobStore& store, const StopFlag& stop,
                   const std::filesystem::path& snapshots_root);

}  // namespace ghostflow::server
