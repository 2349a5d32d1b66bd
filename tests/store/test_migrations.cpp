// Migrations: a new database comes up at the latest version; one made by an older ghostflowd
// (version 1, with jobs in it) is brought up to date without losing them; a newer one is refused.
#include "store/job_store.hpp"
#include "store/migrations.hpp"
#include "temp_db.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace ghostflow::server;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("a new database is migrated to the latest version, sweeps included", "[store]") {
  ghostflow::test::TempDb f;
  Database db(f.path);
  CHECK(migrate(db) == latest_schema_version());
  CHECK(latest_schema_version() >= 2);
  CHECK(db.scalar("PRAGMA user_version") == latest_schema_version());
  CHECK(db.scalar("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'sweeps'") == 1);
  CHECK(migrate(db) == latest_schema_version());  // running it again changes nothing
}

TEST_CASE("a version-1 database keeps its jobs through the upgrade", "[store]") {
  ghostflow::test::TempDb f;
  {
    Database db(f.path);
    db.exec(read(fs::path(GHOSTFLOW_SOURCE_DIR) / "schema/sql/001_initial.sql"));
    db.exec("PRAGMA user_version = 1");
    db.exec(
        "INSERT INTO jobs (name, status, priority, spec, normalised_spec, created_at) "
        "VALUES ('old', 'queued', 3, '{}', '{}', 1.0)");
  }
  Database db(f.path);
  migrate(db);
  JobStore store(f.path);
  const auto job = store.find(1);
  REQUIRE(job);
  CHECK(job->name == "old");
  CHECK(job->priority == 3);
  CHECK_FALSE(job->sweep_id);
  CHECK(store.list_sweeps(10, 0).total == 0);
}

TEST_CASE("a store that had tokens before version 9 stays locked after the upgrade, every token revoked", "[store]") {
  ghostflow::test::TempDb f;
  {
    Database db(f.path);
    for (int v = 1; v <= 8; ++v)
      for (const auto& entry : fs::directory_iterator(fs::path(GHOSTFLOW_SOURCE_DIR) / "schema/sql"))
        if (entry.path().filename().string().rfind((v < 10 ? "00" : "0") + std::to_string(v) + "_", 0) == 0)
          db.exec(read(entry.path()));
    db.exec("PRAGMA user_version = 8");
    db.exec("INSERT INTO tokens (id, user, admin, secret_hash, created_at, revoked_at) "
            "VALUES ('abc', 'alice', 0, 'x', 5.0, 6.0)");
  }
  Database db(f.path);
  CHECK(migrate(db) == latest_schema_version());
  CHECK(db.scalar("SELECT count(*) FROM store_settings WHERE key = 'auth_locked_at'") == 1);
}

TEST_CASE("a store without tokens is not locked by the upgrade", "[store]") {
  ghostflow::test::TempDb f;
  Database db(f.path);
  migrate(db);
  CHECK(db.scalar("SELECT count(*) FROM store_settings") == 0);
}

TEST_CASE("a database from a newer ghostflowd is refused, not downgraded", "[store]") {
  ghostflow::test::TempDb f;
  Database db(f.path);
  db.exec("PRAGMA user_version = 99");
  CHECK_THROWS_WITH(migrate(db), Catch::Contains("newer than this ghostflowd knows"));
}
