// The record of planned grids: what a succeeded job planned is known for its grid and thread
// count, at its effort and the weaker ones, and nothing else is; forgetting empties it.
#include "migrated_store.hpp"
#include "store/fft_plan_table.hpp"
#include "store/job_store.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::server;
using ghostflow::test::MigratedStore;

namespace {
constexpr int estimate = 0, measure = 1, patient = 2;
}

TEST_CASE("a grid's plans are known at the effort they were made with and the weaker ones, for its thread count only",
          "[store]") {
  MigratedStore m;
  JobStore store(m.path);
  Database& db = store.db();
  CHECK_FALSE(fft_plans_recorded(db, 64, 2, estimate));
  record_fft_plans(db, 64, 2, measure);
  CHECK(fft_plans_recorded(db, 64, 2, estimate));
  CHECK(fft_plans_recorded(db, 64, 2, measure));
  CHECK_FALSE(fft_plans_recorded(db, 64, 2, patient));  // MEASURE wisdom does not serve PATIENT
  CHECK_FALSE(fft_plans_recorded(db, 64, 1, measure));  // FFTW's threaded plans are other problems
  CHECK_FALSE(fft_plans_recorded(db, 48, 2, measure));
}

TEST_CASE("a weaker planning after a stronger one keeps the stronger, and forgetting empties the record", "[store]") {
  MigratedStore m;
  JobStore store(m.path);
  Database& db = store.db();
  record_fft_plans(db, 32, 1, patient);
  record_fft_plans(db, 32, 1, estimate);
  CHECK(fft_plans_recorded(db, 32, 1, patient));
  forget_fft_plans(db);
  CHECK_FALSE(fft_plans_recorded(db, 32, 1, estimate));
}
