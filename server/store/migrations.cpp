#include "store/migrations.hpp"

#include "embedded_resources.hpp"

#include <spdlog/spdlog.h>

namespace ghostflow::server {

int latest_schema_version() {
  int v = 0;
  for (const auto& m : embedded::migrations) v = std::max(v, m.version);
  return v;
}

int migrate(Database& db) {
  const int current = int(db.scalar("PRAGMA user_version"));
  const int latest = latest_schema_version();
  if (current > latest)
    throw SqliteError("the database has schema version " + std::to_string(current) +
                      ", newer than this ghostflowd knows (" + std::to_string(latest) +
                      "); run a newer ghostflowd on this data directory");
  for (const auto& m : embedded::migrations) {
    if (m.version <= current) continue;
    Transaction tx(db);
    db.exec(m.sql);
    // PRAGMA takes no bound parameters; the version is an integer from our own build.
    db.exec("PRAGMA user_version = " + std::to_string(m.version));
    tx.commit();
    spdlog::info("store.migrated version={} file={}", m.version, m.file);
  }
  return latest;
}

}  // namespace ghostflow::server
