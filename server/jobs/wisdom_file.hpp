#pragma once
// FFTW wisdom in the data directory: the plans FFTW measured for earlier jobs, so that a job on a
// grid seen before skips the planner's measurements (0.2-0.5 s at 24^3-64^3 with FFTW_MEASURE,
// seconds at 128^3 and above). Every job process loads it before its job and saves it after (the
// plans are made there, not in the daemon); the daemon loads it at start and saves it at stop.
#include <filesystem>
#include <string>

namespace ghostflow::server {

// A missing file is normal (first start); an unreadable one is logged and ignored.
void load_wisdom(const std::filesystem::path& file);
// Merges what `file` holds now (other processes' wisdom saved since this one loaded it) into this
// process's wisdom, then writes it to a temporary beside `file` and renames it over it, so a crash
// mid-write never leaves a truncated file. `writer` tells concurrent writers' temporaries apart.
// Two writers at the same instant may still drop each other's newest plans (one rename wins):
// those grids are planned again once.
void save_wisdom(const std::filesystem::path& file, const std::string& writer);

}  // namespace ghostflow::server
