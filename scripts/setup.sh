#!/usr/bin/env bash
# Installs the Debian packages toponav builds against, skipping those already present.
# Idempotent; used by scripts/demo.sh and scripts/test.sh. Needs root (or sudo) only when
# something is missing.
set -euo pipefail

PACKAGES=(
  build-essential dpkg-dev cmake ninja-build ccache pkg-config git clang-format clang-tidy clang-14
  libclang-rt-14-dev
  libeigen3-dev libserial-dev libopencv-dev libceres-dev libpcl-dev zlib1g-dev python3
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libbz2-dev
  librosbag-storage-dev libroscpp-core-dev libroscpp-dev python3-rosmaster libros-rosgraph-msgs-dev
  libstd-msgs-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
  libtf2-msgs-dev libvisualization-msgs-dev libdiagnostic-msgs-dev
  python3-tf2-ros
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
