#pragma once
// The cost model's question to the store: are the FFTW plans of this scene's solver already in
// this daemon's wisdom (store/fft_plan_table.hpp)? Kept apart from the cost model, which prices
// what it is told and knows nothing of SQLite.
#include "admission/cost_model.hpp"
#include "store/fft_plan_table.hpp"
#include "store/sqlite_db.hpp"

namespace ghostflow::server {

// The solvers this daemon's store records as planned; `db` must outlive the answer. A store that
// cannot answer says "not known" (the price of a first run).
KnownFftPlans fft_plans_recorded_in(Database& db);
// The record's key of the scene's solver.
FftPlanKey fft_plan_key(const sim::Scene& scene);

}  // namespace ghostflow::server
