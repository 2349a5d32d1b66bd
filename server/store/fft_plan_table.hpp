#pragma once
// The fft_plans table (schema/sql/008_fft_plans.sql): the grids (and thread counts) whose FFTW
// plans this daemon's wisdom file holds, because a job on them succeeded. FFTW's measured planning
// costs a solver 0.2-2 s the first time (24^3-128^3 here) and the reading of its wisdom next to
// nothing after, so the cost model (admission/cost_model.hpp) asks here before pricing it. A row
// says what a job planned, not what the wisdom file still holds: serve empties the table when it
// starts and finds no wisdom file.
#include "store/sqlite_db.hpp"

namespace ghostflow::server {

// The plans of one solver: its grid, thread count and kind (Navier-Stokes transforms in place,
// Stokes out of place and pruned: other problems to FFTW).
struct FftPlanKey {
  int grid = 0, threads = 1;
  bool navier_stokes = false;
};

// `effort`: the planning effort as its rank, 0 estimate, 1 measure, 2 patient (sim::FftPlanning);
// a row keeps the strongest one recorded for its key.
void record_fft_plans(Database& db, const FftPlanKey& key, int effort);
// Whether plans of at least `effort` were recorded for this key (FFTW's wisdom from a stronger
// effort serves a weaker one).
bool fft_plans_recorded(Database& db, const FftPlanKey& key, int effort);
void forget_fft_plans(Database& db);

}  // namespace ghostflow::server
