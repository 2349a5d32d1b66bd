// Which files of a job's snapshot folder the API lists and serves, by name.
#include "api/snapshot_listing.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <fstream>

using namespace ghostflow::server;
namespace fs = std::filesystem;

TEST_CASE("only the run's <stem>_t<time>.vtk files are listed, in time order", "[api]") {
  const fs::path dir = fs::temp_directory_path() / ("gf_snapshots_" + std::to_string(::getpid()));
  fs::create_directories(dir / "sub_t1.vtk");  // a folder, not a file
  for (const std::string name : {"job_t0.5.vtk", "job_t0.vtk", "job_t10.vtk", "job_tx.vtk", "job.vtk", "notes.txt",
                                 "job_t1.vtp", "we\"ird_t2.vtk", "job_t1e400.vtk"})
    std::ofstream(dir / name) << "12345";
  const auto files = list_snapshots(dir);
  REQUIRE(files.size() == 3);
  CHECK(files[0].name == "job_t0.vtk");
  CHECK(files[1].name == "job_t0.5.vtk");
  CHECK(files[1].t == 0.5);
  CHECK(files[2].t == 10);
  CHECK(files[2].bytes == 5);

  CHECK(find_snapshot(files, "job_t0.5.vtk", "job.pvd")->kind == SnapshotRequest::Kind::vtk);
  CHECK(find_snapshot(files, "job_t0.5.vtp", "job.pvd")->file == &files[1]);
  CHECK(find_snapshot(files, "job.pvd", "job.pvd")->kind == SnapshotRequest::Kind::collection);
  CHECK_FALSE(find_snapshot(files, "notes.txt", "job.pvd"));
  CHECK_FALSE(find_snapshot(files, "../job_t0.vtk", "job.pvd"));
  CHECK(list_snapshots(dir / "missing").empty());
  fs::remove_all(dir);
}
