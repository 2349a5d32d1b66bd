#include "user_view.hpp"

#include "text_format.hpp"

#include <cmath>
#include <cstdio>

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

double number(const json& j, const json::json_pointer& p) {
  return j.contains(p) && j.at(p).is_number() ? j.at(p).get<double>() : 0.0;
}

}  // namespace

std::string format_bytes(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int u = 0;
  while (std::fabs(bytes) >= 1024 && u < 5) {
    bytes /= 1024;
    ++u;
  }
  char text[32];
  if (u == 0) std::snprintf(text, sizeof text, "%.0f bytes", bytes);
  else std::snprintf(text, sizeof text, bytes < 10 ? "%.1f %s" : "%.0f %s", bytes, units[u]);
  return text;
}

std::string user_text(const json& me) {
  std::string out = "user:     ";
  const bool named = me.contains("user") && me["user"].is_string();
  out += named ? me["user"].get<std::string>() : std::string("anonymous (a daemon that needs no token)");
  if (me.value("admin", false)) out += " (admin: sees every user's jobs)";
  out += "\nauth:     " + me.value("auth", std::string("?")) + "\n";
  out += "jobs:     " + format_count(number(me, "/usage/queued"_json_pointer)) + " queued, " +
         format_count(number(me, "/usage/running"_json_pointer)) + " running, " +
         format_count(number(me, "/usage/jobs"_json_pointer)) + " kept in all\n";
  const double used = number(me, "/usage/total_bytes"_json_pointer);
  out += "storage:  " + format_bytes(used);
  const json::json_pointer quota("/quotas/max_stored_bytes");
  if (me.contains(quota) && me.at(quota).is_number() && me.at(quota).get<double>() > 0) {
    const double q = me.at(quota).get<double>();
    out += " of " + format_bytes(q) + " (" + format_percent(used / q) + ")";
  }
  out += ": " + format_bytes(number(me, "/usage/stored_bytes"_json_pointer)) + " in the store, " +
         format_bytes(number(me, "/usage/snapshot_bytes"_json_pointer)) + " of snapshots\n";
  if (me.contains("quotas") && me["quotas"].is_object())
    out += "quotas:   " + format_count(number(me, "/quotas/max_jobs"_json_pointer)) +
           " jobs queued or running, priority at most " + format_count(number(me, "/quotas/max_priority"_json_pointer)) +
           "\n";
  else
    out += "quotas:   none (only the daemon's own limits)\n";
  const double wall = number(me, "/fair_share/max_job_wall_s"_json_pointer);
  out += "share:    at most " + format_count(number(me, "/fair_share/max_running"_json_pointer)) +
         " of the workers while another user waits; runs of " +
         (wall > 0 ? "at most " + format_duration(wall) : "any length") + "\n";
  return out;
}

}  // namespace ghostflow::cli
