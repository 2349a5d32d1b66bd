#include "store/fft_plan_table.hpp"

#include "store/unix_time.hpp"

namespace ghostflow::server {

void record_fft_plans(Database& db, int grid, int threads, int effort) {
  db.prepare(
        "INSERT INTO fft_plans (grid, threads, planning, recorded_at) VALUES (?1, ?2, ?3, ?4) "
        "ON CONFLICT (grid, threads) DO UPDATE SET planning = max(planning, ?3), recorded_at = ?4")
      .bind_all(grid, threads, effort, unix_now())
      .run();
}

bool fft_plans_recorded(Database& db, int grid, int threads, int effort) {
  auto st = db.prepare("SELECT 1 FROM fft_plans WHERE grid = ?1 AND threads = ?2 AND planning >= ?3");
  st.bind_all(grid, threads, effort);
  return st.step();
}

void forget_fft_plans(Database& db) { db.exec("DELETE FROM fft_plans"); }

}  // namespace ghostflow::server
