#include "schema_command.hpp"

#include "spec/job_schema.hpp"
#include "spec/json_layout.hpp"
#include "wire/error_codes.hpp"
#include "wire/result_schema.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

namespace ghostflow::server {

namespace {

using ojson = nlohmann::ordered_json;

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The result schema as it should be: the file's own text, with its generated blocks replaced.
std::string result_schema_text(const std::filesystem::path& file) {
  const std::string now = file_text(file);
  if (now.empty()) throw std::runtime_error(file.string() + ": cannot be read (its hand-written parts are kept)");
  ojson schema = ojson::parse(now);
  schema["$defs"]["series"] = wire::series_schema();
  schema["$defs"]["final"] = wire::final_schema();
  schema["$defs"]["motion"]["properties"]["regime"] = wire::motion_regime_schema();
  return spec::layout_json(schema);
}

}  // namespace

int schema_command(const std::filesystem::path& dir, bool check) {
  try {
    const std::pair<std::filesystem::path, std::string> files[] = {
        {dir / "job.schema.json", spec::layout_json(spec::job_schema())},
        {dir / "result.schema.json", result_schema_text(dir / "result.schema.json")},
    };
    int differ = 0;
    for (const auto& [file, text] : files) {
      if (file_text(file) == text) continue;
      if (check) {
        std::cerr << file.string() << " differs from what `ghostflowd schema " << dir.string() << "` writes\n";
        ++differ;
        continue;
      }
      std::ofstream(file, std::ios::binary) << text;
      std::cerr << "wrote " << file.string() << "\n";
    }
    return differ ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "ghostflowd schema: " << e.what() << "\n";
    return 2;
  }
}

int errors_command() {
  std::cout << "| status | code | from | when |\n| --- | --- | --- | --- |\n";
  for (const auto& e : wire::error_codes())
    std::cout << "| " << (e.http_status ? std::to_string(e.http_status) : std::string("job result")) << " | `" << e.code
              << "` | " << wire::to_string(e.source) << " | " << e.meaning << " |\n";
  return 0;
}

}  // namespace ghostflow::server
