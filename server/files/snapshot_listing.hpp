#pragma once
// A job's VTK snapshots as they lie on disk (<data>/snapshots/<id>/<stem>_t<time>.vtk, written by
// the job's run): the files, their times (read from the names, which the run writes with %.6g),
// and the names under which the API serves them. A name is served only if it is in this listing,
// so that no request can name any other file (no "..", no other job's folder); the folder and its
// files are opened without following links (files/no_follow.hpp).
#include "files/no_follow.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ghostflow::server {

struct SnapshotFile {
  std::string name;  // "quick_t0.5.vtk"
  double t = 0;      // gamma_dot*t
  std::uintmax_t bytes = 0;
};

// <snapshots_root>/<id>, opened without following a link (empty when it is one, or is not there).
FileDescriptor open_snapshot_folder(const std::filesystem::path& snapshots_root, long long id);
// Sorted by time; empty when the folder is not open (a job that wrote none, or not yet).
std::vector<SnapshotFile> list_snapshots(const FileDescriptor& job_dir);

// "quick_t0.5.vtk" -> "quick_t0.5.vtp": the same snapshot in VTK's XML format, which ParaView's
// .pvd collections can hold (the legacy .vtk they cannot).
std::string xml_name_of(const std::string& vtk_name);

// What a name asked for under /v1/jobs/{id}/snapshots/ is: one of the listed files, its XML form,
// or the collection (`collection_name`, "<stem>.pvd").
struct SnapshotRequest {
  enum class Kind { vtk, vtp, collection } kind;
  const SnapshotFile* file = nullptr;  // for vtk and vtp
};
std::optional<SnapshotRequest> find_snapshot(const std::vector<SnapshotFile>& files, const std::string& name,
                                             const std::string& collection_name);

}  // namespace ghostflow::server
