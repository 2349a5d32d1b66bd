#pragma once
// `ghostflowd token create | list | revoke`: the operator's hands on the tokens table of a data
// directory (auth/token_store.hpp). It works while the daemon runs, and a change counts at the
// daemon's next request: the first token created turns on the need for one.
#include <string>

namespace ghostflow::server {

struct TokenOptions {
  std::string data_dir = "ghostflow-data";
  std::string user;  // create; revoke --user
  bool admin = false;
  std::string id;    // revoke ID
};

// Prints the new token on stdout (and nothing else there), what it is on stderr. Exit status 0;
// 1 if the store cannot be opened; 2 for a bad user name.
int token_create(const TokenOptions& o);
// One line per token (never the token itself): id, user, admin, created, last used, revoked.
int token_list(const TokenOptions& o);
// By id, or every token of --user. Exit status 0 if any token was revoked, 1 if none matched, 2
// if neither an id nor a user is given.
int token_revoke(const TokenOptions& o);

}  // namespace ghostflow::server
