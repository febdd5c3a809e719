#!/usr/bin/env bash
# Installs, from Debian 12 packages only, whatever the build needs and is missing.
# Idempotent: with everything present it changes nothing and touches no network.
set -euo pipefail

# make: cmake's generator (a minimal Debian has none). python3 runs the client tests;
# chromium is the headless browser of the web page test. slurmctld, slurmd, slurm-client
# and munge are the single-node Slurm of the cluster tests (scripts/local-slurm.sh) and the
# client commands of aeroeld's Slurm executor (sbatch, squeue, scancel, scontrol).
# libjs-dygraphs is the web page's charting library (compiled into the daemon);
# python3-matplotlib draws the scripts' and the Python client's figures; python3-venv and
# python3-setuptools and python3-wheel install the Python client as a package without a
# download.
packages=(g++ make cmake pkg-config libeigen3-dev libcpp-httplib-dev nlohmann-json3-dev
          libsqlite3-dev libgtest-dev python3 chromium
          slurmctld slurmd slurm-client munge
          libjs-dygraphs python3-matplotlib python3-venv python3-setuptools python3-wheel)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
