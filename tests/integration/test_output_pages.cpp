// ?limit and ?after_seq on /series, /histograms and /profiles: pages that join up to the whole,
// without gaps or repeats, each cut page naming where the next one starts.
#include "job_helpers.hpp"

#include <catch2/catch.hpp>

using namespace ghostflow::test;
using namespace std::chrono_literals;
using json = nlohmann::json;

namespace {

// 11 samples, 4 histograms and 4 profiles.
std::string finished_job(const Daemon& d) {
  json job = tiny_job(0.1, "paged");
  const json times = {0.0, 0.02, 0.04, 0.06};
  job["outputs"]["histograms"] = {{"times", times}, {"bin_width", 0.005}};
  job["outputs"]["profiles"] = {{"times", times}};
  return submit_and_finish(d, job, 60s);
}

json page(const Daemon& d, const std::string& target) {
  const auto r = d.get(target);
  INFO(target << " -> " << r.body.substr(0, 300));
  REQUIRE(r.status == 200);
  return r.json();
}

// Follows next_after_seq from the first page to the last; returns the seqs of every entry.
std::vector<long long> all_pages(const Daemon& d, const std::string& base, const std::string& key, int limit,
                                 int& pages) {
  std::vector<long long> seqs;
  std::string query = "?limit=" + std::to_string(limit);
  for (pages = 1; pages < 100; ++pages) {
    const json p = page(d, base + query);
    for (const auto& e : p.at(key)) seqs.push_back(e.at("seq").get<long long>());
    if (!p.contains("next_after_seq")) break;
    CHECK(p.at(key).size() == std::size_t(limit));
    query = "?limit=" + std::to_string(limit) + "&after_seq=" + std::to_string(p.at("next_after_seq").get<long long>());
  }
  return seqs;
}

}  // namespace

TEST_CASE("the series pages by limit and after_seq, in JSON and CSV", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const std::string id = finished_job(d);
  const std::string base = "/v1/jobs/" + id + "/series";

  const json first = page(d, base + "?limit=4");
  CHECK(first.at("count") == 4);
  CHECK(first.at("series").at("seq") == json({0, 1, 2, 3}));
  CHECK(first.at("next_after_seq") == 3);
  const json second = page(d, base + "?limit=4&after_seq=3");
  CHECK(second.at("series").at("seq") == json({4, 5, 6, 7}));
  const json last = page(d, base + "?limit=4&after_seq=7");
  CHECK(last.at("series").at("seq") == json({8, 9, 10}));
  CHECK_FALSE(last.contains("next_after_seq"));
  // The pages join up to the whole series.
  const json whole = page(d, base);
  CHECK(whole.at("count") == expected_samples(0.1));
  CHECK_FALSE(whole.contains("next_after_seq"));

  const auto csv = d.get(base + "?format=csv&limit=2&after_seq=5");
  REQUIRE(csv.status == 200);
  CHECK(csv.header("X-Next-After-Seq") == "7");
  CHECK(csv.body.find("\n6,") != std::string::npos);
  CHECK(csv.body.find("\n8,") == std::string::npos);
}

TEST_CASE("histograms and profiles page by limit and after_seq", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const std::string id = finished_job(d);
  for (const std::string key : {"histograms", "profiles"}) {
    INFO(key);
    const std::string base = "/v1/jobs/" + id + "/" + key;
    const json whole = page(d, base);
    std::vector<long long> expected;
    for (const auto& e : whole.at(key)) expected.push_back(e.at("seq").get<long long>());
    REQUIRE(expected.size() == 4);
    int pages = 0;
    CHECK(all_pages(d, base, key, 3, pages) == expected);
    CHECK(pages == 2);
    CHECK(all_pages(d, base, key, 1, pages) == expected);
    CHECK(pages == 4);
    CHECK(page(d, base + "?after_seq=" + std::to_string(expected.back())).at(key).empty());
  }
}

TEST_CASE("a limit or after_seq out of range is a 400 naming the parameter", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const std::string id = submit(d, tiny_job(0.02));
  for (const std::string target : {"/series?limit=0", "/histograms?limit=100001", "/profiles?after_seq=-2",
                                   "/series?limit=ten"}) {
    const auto r = d.get("/v1/jobs/" + id + target);
    INFO(target << " -> " << r.body);
    REQUIRE(r.status == 400);
    CHECK(r.json().at("error").at("code") == "invalid_parameter");
  }
}

TEST_CASE("a query parameter the endpoint does not read is a 400 naming it, not ignored", "[integration]") {
  TempDir dir;
  Daemon d(dir.path(), {"--workers", "1"});
  const std::string id = submit(d, tiny_job(0.02));
  // A misspelling, another endpoint's parameter, a format the endpoint does not serve, a column
  // named twice, an empty column list.
  for (const auto& [target, key] : std::vector<std::pair<std::string, std::string>>{
           {"/v1/jobs?limt=10", "limt"},
           {"/v1/jobs/" + id + "/events?limit=1", "limit"},
           {"/v1/sweeps?status=queued", "status"},
           {"/v1/jobs/" + id + "/histograms?format=csv", "format"},
           {"/v1/jobs/" + id + "/series?fields=taylor_D,taylor_D", "fields"},
           {"/v1/jobs/" + id + "/series?fields=", "fields"}}) {
    const auto r = d.get(target);
    INFO(target << " -> " << r.body);
    REQUIRE(r.status == 400);
    CHECK(r.json().at("error").at("code") == "invalid_parameter");
    CHECK_THAT(r.json().at("error").at("message").get<std::string>(), Catch::Contains("'" + key + "'"));
  }
  const auto unknown = d.get("/v1/jobs?limt=10").json().at("error").at("message").get<std::string>();
  CHECK_THAT(unknown, Catch::Contains("GET /v1/jobs") && Catch::Contains("status, limit, offset, owner"));
  // What the clients send stays accepted.
  CHECK(d.get("/v1/jobs/" + id + "/histograms?format=json").status == 200);
  CHECK(d.get("/v1/jobs?limit=100").status == 200);
}
