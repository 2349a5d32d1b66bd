// `ghostflow whoami`: the caller as the daemon sees them (GET /v1/users/me): user, quotas, usage.
#include "commands.hpp"

#include "exit_codes.hpp"
#include "user_view.hpp"

#include <iostream>

namespace ghostflow::cli {

int cmd_whoami(const ApiClient& api, const CliOptions& o) {
  const nlohmann::json me = api.me();
  if (o.as_json) std::cout << me.dump(2) << '\n';
  else std::cout << user_text(me);
  return exit_code::ok;
}

}  // namespace ghostflow::cli
