// The frames a job process sends, as the daemon reads them (server/jobs/job_process_protocol):
// whatever the pieces the pipe delivers them in, each frame comes out whole and in order, a large
// one (a checkpoint) straight into its own payload; a checkpoint's state is taken as sent.
#include "jobs/job_process_protocol.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace ghostflow::server;
namespace jp = ghostflow::server::job_process;

namespace {

std::string frame(jp::Kind kind, const std::string& payload) {
  std::string out(1, char(kind));
  const std::uint64_t n = payload.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  return out + payload;
}

}  // namespace

TEST_CASE("frames come out whole and in order however the bytes are cut, a large one among small ones", "[server]") {
  std::string state(3u << 20, '\0');
  for (std::size_t i = 0; i < state.size(); ++i) state[i] = char(i * 7 % 251);
  const std::string checkpoint = std::string(R"({"step": 42, "t": 0.084})") + "\n" + state;
  const std::string bytes = frame(jp::Kind::progress, R"({"step": 1})") + frame(jp::Kind::checkpoint, checkpoint) +
                            frame(jp::Kind::sample, R"({"t": 0.1})") + frame(jp::Kind::result, "{}");
  for (const std::size_t piece : {std::size_t(1), std::size_t(7), std::size_t(65536), bytes.size()}) {
    INFO("pieces of " << piece << " bytes");
    jp::FrameReader reader;
    std::vector<jp::Frame> frames;
    for (std::size_t at = 0; at < bytes.size(); at += piece) {
      reader.feed(bytes.data() + at, std::min(piece, bytes.size() - at));
      while (auto f = reader.next()) frames.push_back(std::move(*f));
    }
    REQUIRE(frames.size() == 4);
    CHECK(frames[0].kind == jp::Kind::progress);
    CHECK(frames[1].kind == jp::Kind::checkpoint);
    CHECK(frames[1].payload == checkpoint);
    CHECK(frames[2].payload == R"({"t": 0.1})");
    CHECK(frames[3].kind == jp::Kind::result);
    const auto c = jp::checkpoint_of(std::move(frames[1].payload));
    CHECK(c.step == 42);
    CHECK(c.t == 0.084);
    CHECK(c.state == state);
  }
}

TEST_CASE("a frame of an unknown kind or past the size bound is refused", "[server]") {
  jp::FrameReader unknown;
  const std::string bad = frame(jp::Kind::sample, "{}").replace(0, 1, "Z");
  unknown.feed(bad.data(), bad.size());
  CHECK_THROWS(unknown.next());
  jp::FrameReader huge;
  std::string header(1, 'C');
  const std::uint64_t n = jp::max_frame_bytes + 1;
  header.append(reinterpret_cast<const char*>(&n), sizeof n);
  huge.feed(header.data(), header.size());
  CHECK_THROWS(huge.next());
}
