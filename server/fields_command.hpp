#pragma once
// `ghostflowd fields`: the job-spec field table, generated from the spec layer's declarations
// (the same ones that validate jobs and feed GET /v1/schema), as Markdown for docs/jobs.md or JSON.
#include <string>

namespace ghostflow::server {

int fields_command(const std::string& format);

}  // namespace ghostflow::server
