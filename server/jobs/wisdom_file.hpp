#pragma once
// FFTW wisdom in the data directory: the plans FFTW measured for earlier jobs, so that a job on a
// grid seen before skips the planner's measurements (0.2-0.5 s at 24^3-64^3 with FFTW_MEASURE,
// seconds at 128^3 and above). Every job process loads it before its job and saves it after (the
// plans are made there, not in the daemon); the daemon loads it at start and saves it at stop.
#include "store/sqlite_db.hpp"

#include <filesystem>
#include <string>

namespace ghostflow::server {

// A missing file is normal (first start); an unreadable one is logged and ignored. True when the
// file was read.
bool load_wisdom(const std::filesystem::path& file);
// Merges what `file` holds now (other processes' wisdom saved since this one loaded it) into this
// process's wisdom, then writes it to a temporary beside `file` and renames it over it, so a crash
// mid-write never leaves a truncated file. `writer` tells concurrent writers' temporaries apart.
// Two writers at the same instant may still drop each other's newest plans (one rename wins):
// those grids are planned again once.
void save_wisdom(const std::filesystem::path& file, const std::string& writer);

// At a start: the store's record of planned grids (store/fft_plan_table.hpp) is emptied unless the
// wisdom file the jobs will read is usable (not deleted, unreadable or under a new --slurm-dir),
// so that no job is priced as if its plans were in it.
void forget_fft_plans_unless(Database& db, bool wisdom_usable, const std::filesystem::path& wisdom_file);

}  // namespace ghostflow::server
