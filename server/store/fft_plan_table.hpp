#pragma once
// The fft_plans table (schema/sql/008_fft_plans.sql): the grids (and thread counts) whose FFTW
// plans this daemon's wisdom file holds, because a job on them succeeded. FFTW's measured planning
// costs a solver 0.2-2 s the first time (24^3-128^3 here) and the reading of its wisdom next to
// nothing after, so the cost model (api/cost_model.hpp) asks here before pricing it. A row
// says what a job planned, not what the wisdom file still holds: serve empties the table when it
// starts and finds no wisdom file.
#include "store/sqlite_db.hpp"

namespace ghostflow::server {

// `effort`: the planning effort as its rank, 0 estimate, 1 measure, 2 patient (sim::FftPlanning);
// a row keeps the strongest one recorded for its grid and threads.
void record_fft_plans(Database& db, int grid, int threads, int effort);
// Whether plans of at least `effort` were recorded for this grid and thread count (FFTW's wisdom
// from a stronger effort serves a weaker one).
bool fft_plans_recorded(Database& db, int grid, int threads, int effort);
void forget_fft_plans(Database& db);

}  // namespace ghostflow::server
