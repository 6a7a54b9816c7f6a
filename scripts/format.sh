#!/usr/bin/env bash
# Formats every C++ source in place with the root .clang-format (ctest's format test checks it).
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files --cached --others --exclude-standard '*.h' '*.cc' | xargs clang-format -i
