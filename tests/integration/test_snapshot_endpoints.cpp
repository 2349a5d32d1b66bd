// GET /v1/jobs/{id}/snapshots and .../snapshots/{name}: the listing of a job's VTK files, each
// file byte for byte as the run wrote it, its VTK XML form, the ParaView collection of them, and
// no other file whatever the name asks for.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

json listing(const Daemon& d, const std::string& id) {
  const auto r = d.get("/v1/jobs/" + id + "/snapshots");
  INFO(r.body);
  REQUIRE(r.status == 200);
  return r.json();
}

}  // namespace

TEST_CASE("a job's snapshots are listed with their times and sizes, and download as written", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  json job = tiny_job(0.04, "snap");
  job["outputs"]["snapshots"] = {{"times", {0.0, 0.02, 0.04}}};
  const std::string id = submit_and_finish(d, job, 60s);

  const json list = listing(d, id);
  const json& snaps = list.at("snapshots");
  REQUIRE(snaps.size() == 3);
  CHECK(snaps[0].at("t") == 0.0);
  CHECK(snaps[1].at("t") == 0.02);
  CHECK(snaps[2].at("t") == 0.04);
  CHECK(snaps[1].at("name") == "snap_t0.02.vtk");
  CHECK(list.at("collection").at("name") == "snap.pvd");

  for (const auto& s : snaps) {
    const auto on_disk = dir.path() / "snapshots" / id / s.at("name").get<std::string>();
    const auto r = d.get(s.at("url").get<std::string>());
    REQUIRE(r.status == 200);
    CHECK(r.body == read_file(on_disk));
    CHECK(s.at("bytes") == r.body.size());
    CHECK_THAT(r.header("Content-Disposition"), Catch::Contains(s.at("name").get<std::string>()));
  }

  // The XML form holds the same mesh: as many points and triangles as the legacy file says.
  const std::string vtk = d.get(snaps[2].at("url").get<std::string>()).body;
  const auto vtp = d.get(snaps[2].at("vtp").at("url").get<std::string>());
  REQUIRE(vtp.status == 200);
  std::smatch points, polys;
  REQUIRE(std::regex_search(vtk, points, std::regex("POINTS (\\d+) double")));
  REQUIRE(std::regex_search(vtk, polys, std::regex("POLYGONS (\\d+) ")));
  CHECK_THAT(vtp.body, Catch::Contains("NumberOfPoints=\"" + points[1].str() + "\""));
  CHECK_THAT(vtp.body, Catch::Contains("NumberOfPolys=\"" + polys[1].str() + "\""));
  CHECK_THAT(vtp.body, Catch::Contains("Name=\"area_ratio\""));
  CHECK(vtp.body.rfind("</VTKFile>\n") == vtp.body.size() - 11);

  // The collection: one DataSet per snapshot, at its time, naming its .vtp.
  const auto pvd = d.get(list.at("collection").at("url").get<std::string>());
  REQUIRE(pvd.status == 200);
  CHECK(count(pvd.body, "<DataSet ") == 3);
  CHECK_THAT(pvd.body, Catch::Contains("timestep=\"0.02\" group=\"\" part=\"0\" file=\"snap_t0.02.vtp\""));
  CHECK_THAT(pvd.body, Catch::Contains("<VTKFile type=\"Collection\""));
}

TEST_CASE("a snapshot name outside the listing is refused, however it is spelled", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  json job = tiny_job(0.02, "snap");
  job["outputs"]["snapshots"] = {{"times", {0.02}}};
  const std::string id = submit_and_finish(d, job, 60s);
  const std::string base = "/v1/jobs/" + id + "/snapshots/";
  // A file that exists beside the snapshots' folder, and one inside it under another name.
  std::ofstream(dir.path() / "snapshots" / id / "notes.txt") << "not a snapshot";
  for (const std::string& name : std::vector<std::string>{"..%2F..%2Fghostflow.db", "%2E%2E", "notes.txt", "snap_t0.5.vtk",
                                                         "snap_t0.02.vtk%00", "..%2F" + id + "%2Fsnap_t0.02.vtk"}) {
    INFO(name);
    const auto r = d.get(base + name);
    CHECK(r.status == 404);
    CHECK(r.json().at("error").at("code") == "unknown_snapshot");
  }
  // Dot segments in the path itself match no route.
  CHECK(d.get(base + "../../../ghostflow.db").status == 404);
  CHECK(d.get("/v1/jobs/999/snapshots").json().at("error").at("code") == "unknown_job");
  CHECK(d.get("/v1/jobs/999/snapshots/snap_t0.02.vtk").json().at("error").at("code") == "unknown_job");
  CHECK(d.get(base + "snap_t0.02.vtk").status == 200);
}

TEST_CASE("a job without snapshots lists none, and its collection is empty", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const std::string id = submit_and_finish(d, tiny_job(0.02, "plain"), 60s);
  const json list = listing(d, id);
  CHECK(list.at("snapshots").empty());
  const auto pvd = d.get(list.at("collection").at("url").get<std::string>());
  REQUIRE(pvd.status == 200);
  CHECK(count(pvd.body, "<DataSet ") == 0);
}
