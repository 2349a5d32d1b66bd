#include "sweep_settings.hpp"

namespace ghostflow::cli {

using json = nlohmann::json;

std::vector<std::string> axis_paths(const json& axes) {
  std::vector<std::string> paths;
  if (!axes.is_array()) return paths;
  for (const auto& a : axes)
    if (a.is_object() && a.contains("path") && a["path"].is_string()) paths.push_back(a["path"].get<std::string>());
  return paths;
}

std::string setting_text(const json& settings, const std::string& path) {
  if (!settings.is_object()) return "-";
  const auto it = settings.find(path);
  if (it == settings.end() || it->is_null()) return "-";
  return it->is_string() ? it->get<std::string>() : it->dump();
}

std::string short_path(const std::string& path) {
  const auto last = path.rfind('.');
  if (last == std::string::npos) return path;
  if (path.size() - last - 1 > 1) return path.substr(last + 1);
  const auto before = last == 0 ? std::string::npos : path.rfind('.', last - 1);
  return before == std::string::npos ? path : path.substr(before + 1);
}

std::string settings_label(const json& settings, const std::vector<std::string>& paths) {
  std::string label;
  for (const auto& p : paths) label += (label.empty() ? "" : ", ") + short_path(p) + " " + setting_text(settings, p);
  return label;
}

}  // namespace ghostflow::cli
