#pragma once
// `ghostflowd schema [DIR]`: writes DIR/job.schema.json (generated whole from the field
// declarations) and the generated parts of DIR/result.schema.json (its series and final blocks,
// the motion regimes);
// with --check, writes nothing and fails naming each file that differs from what it would write.
// `ghostflowd errors`: the error table of docs/api.md, from the one table of error codes.
#include <filesystem>

namespace ghostflow::server {

int schema_command(const std::filesystem::path& dir, bool check);
int errors_command();

}  // namespace ghostflow::server
