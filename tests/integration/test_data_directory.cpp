// The data directory holds every user's specs and results: it is the daemon user's alone (0700,
// files 0600), `serve` refuses one that others could write or that belongs to someone else, and
// no link planted under it is ever followed.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  REQUIRE(::lstat(p.c_str(), &st) == 0);
  return unsigned(st.st_mode & 0777);
}

json snapshot_job(const std::string& name) {
  json job = tiny_job(0.02, name);
  job["outputs"]["snapshots"] = {{"times", {0.0, 0.02}}};
  return job;
}

}  // namespace

TEST_CASE("the store, its folders and a job's snapshots are unreadable to other local accounts", "[integration]") {
  TempDir dir;
  const fs::path data = dir.path() / "data";
  Daemon d(data, {"--workers", "1"});
  const std::string id = submit_and_finish(d, snapshot_job("private"), 60s);
  CHECK(mode_of(data) == 0700);
  CHECK(mode_of(data / "ghostflow.db") == 0600);
  CHECK(mode_of(data / "snapshots") == 0700);
  CHECK(mode_of(data / "snapshots" / id) == 0700);
  for (const auto& f : fs::directory_iterator(data / "snapshots" / id)) {
    INFO(f.path());
    CHECK(mode_of(f.path()) == 0600);
  }
  for (const char* name : {"ghostflow.db-wal", "ghostflow.db-shm", "cost_model.json", "ghostflowd.lock"})
    if (fs::exists(data / name)) {
      INFO(name);
      CHECK((mode_of(data / name) & 077) == 0);
    }
}

TEST_CASE("a store made readable by an older version is narrowed at start, with a warning", "[integration]") {
  TempDir dir;
  { Daemon first(dir.path()); }
  fs::permissions(dir.path(), fs::perms(0755));
  fs::permissions(dir.path() / "ghostflow.db", fs::perms(0644));
  Daemon d(dir.path());
  CHECK(mode_of(dir.path()) == 0700);
  CHECK(mode_of(dir.path() / "ghostflow.db") == 0600);
  CHECK_THAT(d.log(), Contains("data.permissions_narrowed"));
}

TEST_CASE("serve refuses a data directory that group or others may write, naming the fix", "[integration]") {
  TempDir dir;
  const fs::path data = dir.path() / "shared";
  fs::create_directories(data);
  fs::permissions(data, fs::perms(0777));
  REQUIRE_THROWS_WITH(Daemon(data), Contains("writable by group or others") && Contains("chmod 700"));
  CHECK_FALSE(fs::exists(data / "ghostflow.db"));  // refused before the store is touched
}

TEST_CASE("serve refuses a data directory that belongs to another user", "[integration]") {
  if (::geteuid() != 0) {
    WARN("skipped: only root can hand a directory to another user here");
    return;
  }
  TempDir dir;
  const fs::path data = dir.path() / "theirs";
  fs::create_directories(data);
  REQUIRE(::chown(data.c_str(), 65534, 65534) == 0);  // nobody
  REQUIRE_THROWS_WITH(Daemon(data), Contains("belongs to uid 65534") && Contains("chown"));
}

TEST_CASE("a link planted under the data directory is never followed", "[integration]") {
  TempDir dir;
  TempDir outside;
  std::ofstream(outside.path() / "secret.txt") << "the shadow file";
  fs::create_directories(outside.path() / "folder");
  std::ofstream(outside.path() / "folder" / "x_t0.vtk") << "another user's file";
  const fs::path data = dir.path() / "data";
  {
    Daemon d(data, {"--workers", "1"});
    const std::string id = submit_and_finish(d, snapshot_job("planted"), 60s);
    const fs::path folder = data / "snapshots" / id;
    REQUIRE(fs::exists(folder / "planted_t0.vtk"));

    SECTION("a link among a job's snapshots is neither listed nor served: 404") {
      fs::create_symlink(outside.path() / "secret.txt", folder / "planted_t0.01.vtk");
      const auto listed = d.get("/v1/jobs/" + id + "/snapshots").json();
      for (const auto& s : listed.at("snapshots")) CHECK(s.at("name") != "planted_t0.01.vtk");
      for (const std::string name : {"planted_t0.01.vtk", "planted_t0.01.vtp"}) {
        const auto r = d.get("/v1/jobs/" + id + "/snapshots/" + name);
        INFO(name << ": " << r.body);
        CHECK(r.status == 404);
        CHECK(r.body.find("shadow") == std::string::npos);
      }
      // The collection lists only the real snapshots.
      CHECK(d.get("/v1/jobs/" + id + "/snapshots/planted.pvd").body.find("t0.01") == std::string::npos);
    }
    SECTION("a job's snapshot folder replaced by a link serves nothing behind it") {
      fs::remove_all(folder);
      fs::create_directory_symlink(outside.path() / "folder", folder);
      CHECK(d.get("/v1/jobs/" + id + "/snapshots").json().at("snapshots").empty());
      CHECK(d.get("/v1/jobs/" + id + "/snapshots/x_t0.vtk").status == 404);
    }
  }
  SECTION("a link in the store's place stops the daemon from starting") {
    fs::remove(data / "ghostflow.db-wal");
    fs::remove(data / "ghostflow.db-shm");
    fs::rename(data / "ghostflow.db", outside.path() / "moved.db");
    fs::create_symlink(outside.path() / "moved.db", data / "ghostflow.db");
    REQUIRE_THROWS_WITH(Daemon(data), Contains("is a symbolic link"));
  }
}
