#include "admission/known_fft_plans.hpp"

namespace ghostflow::server {

FftPlanKey fft_plan_key(const sim::Scene& sc) { return {sc.domain.grid, sc.numerics.threads, sc.flow.reynolds > 0}; }

KnownFftPlans fft_plans_recorded_in(Database& db) {
  return [&db](const sim::Scene& sc) {
    try {
      return fft_plans_recorded(db, fft_plan_key(sc), int(sc.numerics.planning));
    } catch (const SqliteError&) {
      return false;  // only a hint for the price
    }
  };
}

}  // namespace ghostflow::server
