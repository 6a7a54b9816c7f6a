#!/usr/bin/env bash
# The size guard (style: small units): no function outside tests over 80 lines (clang-tidy's
# readability-function-size, lines including blank lines and comments) and no file outside tests
# over 400 lines. Prints each offender and exits 1 when there is one. Usage:
# scripts/size_guard.sh [BUILD_DIR] (needs BUILD_DIR/compile_commands.json; ctest runs it as
# style.size_guard).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
tidy="${CLANG_TIDY:-clang-tidy}"
if ! command -v "$tidy" > /dev/null || [ ! -f "$build/compile_commands.json" ]; then
  echo "size guard: needs $tidy (scripts/setup.sh installs it) and $build/compile_commands.json" >&2
  exit 2
fi
status=0
mapfile -t sources < <(git ls-files 'exec/*.cc' 'hal/*.cc' 'tasks/*.cc' 'algorithms/*.cc')
mapfile -t all < <(git ls-files 'exec/*.cc' 'exec/*.h' 'hal/*.cc' 'hal/*.h' 'tasks/*.cc' 'tasks/*.h' \
  'algorithms/*.cc' 'algorithms/*.h')
for f in "${all[@]}"; do
  n=$(wc -l < "$f")
  if [ "$n" -gt 400 ]; then
    echo "$f: $n lines (a file outside tests has at most 400)"
    status=1
  fi
done
config='{Checks: "-*,readability-function-size", CheckOptions: [{key: readability-function-size.LineThreshold, value: 80}]}'
# "file:line:col: warning: function 'F' exceeds ..." is followed by "...: note: N lines ...".
# clang-tidy exits non-zero on a file with warnings (xargs then 123): the findings decide here.
out=$(printf '%s\n' "${sources[@]}" | { xargs -P "${JOBS:-2}" -n 8 "$tidy" -p "$build" --quiet \
  --config="$config" --header-filter='/(exec|hal|tasks|algorithms)/' 2>/dev/null || true; } |
  awk -v root="$PWD/" '
    /warning: function .* exceeds/ { split($0, p, ": warning: "); where = p[1]; sub(root, "", where)
                                     match($0, /function \047[^\047]*\047/)
                                     name = substr($0, RSTART + 10, RLENGTH - 11) }
    /note: [0-9]+ lines/ && where != "" { match($0, /note: [0-9]+/)
                                           print where ": " name " is " substr($0, RSTART + 6, RLENGTH - 6) " lines (at most 80)"
                                           where = "" }' | sort -u)
if [ -n "$out" ]; then
  echo "$out"
  status=1
fi
[ "$status" -eq 0 ] && echo "size guard: every function within 80 lines, every file within 400"
exit "$status"
