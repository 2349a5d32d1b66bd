// `ghostflow fetch ID --what snapshots -o DIR` against a real daemon: every VTK file the job wrote,
// byte for byte, its XML form, and the ParaView collection that names them with their times.
#include "integration_support.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>

using ghostflow::test::CliRun;
using ghostflow::test::Daemon;
using json = nlohmann::json;
using namespace std::chrono_literals;

namespace {

std::string read(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

}  // namespace

TEST_CASE("fetch --what snapshots writes a job's VTK files and its .pvd into a folder", "[cli][integration]") {
  Daemon daemon;
  std::ifstream in(GHOSTFLOW_SOURCE_DIR "/schema/examples/quick.json");
  json job = json::parse(in);
  job["name"] = "snaps";
  job["capsule"]["mesh"]["n"] = 8;
  job["time"]["end"] = 0.04;
  job["outputs"]["snapshots"] = {{"times", {0.0, 0.04}}};
  const auto job_file = daemon.data_dir() / "snaps.json";
  std::ofstream(job_file) << job.dump();

  const CliRun submit = daemon.cli({"submit", job_file.string(), "--wait", "--poll", "0.1"}, 120s);
  INFO(submit.err);
  REQUIRE(submit.exit_code == 0);
  const std::string id = trim(submit.out.substr(0, submit.out.find('\n')));

  const auto out = daemon.data_dir() / "fetched";
  const CliRun fetch = daemon.cli({"fetch", id, "--what", "snapshots", "-o", out.string()});
  INFO(fetch.err);
  REQUIRE(fetch.exit_code == 0);
  CHECK_THAT(fetch.err, Catch::Contains("wrote 5 files"));
  for (const std::string t : {"0", "0.04"}) {
    const std::string stem = "snaps_t" + t;
    CHECK(read(out / (stem + ".vtk")) == read(daemon.data_dir() / "snapshots" / id / (stem + ".vtk")));
    CHECK_THAT(read(out / (stem + ".vtp")), Catch::Contains("<VTKFile type=\"PolyData\""));
  }
  const std::string pvd = read(out / "snaps.pvd");
  CHECK(std::regex_search(pvd, std::regex("timestep=\"0\"[^>]*file=\"snaps_t0.vtp\"")));
  CHECK(std::regex_search(pvd, std::regex("timestep=\"0.04\"[^>]*file=\"snaps_t0.04.vtp\"")));

  const CliRun no_dir = daemon.cli({"fetch", id, "--what", "snapshots"});
  CHECK(no_dir.exit_code != 0);
  CHECK_THAT(no_dir.err, Catch::Contains("-o DIR"));
}
