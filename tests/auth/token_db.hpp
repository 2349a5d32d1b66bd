#pragma once
// A migrated store of its own for one test, with a connection and the token store on it.
#include "../store/migrated_store.hpp"
#include "auth/token_store.hpp"

namespace ghostflow::test {

struct TokenDb : MigratedStore {
  server::Database db{path};
  server::TokenStore tokens{db};
};

}  // namespace ghostflow::test
