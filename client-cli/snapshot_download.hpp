#pragma once
// `ghostflow fetch ID --what snapshots -o DIR`: every snapshot of a job as the daemon lists it
// (the run's legacy .vtk and its VTK XML .vtp), and the ParaView collection (.pvd) of the .vtp
// files, written side by side into DIR so that ParaView opens DIR/<name>.pvd as one time series.
#include "api_client.hpp"

#include <filesystem>
#include <string>

namespace ghostflow::cli {

// True when `name` is a plain file name a listing may give (no folder part, no "..", nothing but
// letters, digits, '.', '-' and '_'): the files land in DIR and nowhere else whatever a server says.
bool is_plain_file_name(const std::string& name);

// Creates `dir` if needed; returns how many files it wrote.
int download_snapshots(const ApiClient& api, const std::string& id, const std::filesystem::path& dir);

}  // namespace ghostflow::cli
