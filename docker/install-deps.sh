#!/usr/bin/env bash
# Installs ghostflow's build and test dependencies on Debian 12 from docker/debian-packages.txt.
# Run as root (CI and the Docker build are root; on a workstation use sudo).
set -euo pipefail
list="$(dirname "$0")/${1:-debian-packages.txt}"
export DEBIAN_FRONTEND=noninteractive
apt-get update
grep -v '^\s*#' "$list" | grep -v '^\s*$' | xargs apt-get install -y --no-install-recommends
