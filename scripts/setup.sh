#!/usr/bin/env bash
# Installs the Debian packages tres needs, only those missing. Idempotent; run as root
# (or with sudo available). Nothing is downloaded from anywhere but Debian's archive.
set -euo pipefail

# What each package is for is in README.md ("Dependencies").
packages=(
  cmake g++ ninja-build pkg-config git python3
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libpng-dev zlib1g-dev libfreetype-dev fonts-dejavu-core libassimp-dev libqhull-dev libxxhash-dev
  ffmpeg
)
# Extra packages for the test suite only: a headless browser for the HTML checks, a
# single-machine Slurm that tests/sweep starts with its own configuration, and clang with its
# sanitizer and libFuzzer runtimes for the sanitize and fuzz stages (scripts/check-build.sh;
# without them those stages are skipped, loudly, and fail where CI=true).
optional=(chromium slurmctld slurmd slurm-client munge clang libclang-rt-14-dev)
if [[ "${1:-}" == "--test" ]]; then
  packages+=("${optional[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
  # The test extras are optional: those tests skip with a message where they cannot be had.
  required=()
  for p in "${missing[@]}"; do [[ " ${optional[*]} " == *" $p "* ]] || required+=("$p"); done
  ((${#required[@]} == 0)) || $SUDO apt-get install -y -qq --no-install-recommends "${required[@]}"
fi
