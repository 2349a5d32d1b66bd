#pragma once
// What `ghostflow`'s exit status means, so that scripts can tell "the job failed" from "the daemon
// is down" from "you typed it wrong" (printed by `ghostflow --help`).
namespace ghostflow::cli::exit_code {

inline constexpr int ok = 0;             // done; for wait: the job (a sweep: every job) succeeded
inline constexpr int job_failed = 1;     // a job failed or was cancelled; or a local file failed
inline constexpr int refused = 2;        // the daemon refused the request (invalid job, unknown id, ...)
inline constexpr int unreachable = 3;    // no daemon at the URL, or a broken answer
inline constexpr int still_running = 4;  // wait --max-wait ran out first
inline constexpr int usage = 64;         // bad command line (EX_USAGE), or a quantity the sweep lacks

inline constexpr const char* help_text =
    "Exit status: 0 done (wait: the job succeeded; for a sweep, every job), 1 a job failed or was\n"
    "cancelled, or a local file could not be read or written, 2 the daemon refused the request (the\n"
    "message names the JSON path at fault), 3 the daemon cannot be reached, 4 wait --max-wait ran\n"
    "out, 64 bad usage.";

}  // namespace ghostflow::cli::exit_code
