#pragma once
// Brings a database to the schema this daemon was built with: the embedded schema/sql/NNN_*.sql
// files whose NNN exceeds PRAGMA user_version run in order, each in its own transaction together
// with the bump of user_version, so a crash leaves the database at a whole version.
#include "store/sqlite_db.hpp"

namespace ghostflow::server {

// Returns the schema version now in place. Throws if the database is newer than this daemon
// (an older binary must not write to a schema it does not know).
int migrate(Database& db);

// The version the embedded migrations lead to.
int latest_schema_version();

}  // namespace ghostflow::server
