// The record of planned solvers: what a succeeded job planned is known for its grid, thread count
// and solver kind, at its effort and the weaker ones, and nothing else is; forgetting empties it.
#include "migrated_store.hpp"
#include "store/fft_plan_table.hpp"
#include "store/job_store.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::server;
using ghostflow::test::MigratedStore;

namespace {
constexpr int estimate = 0, measure = 1, patient = 2;
}

TEST_CASE("a solver's plans are known at the effort they were made with and the weaker ones, for its grid, thread count "
          "and kind only",
          "[store]") {
  MigratedStore m;
  JobStore store(m.path);
  Database& db = store.db();
  const FftPlanKey stokes{64, 2, false};
  CHECK_FALSE(fft_plans_recorded(db, stokes, estimate));
  record_fft_plans(db, stokes, measure);
  CHECK(fft_plans_recorded(db, stokes, estimate));
  CHECK(fft_plans_recorded(db, stokes, measure));
  CHECK_FALSE(fft_plans_recorded(db, stokes, patient));  // MEASURE wisdom does not serve PATIENT
  CHECK_FALSE(fft_plans_recorded(db, {64, 1, false}, measure));  // FFTW's threaded plans are other problems
  CHECK_FALSE(fft_plans_recorded(db, {48, 2, false}, measure));
  CHECK_FALSE(fft_plans_recorded(db, {64, 2, true}, measure));  // Navier-Stokes transforms in place
  record_fft_plans(db, {64, 2, true}, estimate);
  CHECK(fft_plans_recorded(db, {64, 2, true}, estimate));
  CHECK(fft_plans_recorded(db, stokes, measure));  // the Stokes row kept beside it
}

TEST_CASE("a weaker planning after a stronger one keeps the stronger, and forgetting empties the record", "[store]") {
  MigratedStore m;
  JobStore store(m.path);
  Database& db = store.db();
  const FftPlanKey key{32, 1, false};
  record_fft_plans(db, key, patient);
  record_fft_plans(db, key, estimate);
  CHECK(fft_plans_recorded(db, key, patient));
  forget_fft_plans(db);
  CHECK_FALSE(fft_plans_recorded(db, key, estimate));
}
