#include "jobs/frame_relay.hpp"

namespace ghostflow::server {

namespace {

namespace jp = job_process;
using json = nlohmann::json;

}  // namespace

void FrameRelay::feed(const char* data, std::size_t n) {
  reader_.feed(data, n);
  while (const auto f = reader_.next()) {
    if (skip_through_) {
      if (f->kind == jp::Kind::checkpoint && jp::checkpoint_of(std::move(f->payload)).step == *skip_through_)
        skip_through_.reset();
      if (f->kind != jp::Kind::progress) last_was_checkpoint_ = f->kind == jp::Kind::checkpoint;
      continue;
    }
    switch (f->kind) {
      case jp::Kind::sample: sink_.on_sample(jp::sample_of(json::parse(f->payload))); break;
      case jp::Kind::histogram: {
        const auto [t, h] = jp::histogram_of(json::parse(f->payload));
        sink_.on_histogram(t, h);
        break;
      }
      case jp::Kind::profile: sink_.on_profile(jp::profile_of(json::parse(f->payload))); break;
      case jp::Kind::progress: sink_.on_progress(jp::progress_of(json::parse(f->payload))); break;
      case jp::Kind::snapshot: {
        const json s = json::parse(f->payload);
        sink_.note_snapshot_file(s.at("t").get<double>(), s.at("file").get<std::string>());
        break;
      }
      case jp::Kind::checkpoint: sink_.take_checkpoint(jp::checkpoint_of(std::move(f->payload))); break;
      case jp::Kind::result:
        result_ = json::parse(f->payload);
        checkpoint_last_before_result_ = last_was_checkpoint_;
        break;
    }
    // A progress frame says where the run is, not that it took a step: the job process sends one
    // before its checkpoint and one before its result, so it stands between the two.
    if (f->kind != jp::Kind::progress) last_was_checkpoint_ = f->kind == jp::Kind::checkpoint;
  }
}

}  // namespace ghostflow::server
