#include "api/snapshot_endpoints.hpp"

#include "api/api_error.hpp"
#include "api/job_endpoints.hpp"
#include "api/snapshot_formats.hpp"
#include "files/snapshot_listing.hpp"
#include "run_sink.hpp"

#include <memory>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;

std::string base_url(long long id) { return "/v1/jobs/" + std::to_string(id) + "/snapshots/"; }
std::string collection_name(const JobRecord& job) { return file_stem_of(job.name) + ".pvd"; }


ApiResponse download(std::string content_type, std::string body, const std::string& name) {
  ApiResponse r{200, std::move(content_type), std::move(body), {}};
  r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + name + "\"");
  return r;
}

// A legacy VTK file converted to VTK XML is read whole: larger than this, it is served as .vtk only.
constexpr std::uintmax_t max_converted_bytes = std::uintmax_t(1) << 30;

ApiResponse gone(const std::string& name) {
  return api_error("unknown_snapshot", "snapshot '" + name + "' is not there (any more): the job may have been rerun or "
                                "is writing it; list the snapshots again");
}

}  // namespace

ApiResponse job_snapshots(ApiContext& ctx, const ApiCall& call) {
  const auto job = ctx.store.find(call.id);
  if (!job) return unknown_job(call.id);
  const std::string base = base_url(call.id);
  json list = json::array();
  for (const auto& f : list_snapshots(open_snapshot_folder(ctx.snapshots_root, call.id))) {
    const std::string vtp = xml_name_of(f.name);
    list.push_back({{"name", f.name}, {"t", f.t}, {"bytes", f.bytes}, {"url", base + f.name},
                    {"vtp", {{"name", vtp}, {"url", base + vtp}}}});
  }
  const std::string pvd = collection_name(*job);
  return json_response(200, {{"id", std::to_string(job->id)},
                             {"status", to_string(job->status)},
                             {"snapshots", list},
                             {"collection", {{"name", pvd}, {"url", base + pvd}}}});
}

ApiResponse job_snapshot_file(ApiContext& ctx, const ApiCall& call) {
  const auto job = ctx.store.find(call.id);
  if (!job) return unknown_job(call.id);
  const std::string& name = call.target.segments.back();
  const FileDescriptor folder = open_snapshot_folder(ctx.snapshots_root, call.id);
  const auto files = list_snapshots(folder);
  const auto found = find_snapshot(files, name, collection_name(*job));
  if (!found)
    return api_error("unknown_snapshot", "job " + std::to_string(call.id) + " has no snapshot file '" + name +
                                             "'; GET /v1/jobs/" + std::to_string(call.id) + "/snapshots lists them");
  using Kind = SnapshotRequest::Kind;
  if (found->kind == Kind::collection) {
    std::vector<std::pair<double, std::string>> datasets;
    for (const auto& f : files) datasets.emplace_back(f.t, xml_name_of(f.name));
    return download("application/xml", pvd_collection(datasets), name);
  }
  // Opened here, without following a link: the connection streams what this descriptor reads.
  auto file = std::make_shared<FileDescriptor>(open_file_in(folder, found->file->name));
  if (!*file) return gone(name);
  if (found->kind == Kind::vtk) {
    // Streamed from disk by the connection (a snapshot may be tens of MB).
    auto r = download("application/octet-stream", "", name);
    r.file = std::move(file);
    return r;
  }
  const auto vtk = read_all(*file, max_converted_bytes);
  if (!vtk) return gone(name);
  auto vtp = vtp_from_legacy_vtk(*vtk);
  if (!vtp) return gone(name);
  return download("application/xml", std::move(*vtp), name);
}

}  // namespace ghostflow::server
