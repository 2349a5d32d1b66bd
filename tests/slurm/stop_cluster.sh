#!/bin/bash
# stop_cluster.sh STATE_DIR: stops what start_cluster.sh STATE_DIR started (slurmd, slurmctld, munged).
D=${1:?state directory}
for pid_file in $D/run/slurmd.pid $D/run/slurmctld.pid $D/munge/run/munged.pid; do
  [ -f $pid_file ] && kill "$(cat $pid_file)" 2>/dev/null
done
exit 0
