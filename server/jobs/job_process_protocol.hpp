#pragma once
// What the daemon and a job process (`ghostflowd job-process`, job_process_command.hpp) say to
// each other over pipes. The daemon writes one request on the child's stdin: a JSON line (the
// job, where its files go, its limits, and for a resumed job what it had produced before) and,
// for a resumed job, the checkpoint's engine state as the rest of the stream. The child answers
// on stdout with frames, one per thing the engine produced, in order: a kind byte, a 64-bit
// length and the payload (JSON, except a checkpoint's state). Its logs go to stderr. The daemon
// alone writes SQLite; the child only writes its VTK files.
#include "sim/run/result_sink.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ghostflow::server::job_process {

enum class Kind : char {
  sample = 'S',
  histogram = 'H',
  profile = 'P',
  progress = 'G',
  snapshot = 'N',    // {"t", "file"}: a VTK file the child wrote
  checkpoint = 'C',  // {"step", "t"} JSON, a newline, then the engine's state bytes
  result = 'R',      // the result JSON; the last frame of a run that ended by itself
};

struct Frame {
  Kind kind;
  std::string payload;
};

// A frame longer than this is a broken child, not a result (a checkpoint of a 256^3 Navier-Stokes
// run is ~0.9 GB; the bound is far above anything the daemon's limits admit).
inline constexpr std::uint64_t max_frame_bytes = std::uint64_t(4) << 30;

// Writes all of it (retrying short writes); false if the other end is gone.
bool write_all(int fd, std::string_view bytes);
bool write_frame(int fd, Kind kind, std::string_view payload);

// Reassembles frames from whatever read() delivered.
class FrameReader {
 public:
  void feed(const char* data, std::size_t n);
  // The next complete frame, if one has arrived; throws on a frame over max_frame_bytes or an
  // unknown kind.
  std::optional<Frame> next();

 private:
  // A frame larger than this is read straight into its own payload, allocated once at its size (a
  // checkpoint of a Navier-Stokes run is hundreds of MB: no buffer that doubles, no copy out).
  static constexpr std::uint64_t large_frame_bytes = 1u << 20;
  std::string buffer_;
  std::size_t at_ = 0;
  std::optional<Frame> large_;      // a large frame being read
  std::uint64_t large_length_ = 0;  // its payload's length
};

// A profile's loops as JSON [[[x, y], ...], ...] and back (also the store's format).
nlohmann::json loops_json(const std::vector<std::vector<Eigen::Vector2d>>& loops);
std::vector<std::vector<Eigen::Vector2d>> loops_of(const nlohmann::json& j);

nlohmann::json to_json(const sim::Sample& s);
nlohmann::json to_json(double t, const sim::StrainHistogram& h);
nlohmann::json to_json(const sim::Profile& p);
nlohmann::json to_json(const sim::Progress& p);
sim::Sample sample_of(const nlohmann::json& j);
std::pair<double, sim::StrainHistogram> histogram_of(const nlohmann::json& j);
sim::Profile profile_of(const nlohmann::json& j);
sim::Progress progress_of(const nlohmann::json& j);

std::string checkpoint_payload(const sim::Checkpoint& c);
sim::Checkpoint checkpoint_of(const std::string& payload);
// The same, taking the payload's bytes for the state (no copy of a state of gigabytes).
sim::Checkpoint checkpoint_of(std::string&& payload);

}  // namespace ghostflow::server::job_process
