#pragma once
// Files of the source tree that the schema tests read: schema/*.json, the examples, the cases.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ghostflow::test {

inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(GHOSTFLOW_SOURCE_DIR) / relative;
}

inline nlohmann::json load_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  return nlohmann::json::parse(in);
}

// NAME.json files of a folder, sorted, without the NAME.expect.json sidecars.
inline std::vector<std::filesystem::path> job_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".json" && !name.ends_with(".expect.json")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace ghostflow::test
