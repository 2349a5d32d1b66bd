#include "store/fft_plan_table.hpp"

#include "store/unix_time.hpp"

namespace ghostflow::server {

void record_fft_plans(Database& db, const FftPlanKey& key, int effort) {
  db.prepare(
        "INSERT INTO fft_plans (grid, threads, navier_stokes, planning, recorded_at) VALUES (?1, ?2, ?3, ?4, ?5) "
        "ON CONFLICT (grid, threads, navier_stokes) DO UPDATE SET planning = max(planning, ?4), recorded_at = ?5")
      .bind_all(key.grid, key.threads, key.navier_stokes ? 1 : 0, effort, unix_now())
      .run();
}

bool fft_plans_recorded(Database& db, const FftPlanKey& key, int effort) {
  auto st = db.prepare(
      "SELECT 1 FROM fft_plans WHERE grid = ?1 AND threads = ?2 AND navier_stokes = ?3 AND planning >= ?4");
  st.bind_all(key.grid, key.threads, key.navier_stokes ? 1 : 0, effort);
  return st.step();
}

void forget_fft_plans(Database& db) { db.exec("DELETE FROM fft_plans"); }

}  // namespace ghostflow::server
