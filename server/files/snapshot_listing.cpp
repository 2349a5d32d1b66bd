#include "files/snapshot_listing.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace ghostflow::server {

namespace {

constexpr std::string_view vtk_ext = ".vtk";

// "<stem>_t<time>.vtk" -> time; nullopt for any other name. The run's names hold letters, digits,
// '.', '-' and '_' only (file_stem_of); a name with anything else is none of its files, and would
// not be safe in a header or an XML attribute.
std::optional<double> time_of(const std::string& name) {
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') return std::nullopt;
  if (name.size() <= vtk_ext.size() || name.compare(name.size() - vtk_ext.size(), vtk_ext.size(), vtk_ext) != 0)
    return std::nullopt;
  const auto mark = name.rfind("_t");
  if (mark == std::string::npos) return std::nullopt;
  const char* first = name.data() + mark + 2;
  const char* last = name.data() + name.size() - vtk_ext.size();
  double t = 0;
  const auto [end, ec] = std::from_chars(first, last, t);
  if (ec != std::errc() || end != last || !std::isfinite(t)) return std::nullopt;
  return t;
}

}  // namespace

FileDescriptor open_snapshot_folder(const std::filesystem::path& snapshots_root, long long id) {
  return open_directory_in(open_directory(snapshots_root), std::to_string(id));
}

std::vector<SnapshotFile> list_snapshots(const FileDescriptor& job_dir) {
  std::vector<SnapshotFile> files;
  for (const auto& entry : regular_files_in(job_dir))
    if (const auto t = time_of(entry.name)) files.push_back({entry.name, *t, entry.bytes});
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
  return files;
}

std::string xml_name_of(const std::string& vtk_name) {
  return vtk_name.substr(0, vtk_name.size() - vtk_ext.size()) + ".vtp";
}

std::optional<SnapshotRequest> find_snapshot(const std::vector<SnapshotFile>& files, const std::string& name,
                                             const std::string& collection_name) {
  if (name == collection_name) return SnapshotRequest{SnapshotRequest::Kind::collection};
  for (const auto& f : files) {
    if (name == f.name) return SnapshotRequest{SnapshotRequest::Kind::vtk, &f};
    if (name == xml_name_of(f.name)) return SnapshotRequest{SnapshotRequest::Kind::vtp, &f};
  }
  return std::nullopt;
}

}  // namespace ghostflow::server
