#include "snapshot_download.hpp"

#include "commands.hpp"
#include "file_io.hpp"

#include <algorithm>
#include <cctype>
#include <iostream>

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

std::string string_at(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

void save(const ApiClient& api, const json& entry, const std::filesystem::path& dir, int& written) {
  const std::string name = string_at(entry, "name"), url = string_at(entry, "url");
  if (!is_plain_file_name(name) || url.empty())
    throw ConnectionError(api.server().text, "the snapshot listing names a file '" + name + "' that is not a plain file name");
  write_output((dir / name).string(), api.download(url));
  ++written;
}

}  // namespace

bool is_plain_file_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '.' || c == '-' || c == '_';
  });
}

int download_snapshots(const ApiClient& api, const std::string& id, const std::filesystem::path& dir) {
  const json listing = api.snapshots(id);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw LocalError("cannot create '" + dir.string() + "': " + ec.message());
  int written = 0;
  const json snapshots = listing.value("snapshots", json::array());
  for (const auto& s : snapshots) {
    save(api, s, dir, written);
    if (s.contains("vtp")) save(api, s["vtp"], dir, written);
  }
  if (!snapshots.empty() && listing.contains("collection")) save(api, listing["collection"], dir, written);
  return written;
}

}  // namespace ghostflow::cli
