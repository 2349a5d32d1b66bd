#include "token_command.hpp"

#include "auth/token_store.hpp"
#include "data_directory.hpp"
#include "store/migrations.hpp"
#include "store/unix_time.hpp"

#include <spdlog/fmt/fmt.h>
#include <sys/stat.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

namespace ghostflow::server {

namespace {

namespace fs = std::filesystem;

// The store of the data directory, brought to this binary's schema. `create`: make the directory
// and the store if they are not there yet (tokens may be created before the daemon first starts).
std::unique_ptr<Database> open_store(const TokenOptions& o, bool create) {
  const fs::path file = DataDirectory::database_in(o.data_dir);
  if (!create && !fs::exists(file)) {
    std::cerr << "ghostflowd token: no store at " << file.string() << " (is --data the daemon's data directory?)\n";
    return nullptr;
  }
  try {
    ::umask(077);  // the store holds every user's jobs: this user's alone (data_directory.hpp)
    fs::create_directories(o.data_dir);
    if (const auto problem = DataDirectory::ownership_problem(o.data_dir)) throw std::runtime_error("the data directory " + *problem);
    auto db = std::make_unique<Database>(file);
    migrate(*db);
    return db;
  } catch (const std::exception& e) {
    std::cerr << "ghostflowd token: cannot open " << file.string() << ": " << e.what() << '\n';
    return nullptr;
  }
}

std::string when(const std::optional<double>& t) { return t ? iso8601(*t).substr(0, 19) + "Z" : "-"; }

}  // namespace

int token_create(const TokenOptions& o) {
  if (const auto problem = user_name_problem(o.user)) {
    std::cerr << "ghostflowd token create: --user " << o.user << ": " << *problem << '\n';
    return 2;
  }
  auto db = open_store(o, true);
  if (!db) return 1;
  TokenStore tokens(*db);
  const bool first = !tokens.auth_locked();
  const GeneratedToken t = tokens.create(o.user, o.admin);
  std::cout << t.token << std::endl;
  std::cerr << "created token " << t.id << " for user " << o.user << (o.admin ? " (admin)" : "")
            << ". It is shown this once and stored only as a hash: give it to its user now (the CLI reads "
               "GHOSTFLOW_TOKEN).\n";
  if (first)
    std::cerr << "This is the first token of " << o.data_dir
              << ": from now on every API request to the daemon needs a token (GET /v1/health excepted), also "
                 "once every token is revoked.\n";
  return 0;
}

int token_list(const TokenOptions& o) {
  auto db = open_store(o, false);
  if (!db) return 1;
  TokenStore tokens(*db);
  std::cout << fmt::format("{:<12}  {:<24}  {:<5}  {:<20}  {:<20}  {}\n", "ID", "USER", "ADMIN", "CREATED", "LAST USED",
                           "REVOKED");
  for (const auto& t : tokens.list())
    std::cout << fmt::format("{:<12}  {:<24}  {:<5}  {:<20}  {:<20}  {}\n", t.id, t.user, t.admin ? "yes" : "no",
                             when(t.created_at), when(t.last_used_at), when(t.revoked_at));
  return 0;
}

int token_revoke(const TokenOptions& o) {
  if (o.id.empty() == o.user.empty()) {
    std::cerr << "ghostflowd token revoke: give a token id or --user NAME\n";
    return 2;
  }
  auto db = open_store(o, false);
  if (!db) return 1;
  TokenStore tokens(*db);
  const int n = o.user.empty() ? tokens.revoke(o.id) : tokens.revoke_user(o.user);
  const std::string what = o.user.empty() ? "token " + o.id : "tokens of user " + o.user;
  if (n == 0) {
    std::cerr << "ghostflowd token revoke: no active " << what << " (see ghostflowd token list)\n";
    return 1;
  }
  std::cerr << "revoked " << n << (n == 1 ? " token" : " tokens") << " (" << what
            << "); the daemon refuses it from its next request on\n";
  if (!tokens.any_active())
    std::cerr << "No token is left: the daemon answers every API request with 401 until a new one is made "
                 "(ghostflowd token create); only --auth off serves it without tokens.\n";
  return 0;
}

}  // namespace ghostflow::server
