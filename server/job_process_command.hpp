#pragma once
// `ghostflowd job-process`: the child process the daemon runs each job in (jobs/job_process.hpp
// starts it; jobs/job_process_protocol.hpp is what they say). It reads its request on stdin,
// limits its own address space, runs the engine and streams everything it produces, checkpoints
// included, back on stdout; the daemon stores it. A crash here costs this job only.
// Signals: SIGTERM stops the run within one step (a cancel); SIGUSR1 stops it with a checkpoint
// first (the daemon shutting down); SIGINT is ignored (the daemon's Ctrl-C is the daemon's).
namespace ghostflow::server {

// `daemon_pid`: the daemon that started this process (`--daemon-pid`), whose death ends it; 0 for
// a detached job (a Slurm job, GHOSTFLOW_DETACHED_JOB), whose parent is slurmstepd.
// Exit status: 0 when a result frame was sent (whatever the run's status), 2 for an unreadable
// request or a daemon already gone.
int job_process_command(long daemon_pid);

}  // namespace ghostflow::server
