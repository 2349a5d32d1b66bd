// Which files of a job's snapshot folder the API lists and serves, by name, and that a link
// planted under the data directory is never followed.
#include "files/snapshot_listing.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <fstream>

using namespace ghostflow::server;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("only the run's <stem>_t<time>.vtk files are listed, in time order", "[api]") {
  const fs::path root = fresh_dir("gf_snapshots");
  const fs::path dir = root / "7";
  fs::create_directories(dir / "sub_t1.vtk");  // a folder, not a file
  for (const std::string name : {"job_t0.5.vtk", "job_t0.vtk", "job_t10.vtk", "job_tx.vtk", "job.vtk", "notes.txt",
                                 "job_t1.vtp", "we\"ird_t2.vtk", "job_t1e400.vtk"})
    std::ofstream(dir / name) << "12345";
  const auto files = list_snapshots(open_snapshot_folder(root, 7));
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
  CHECK(list_snapshots(open_snapshot_folder(root, 8)).empty());
  fs::remove_all(root);
}

TEST_CASE("a link planted among a job's snapshots, or as its folder, is neither listed nor opened", "[api]") {
  const fs::path root = fresh_dir("gf_snapshot_links");
  const fs::path outside = fresh_dir("gf_snapshot_outside");
  std::ofstream(outside / "secret_t0.vtk") << "not a snapshot";
  fs::create_directories(root / "2");
  std::ofstream(root / "2" / "job_t0.vtk") << "a snapshot";
  fs::create_symlink(outside / "secret_t0.vtk", root / "2" / "job_t0.1.vtk");
  fs::create_directory_symlink(outside, root / "3");

  const FileDescriptor folder = open_snapshot_folder(root, 2);
  REQUIRE(folder);
  const auto files = list_snapshots(folder);
  REQUIRE(files.size() == 1);
  CHECK(files[0].name == "job_t0.vtk");
  CHECK_FALSE(open_file_in(folder, "job_t0.1.vtk"));  // the link, named directly
  const FileDescriptor real = open_file_in(folder, "job_t0.vtk");
  REQUIRE(real);
  CHECK(read_all(real, 100) == std::optional<std::string>("a snapshot"));
  CHECK_FALSE(read_all(real, 5));  // larger than allowed

  // A folder that is a link is not opened at all, and nor is a name that climbs out.
  CHECK_FALSE(open_snapshot_folder(root, 3));
  CHECK(list_snapshots(open_snapshot_folder(root, 3)).empty());
  CHECK_FALSE(open_file_in(folder, "../2/job_t0.vtk"));
  CHECK_FALSE(open_directory_in(open_directory(root), ".."));
  // Nor is a snapshots root that is itself a link.
  fs::create_directory_symlink(root, outside / "snapshots");
  CHECK_FALSE(open_snapshot_folder(outside / "snapshots", 2));
  fs::remove_all(root);
  fs::remove_all(outside);
}
