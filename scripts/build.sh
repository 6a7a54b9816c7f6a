#!/usr/bin/env bash
# Configures and builds toponav into build/ (Ninja, ccache when present). Used by demo.sh and
# test.sh; BUILD_TYPE overrides the default RelWithDebInfo.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" >/dev/null
# Two cores: two jobs keep memory and the machine responsive.
ninja -C build -j "${JOBS:-2}" "$@"  # targets: all by default (demo.sh: the binary alone)
