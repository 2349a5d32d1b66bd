// The field table of docs/jobs.md is the output of `ghostflowd fields`, so it cannot drift from the
// declarations in common/spec/job_fields.hpp.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

TEST_CASE("the field table of docs/jobs.md equals `ghostflowd fields`", "[spec][docs]") {
  std::string table;
  FILE* p = popen((std::string(GHOSTFLOWD_PATH) + " fields").c_str(), "r");
  REQUIRE(p);
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) table.append(buf, n);
  REQUIRE(pclose(p) == 0);
  REQUIRE(table.find("| `/capsule/membrane/G` |") != std::string::npos);
  std::ifstream readme(std::string(GHOSTFLOW_SOURCE_DIR) + "/docs/jobs.md");
  std::stringstream text;
  text << readme.rdbuf();
  INFO("regenerate with: ./build/server/ghostflowd fields, into docs/jobs.md");
  CHECK(text.str().find(table) != std::string::npos);
}
