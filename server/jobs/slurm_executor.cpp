#include "jobs/slurm_executor.hpp"

#include "jobs/frame_relay.hpp"
#include "log_text.hpp"

#include "jobs/external_command.hpp"
#include "jobs/slurm_array.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

namespace ghostflow::server {

namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

// How often the frames file is read, and Slurm asked about the job while the file is quiet: once
// a second for a single job; the tasks of an array ask less often each, so that a sweep of 256
// children costs slurmctld at most about eight scontrol calls a second.
constexpr auto read_every = std::chrono::milliseconds(100);
std::chrono::seconds ask_slurm_every(const SlurmArray* array) {
  return std::chrono::seconds(std::max<std::size_t>(1, array ? array->size() / 8 : 1));
}

// Submits the job under `name` on its own, or as its task of the sweep's array (named by the
// array): its Slurm id, or throws.
std::string submit(long long job_id, const std::string& name, const JobProcessRequest& request, const SlurmResources& resources,
                   const SlurmSettings& settings, const SlurmJobFiles& files, SlurmArray* array) {
  if (array) return array->join(job_id, resources);
  write_submission_mark(files, {name, std::nullopt});
  const CommandOutput o = run_external("sbatch", sbatch_arguments(name, resources, settings, files, request.executable));
  const std::string id = parsable_job_id(o.text);
  if (o.status != 0 || id.empty()) throw std::runtime_error("sbatch failed: " + o.text);
  return id;
}

SlurmJobState ask_slurm(const std::string& slurm_id) {
  const CommandOutput o = run_external("scontrol", {"show", "job", "-o", slurm_id});
  return scontrol_answer(o.status, o.text);
}

void write_request(const SlurmJobFiles& files, const JobProcessRequest& request) {
  std::filesystem::create_directories(files.dir);
  std::filesystem::remove(files.frames);
  std::ofstream f(files.request, std::ios::binary | std::ios::trunc);
  f << request.request.dump(-1, ' ', false, json::error_handler_t::replace) << '\n' << request.resume_state;
  if (!f.flush()) throw std::runtime_error("cannot write " + files.request.string());
}

// A Slurm job of this daemon's job left running by a daemon that died (its id still on file),
// which cannot be taken up again: it must not go on writing frames beside the new run.
void cancel_leftover(const std::string& old) {
  if (!ask_slurm(old).ended()) {
    spdlog::warn("slurm.leftover_cancelled slurm_id={}", old);
    run_external("scancel", {"--full", "--signal=KILL", old});
    run_external("scancel", {old});
  }
}

// Writes the Slurm id the job was last submitted under; false when the file could not be written.
bool write_slurm_id(const SlurmJobFiles& files, const std::string& id) {
  std::ofstream f(files.slurm_id, std::ios::trunc);
  return bool((f << id << '\n').flush());
}

// A mark left by a daemon that died between sbatch and writing the Slurm id it answered: the
// Slurm job found by the mark's name goes on file as the job's last submitted one, to be taken up
// again or cancelled like any leftover; nothing found, nothing was queued (or it is long gone).
// False, with the mark kept, when squeue cannot answer: then nobody can tell whether a job runs
// beside a new one. Throws when the id found cannot be written down.
bool record_unrecorded_submission(const SlurmJobFiles& files, std::string* why = nullptr) {
  const std::optional<SubmissionMark> mark = read_submission_mark(files);
  if (!mark) return true;
  const CommandOutput o = run_external("squeue", squeue_arguments(*mark));
  if (o.status != 0) {
    if (why) *why = "squeue cannot say whether Slurm holds the job " + mark->name + " (" + o.text.substr(0, o.text.find('\n')) + ")";
    return false;
  }
  const std::string id = slurm_id_from_squeue(o.text, *mark);
  if (!id.empty()) {
    spdlog::warn("slurm.unrecorded_submission_found name={} slurm_id={}", mark->name, id);
    if (!write_slurm_id(files, id)) throw std::runtime_error("cannot write " + files.slurm_id.string());
  }
  std::filesystem::remove(files.submitting);
  return true;
}

// record_unrecorded_submission() until squeue answers (as a controller that scontrol cannot
// reach is taken to go on: waiting costs nothing, guessing may run the job twice), or until the
// job is told to stop: then false.
bool record_unrecorded_submission_when_slurm_answers(const SlurmJobFiles& files, long long job_id, const StopFlag& stop) {
  std::string why;
  auto warned = Clock::now() - std::chrono::minutes(1);
  while (!record_unrecorded_submission(files, &why)) {
    if (Clock::now() - warned >= std::chrono::minutes(1)) {
      spdlog::warn("slurm.waiting_for_squeue id={} what={}", job_id, log_quoted(why));
      warned = Clock::now();
    }
    for (int i = 0; i < 50; ++i) {  // five seconds, a stop request heard within a tenth
      if (stop.requested()) return false;
      std::this_thread::sleep_for(read_every);
    }
  }
  return true;
}

std::string first_word_of(const std::filesystem::path& file) {
  std::ifstream f(file);
  std::string word;
  f >> word;
  return word;
}

// The Slurm job the daemon last submitted for this job, unless it saw that one's end: "" when
// there is nothing to take up again.
std::string unfinished_slurm_id(const SlurmJobFiles& files) {
  const std::string id = first_word_of(files.slurm_id);
  return id == first_word_of(files.seen_end) ? std::string() : id;
}

// The checkpoint step a request starts from (none: from t = 0).
std::optional<long> start_step_of(const json& request) {
  if (!request.contains("resume")) return std::nullopt;
  return request.at("resume").at("step").get<long>();
}

// The JSON line of the request file a Slurm job was started with (discarded if unreadable).
json read_request_line(const std::filesystem::path& request_file) {
  std::ifstream f(request_file, std::ios::binary);
  std::string line;
  if (!std::getline(f, line)) return json(json::value_t::discarded);
  return json::parse(line, nullptr, false);
}

// A leftover Slurm job whose frames lead to the state the daemon would resume from now: this
// job's (the same normalised spec), from the same start (all its frames are new to the store), or
// from an earlier checkpoint (the store holds its frames up to `skip_through`, the checkpoint it
// resumes from).
struct Reattachable {
  std::string slurm_id;
  std::optional<long> skip_through;
};

std::optional<Reattachable> reattachable(const SlurmJobFiles& files, const std::string& old, const JobProcessRequest& request) {
  if (ask_slurm(old).ended() && !std::filesystem::exists(files.frames)) return std::nullopt;
  const json then_request = read_request_line(files.request);
  if (!then_request.is_object() || then_request.value("normalised", json()) != request.request.value("normalised", json()))
    return std::nullopt;
  std::optional<long> then;
  try {
    then = start_step_of(then_request);
  } catch (const json::exception&) {
    return std::nullopt;
  }
  const std::optional<long> now = start_step_of(request.request);
  if (then == now) return Reattachable{old, std::nullopt};
  if (now && (!then || *then < *now)) return Reattachable{old, now};
  return std::nullopt;
}

// Reads what was added to the frames file since the last call.
class FramesTail {
 public:
  explicit FramesTail(std::filesystem::path file) : file_(std::move(file)) {}
  std::size_t read_into(FrameRelay& relay) {
    if (!in_.is_open()) {
      in_.open(file_, std::ios::binary);
      if (!in_.is_open()) return 0;
    }
    in_.clear();
    std::size_t total = 0;
    for (;;) {
      in_.read(chunk_.data(), std::streamsize(chunk_.size()));
      const auto n = std::size_t(in_.gcount());
      if (n == 0) break;
      total += n;
      relay.feed(chunk_.data(), n);
    }
    return total;
  }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::vector<char> chunk_ = std::vector<char>(1 << 16);
};

// Reads the Slurm job's frames into the relay, and passes a stop request on, until its result or
// its end.
JobProcessOutcome follow_to_end(const std::string& slurm_id, const SlurmJobFiles& files, FrameRelay& relay,
                                const StopFlag& stop, const SlurmArray* array) {
  JobProcessOutcome out;
  FramesTail tail(files.frames);
  bool signalled = false;
  SlurmJobState last;
  const auto ask_every = ask_slurm_every(array);
  auto asked = Clock::now() - ask_every;
  try {
    for (;;) {
      if (stop.requested() && !signalled) {
        const bool pending = ask_slurm(slurm_id).state == "PENDING";
        const char* sig = stop.checkpoint_first() ? "--signal=USR1" : "--signal=TERM";
        // A job that has not started has nothing to stop cleanly: it is taken off the queue.
        if (pending) run_external("scancel", {slurm_id});
        else run_external("scancel", {sig, "--full", slurm_id});
        signalled = true;
      }
      // The store refuses writes: the frames wait in their file (a Slurm job cannot be paused).
      if (!relay.store_backlogged() && tail.read_into(relay) > 0) {
        if (relay.result()) break;
        continue;
      }
      if (Clock::now() - asked >= ask_every) {
        asked = Clock::now();
        last = ask_slurm(slurm_id);
        if (last.ended()) {
          tail.read_into(relay);  // what it wrote before it ended
          break;
        }
      }
      std::this_thread::sleep_for(read_every);
    }
  } catch (const std::exception& e) {
    run_external("scancel", {slurm_id});
    out.what = "its Slurm job " + slurm_id + " wrote what the daemon could not read (" + e.what() + ") and was cancelled";
    return out;
  }
  out.result = relay.result();
  if (out.result) {
    // SIGUSR1 from Slurm before the time limit (--signal), not from the daemon: the job stopped
    // after a checkpoint and resumes from it.
    if (!stop.requested() && out.result->value("status", "") == "cancelled" && relay.checkpoint_just_before_result())
      out.stopped_to_resume = true;
    return out;
  }
  const std::string state = last.state.empty() ? "forgotten by Slurm" : last.state;
  out.cancelled_outside = last.state == "CANCELLED" && !stop.requested();
  out.what = "its Slurm job " + slurm_id + " ended (" + state + ", reason " + (last.reason.empty() ? "unknown" : last.reason) +
             ") before it sent a result";
  return out;
}

}  // namespace

JobProcessOutcome run_slurm_job(long long job_id, const JobProcessRequest& request, const SlurmResources& resources,
                                const SlurmSettings& settings, StoreSink& sink, const StopFlag& stop,
                                const SlurmJobNotes& notes, bool may_reattach, SlurmArray* array) {
  JobProcessOutcome out;
  const SlurmJobFiles files(settings.dir, job_id);
  std::optional<Reattachable> leftover;
  try {
    if (!record_unrecorded_submission_when_slurm_answers(files, job_id, stop)) {
      if (array) array->leave(job_id);
      out.what = "stopped while squeue could not say whether its earlier submission is in Slurm";
      return out;
    }
    const std::string old = unfinished_slurm_id(files);
    if (!old.empty() && may_reattach) leftover = reattachable(files, old, request);
    if (!leftover) {
      if (!old.empty()) cancel_leftover(old);
      write_request(files, request);
    }
  } catch (const std::exception& e) {
    if (array) array->leave(job_id);
    out.what = std::string("could not prepare its Slurm job: ") + e.what();
    return out;
  }
  std::string slurm_id;
  if (leftover) {
    if (array) array->leave(job_id);  // it has its Slurm job already
    slurm_id = leftover->slurm_id;
    if (notes.reattached) notes.reattached(slurm_id);
    spdlog::info("slurm.reattached id={} slurm_id={} skip_through_step={}", job_id, slurm_id,
                 leftover->skip_through ? std::to_string(*leftover->skip_through) : "none");
  } else {
    try {
      const std::string name = array ? array->name() : job_submission_name(job_id, submission_token());
      try {
        if (notes.submitting) notes.submitting(name);
      } catch (...) {
        if (array) array->leave(job_id);  // the store refused the event: nothing is submitted
        throw;
      }
      slurm_id = submit(job_id, name, request, resources, settings, files, array);
    } catch (const std::exception& e) {
      out.what = e.what();
      return out;
    }
    if (write_slurm_id(files, slurm_id)) {
      std::error_code ignored;  // a mark left behind only costs the next start one squeue
      std::filesystem::remove(files.submitting, ignored);
    } else {
      // The mark stays: the next start finds this Slurm job by its name instead.
      spdlog::error("slurm.id_not_written id={} slurm_id={} file={}", job_id, slurm_id, log_quoted(files.slurm_id.string()));
    }
    try {
      if (notes.submitted) notes.submitted(slurm_id);
    } catch (...) {
      // The store refused the event (the job then fails with the store's error): its Slurm
      // job must not run on with nobody following it.
      run_external("scancel", {slurm_id});
      throw;
    }
    spdlog::info("slurm.submitted id={} slurm_id={}", job_id, slurm_id);
  }

  FrameRelay relay(sink);
  if (leftover && leftover->skip_through) relay.skip_through_checkpoint(*leftover->skip_through);
  out = follow_to_end(slurm_id, files, relay, stop, array);
  // Its frames are spent: a later run of this job (requeued) submits anew instead of taking this
  // Slurm job up again. Only a daemon that dies while following it leaves no such mark.
  std::ofstream(files.seen_end) << slurm_id << '\n';
  return out;
}

bool slurm_job_outlived_daemon(const std::filesystem::path& slurm_dir, long long job_id) {
  const SlurmJobFiles files(slurm_dir, job_id);
  std::string why;
  bool known = false;
  try {
    known = record_unrecorded_submission(files, &why);
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (!known) {
    // Not counted as lost while Slurm cannot say: its turn asks again until squeue answers.
    spdlog::warn("slurm.unrecorded_submission_unknown id={} what={}", job_id, log_quoted(why));
    return true;
  }
  const std::string old = unfinished_slurm_id(files);
  return !old.empty() && (!ask_slurm(old).ended() || std::filesystem::exists(files.frames));
}

}  // namespace ghostflow::server
