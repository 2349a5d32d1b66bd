#include "error_report.hpp"

#include "access_token.hpp"
#include "api_client.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

#include <nlohmann/json.hpp>

namespace ghostflow::cli {

namespace {

const char* meaning_of(int status) {
  switch (status) {
    case 400: return "malformed request";
    case 401: return "not authorised";
    case 404: return "not found";
    case 409: return "not possible in the job's current state";
    case 413: return "request too large";
    case 422: return "invalid job";
    case 429: return "over your quota";
    case 503: return "the daemon is busy";
    default: return status >= 500 ? "the daemon failed" : "refused";
  }
}

}  // namespace

int report_error(std::exception_ptr e, std::ostream& err) {
  try {
    std::rethrow_exception(e);
  } catch (const ApiError& a) {
    err << "ghostflow: " << meaning_of(a.status) << " (HTTP " << a.status << ")\n";
    for (const auto& d : a.details) {
      err << "  ";
      if (!d.path.empty()) err << d.path << ": ";
      err << d.message;
      if (!d.code.empty()) err << " [" << d.code << "]";
      err << '\n';
    }
    if (a.status == 401)
      err << "  set " << token_variable << " to your token for this daemon (its operator makes one with "
          << "`ghostflowd token create --data DIR --user NAME`)\n";
    return a.status >= 500 ? exit_code::unreachable : exit_code::refused;
  } catch (const ConnectionError& c) {
    err << "ghostflow: cannot reach the daemon at " << c.url << " (" << c.reason << ")\n";
    if (c.refused)
      err << "  is it running? start one with `ghostflowd serve`, or point --server or GHOSTFLOW_URL at it\n";
    return exit_code::unreachable;
  } catch (const TokenError& t) {
    err << "ghostflow: " << t.what() << '\n';
    return exit_code::usage;
  } catch (const UrlError& u) {
    err << "ghostflow: bad server URL: " << u.what() << '\n';
    return exit_code::usage;
  } catch (const LocalError& l) {
    err << "ghostflow: " << l.what() << '\n';
    return exit_code::job_failed;
  } catch (const nlohmann::json::exception& j) {
    err << "ghostflow: unexpected answer from the daemon: " << j.what() << '\n';
    return exit_code::unreachable;
  } catch (const std::exception& x) {
    err << "ghostflow: " << x.what() << '\n';
    return exit_code::job_failed;
  }
}

}  // namespace ghostflow::cli
