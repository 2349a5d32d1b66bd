#pragma once
// FFTW wisdom in the data directory: the plans FFTW measured for earlier jobs, so that a job on a
// grid seen before skips the planner's measurements. Loaded once at start, saved after each job.
#include <filesystem>
#include <string>

namespace ghostflow::server {

// A missing file is normal (first start); an unreadable one is logged and ignored.
void load_wisdom(const std::filesystem::path& file);
// Written to a temporary beside `file` and renamed over it, so a crash mid-write never leaves a
// truncated file. `writer` tells concurrent writers' temporaries apart.
void save_wisdom(const std::filesystem::path& file, const std::string& writer);

}  // namespace ghostflow::server
