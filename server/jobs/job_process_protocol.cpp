#include "jobs/job_process_protocol.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ghostflow::server::job_process {

using json = nlohmann::json;

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(std::size_t(n));
  }
  return true;
}

bool write_frame(int fd, Kind kind, std::string_view payload) {
  char header[1 + sizeof(std::uint64_t)];
  header[0] = char(kind);
  const std::uint64_t length = payload.size();
  std::memcpy(header + 1, &length, sizeof length);
  return write_all(fd, std::string_view(header, sizeof header)) && write_all(fd, payload);
}

void FrameReader::feed(const char* data, std::size_t n) {
  if (large_) {
    const std::size_t take = std::min<std::uint64_t>(n, large_length_ - large_->payload.size());
    large_->payload.append(data, take);
    data += take;
    n -= take;
  }
  buffer_.append(data, n);
}

std::optional<Frame> FrameReader::next() {
  constexpr std::size_t header = 1 + sizeof(std::uint64_t);
  if (large_) {
    if (large_->payload.size() < large_length_) return std::nullopt;
    std::optional<Frame> done = std::move(large_);
    large_.reset();
    return done;
  }
  if (buffer_.size() - at_ < header) return std::nullopt;
  const char kind = buffer_[at_];
  if (std::string_view("SHPGNCR").find(kind) == std::string_view::npos)
    throw std::runtime_error("job process sent a frame of unknown kind " + std::to_string(int(kind)));
  std::uint64_t length = 0;
  std::memcpy(&length, buffer_.data() + at_ + 1, sizeof length);
  if (length > max_frame_bytes) throw std::runtime_error("job process sent a frame of " + std::to_string(length) + " bytes");
  if (length > large_frame_bytes) {
    // What has come of it moves into a payload of its full size; the rest will be fed there.
    large_.emplace(Frame{Kind(kind), std::string()});
    large_->payload.reserve(length);
    large_length_ = length;
    const std::size_t have = std::min<std::uint64_t>(buffer_.size() - at_ - header, length);
    large_->payload.append(buffer_, at_ + header, have);
    buffer_.erase(0, at_ + header + have);
    at_ = 0;
    return next();
  }
  if (buffer_.size() - at_ - header < length) return std::nullopt;
  Frame f{Kind(kind), buffer_.substr(at_ + header, length)};
  at_ += header + length;
  // Drop what has been read once it is most of the buffer, so that it does not grow for ever.
  if (at_ > (1u << 20) && at_ * 2 > buffer_.size()) {
    buffer_.erase(0, at_);
    at_ = 0;
  }
  return f;
}

json to_json(const sim::Sample& s) { return {{"t", s.t}, {"values", s.values}}; }

json to_json(double t, const sim::StrainHistogram& h) {
  return {{"t", t}, {"bin_width", h.bin_width}, {"centres", h.centres}, {"weights", h.weights}, {"capsule", h.capsule}};
}

json loops_json(const std::vector<std::vector<Eigen::Vector2d>>& loops) {
  json out = json::array();
  for (const auto& loop : loops) {
    json points = json::array();
    for (const auto& q : loop) points.push_back({q.x(), q.y()});
    out.push_back(std::move(points));
  }
  return out;
}

std::vector<std::vector<Eigen::Vector2d>> loops_of(const json& j) {
  std::vector<std::vector<Eigen::Vector2d>> loops;
  for (const auto& loop : j) {
    auto& points = loops.emplace_back();
    for (const auto& q : loop) points.emplace_back(q.at(0).get<double>(), q.at(1).get<double>());
  }
  return loops;
}

json to_json(const sim::Profile& p) { return {{"t", p.t}, {"capsule", p.capsule}, {"loops", loops_json(p.loops)}}; }

json to_json(const sim::Progress& p) {
  json j = {{"step", p.step}, {"steps_total", p.steps_total}, {"t", p.t}, {"wall_s", p.wall_s}};
  if (p.companion_t) j["companion_t"] = *p.companion_t;
  return j;
}

sim::Sample sample_of(const json& j) {
  sim::Sample s;
  s.t = j.at("t").get<double>();
  s.values = j.at("values").get<std::map<std::string, double>>();
  return s;
}

std::pair<double, sim::StrainHistogram> histogram_of(const json& j) {
  sim::StrainHistogram h;
  h.bin_width = j.at("bin_width").get<double>();
  h.centres = j.at("centres").get<std::vector<double>>();
  h.weights = j.at("weights").get<std::vector<double>>();
  h.capsule = j.at("capsule").get<int>();
  return {j.at("t").get<double>(), std::move(h)};
}

sim::Profile profile_of(const json& j) {
  sim::Profile p;
  p.t = j.at("t").get<double>();
  p.capsule = j.at("capsule").get<int>();
  p.loops = loops_of(j.at("loops"));
  return p;
}

sim::Progress progress_of(const json& j) {
  sim::Progress p{j.at("step").get<long>(), j.at("steps_total").get<long>(), j.at("t").get<double>(),
                  j.at("wall_s").get<double>()};
  if (j.contains("companion_t")) p.companion_t = j["companion_t"].get<double>();
  return p;
}

std::string checkpoint_payload(const sim::Checkpoint& c) {
  return json{{"step", c.step}, {"t", c.t}}.dump() + "\n" + c.state;
}

sim::Checkpoint checkpoint_of(const std::string& payload) { return checkpoint_of(std::string(payload)); }

sim::Checkpoint checkpoint_of(std::string&& payload) {
  const auto eol = payload.find('\n');
  if (eol == std::string::npos) throw std::runtime_error("job process sent a checkpoint without its header");
  const json head = json::parse(payload.substr(0, eol));
  payload.erase(0, eol + 1);  // in place: the state is the rest
  return {head.at("step").get<long>(), head.at("t").get<double>(), std::move(payload)};
}

}  // namespace ghostflow::server::job_process
