#include "jobs/slurm_job.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

using namespace ghostflow::server;

namespace {

bool has(const std::vector<std::string>& args, const std::string& a) {
  return std::find(args.begin(), args.end(), a) != args.end();
}

}  // namespace

TEST_CASE("sbatch gets the job's resources, the daemon's partition and account, and runs the job process on its files",
          "[slurm_job]") {
  SlurmSettings settings{"/shared/gf", "short", "lab1", {"--qos=fast"}, {}};
  const SlurmJobFiles files(settings.dir, 42);
  const auto args = sbatch_arguments(job_submission_name(42, "00c0ffee00c0ffee"), {4, 1536, 25}, settings, files,
                                     "/opt/gf/ghostflowd");
  CHECK(has(args, "--parsable"));
  CHECK(has(args, "--job-name=ghostflow-42-00c0ffee00c0ffee"));
  CHECK(has(args, "--cpus-per-task=4"));
  CHECK(has(args, "--mem=1536M"));
  CHECK(has(args, "--time=25"));
  CHECK(has(args, "--partition=short"));
  CHECK(has(args, "--account=lab1"));
  CHECK(has(args, "--qos=fast"));
  CHECK(has(args, "--output=/shared/gf/42/slurm.log"));
  CHECK(has(args, "--no-requeue"));  // the daemon requeues from the checkpoint, not Slurm from the start
  CHECK(args.back() ==
        "--wrap=GHOSTFLOW_DETACHED_JOB=1 exec '/opt/gf/ghostflowd' job-process < '/shared/gf/42/request' > "
        "'/shared/gf/42/frames'");
}

TEST_CASE("without a partition or an account sbatch is left to the cluster's defaults", "[slurm_job]") {
  SlurmSettings settings{"/d", "", "", {}, {}};
  const auto args = sbatch_arguments("ghostflow-1-0", {1, 600, 11}, settings, SlurmJobFiles(settings.dir, 1), "ghostflowd");
  CHECK(std::none_of(args.begin(), args.end(), [](const std::string& a) {
    return a.rfind("--partition", 0) == 0 || a.rfind("--account", 0) == 0;
  }));
}

TEST_CASE("a path with a single quote stays one word for the batch shell", "[slurm_job]") {
  CHECK(shell_quoted("/a b/it's") == "'/a b/it'\\''s'");
}

TEST_CASE("scontrol's one-line answer gives the job's state and reason", "[slurm_job]") {
  const auto s = parse_scontrol_job("JobId=7 JobName=ghostflow-3 UserId=root(0) Priority=1 JobState=NODE_FAIL "
                                    "Reason=NodeDown Dependency=(null)");
  CHECK(s.state == "NODE_FAIL");
  CHECK(s.reason == "NodeDown");
  CHECK(s.ended());
  CHECK_FALSE(parse_scontrol_job("JobId=7 JobState=RUNNING Reason=None").ended());
  CHECK_FALSE(parse_scontrol_job("JobId=7 JobState=PENDING Reason=Resources").ended());
  CHECK(parse_scontrol_job("").ended());  // forgotten by Slurm: it runs no more
}

TEST_CASE("a sweep's children go to sbatch as one job array, each task running its own child's files",
          "[slurm_job]") {
  SlurmSettings settings{"/shared/gf", "short", "", {}, {}};
  const auto args = sbatch_array_arguments(array_submission_name(5, "0123456789abcdef"), 5, {12, 13, 17}, {2, 900, 40},
                                           settings, "/opt/gf/ghostflowd");
  CHECK(has(args, "--parsable"));
  CHECK(has(args, "--job-name=ghostflow-sweep-5-0123456789abcdef"));
  CHECK(has(args, "--array=0-2"));
  CHECK(has(args, "--cpus-per-task=2"));
  CHECK(has(args, "--mem=900M"));
  CHECK(has(args, "--time=40"));
  CHECK(has(args, "--signal=B:USR1@60"));
  CHECK(has(args, "--partition=short"));
  CHECK(has(args, "--output=/shared/gf/sweep-5-%A_%a.log"));
  CHECK(args.back() ==
        "--wrap=set -- 12 13 17; shift \"$SLURM_ARRAY_TASK_ID\"; GHOSTFLOW_DETACHED_JOB=1 exec '/opt/gf/ghostflowd' "
        "job-process < '/shared/gf'/\"$1\"/request > '/shared/gf'/\"$1\"/frames 2> '/shared/gf'/\"$1\"/slurm.log");
}

TEST_CASE("a job array's resources cover its largest child", "[slurm_job]") {
  const SlurmResources r = covering({4, 600, 11}, {2, 1500, 30});
  CHECK(r.cpus == 4);
  CHECK(r.memory_mib == 1500);
  CHECK(r.time_minutes == 30);
}

TEST_CASE("sbatch --parsable's answer gives the job id, with or without a cluster name", "[slurm_job]") {
  CHECK(parsable_job_id("4242") == "4242");
  CHECK(parsable_job_id("sbatch: warning: something\n77;cluster-a") == "77");
  CHECK(parsable_job_id("sbatch: error: Batch job submission failed").empty());
  CHECK(parsable_job_id("").empty());
}

TEST_CASE("scontrol's answer: a job id it no longer knows has ended, a controller it cannot reach ends nothing",
          "[slurm_job]") {
  CHECK(scontrol_answer(0, "JobId=7 JobState=RUNNING Reason=None").state == "RUNNING");
  const SlurmJobState forgotten = scontrol_answer(1, "slurm_load_jobs error: Invalid job id specified");
  CHECK(forgotten.state.empty());
  CHECK(forgotten.ended());
  const SlurmJobState down = scontrol_answer(1, "slurm_load_jobs error: Unable to contact slurm controller (connect failure)");
  CHECK(down.state == "UNREACHABLE");
  CHECK_FALSE(down.ended());
  CHECK_THAT(down.reason, Catch::Contains("Unable to contact"));
  CHECK_FALSE(scontrol_answer(-1, "").ended());  // scontrol could not even be started
}

TEST_CASE("every submission gets a name of its own", "[slurm_job]") {
  const std::string a = submission_token(), b = submission_token();
  CHECK(a.size() == 16);
  CHECK(a.find_first_not_of("0123456789abcdef") == std::string::npos);
  CHECK(a != b);
  CHECK(job_submission_name(7, a) != job_submission_name(7, b));
}

TEST_CASE("a submission mark reads back as written, with or without its array task", "[slurm_job]") {
  const auto dir = std::filesystem::temp_directory_path() / ("gf-mark-" + submission_token());
  std::filesystem::create_directories(dir / "3");
  const SlurmJobFiles files(dir, 3);
  CHECK_FALSE(read_submission_mark(files));
  write_submission_mark(files, {"ghostflow-3-abc", std::nullopt});
  auto mark = read_submission_mark(files);
  REQUIRE(mark);
  CHECK(mark->name == "ghostflow-3-abc");
  CHECK_FALSE(mark->task);
  write_submission_mark(files, {"ghostflow-sweep-2-abc", 4});
  mark = read_submission_mark(files);
  REQUIRE(mark);
  CHECK(mark->name == "ghostflow-sweep-2-abc");
  CHECK(mark->task == std::optional<std::size_t>(4));
  std::filesystem::remove_all(dir);
}

TEST_CASE("squeue's answer gives the marked submission's Slurm id: the job's, or its task of the array", "[slurm_job]") {
  const SubmissionMark single{"ghostflow-3-abc", std::nullopt}, task{"ghostflow-sweep-2-abc", 2};
  const auto args = squeue_arguments(single);
  CHECK(has(args, "--name=ghostflow-3-abc"));
  CHECK(has(args, "--states=all"));
  CHECK(slurm_id_from_squeue("118", single) == "118");
  CHECK(slurm_id_from_squeue("", single).empty());
  // An array: one line per running task and one for its pending rest, all the array's id.
  CHECK(slurm_id_from_squeue("120\n120\n120", task) == "120_2");
  CHECK(slurm_id_from_squeue("squeue: warning: something\n  121 ", single) == "121");
}
