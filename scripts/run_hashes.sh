#!/usr/bin/env bash
# Prints the run hash of every shipped scenario and of each world format's short run, one
# "name hash" line each: run it before and after a change that must not change behaviour (a
# refactor) and compare. Usage: scripts/run_hashes.sh [OUTDIR] (needs build/toponav and
# ../shared beside the checkout).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/run_hashes}"
rm -rf "$out"  # each run refuses a folder holding an earlier run's outputs
bin=${TOPONAV_BIN:-build/toponav}  # another binary (a copy, while you rebuild)
shared=../shared/data
hash() { grep -o 'run_hash [0-9a-f]*' | head -1 | cut -d' ' -f2; }
sim() {
  local name="$1"
  shift
  echo "$name $("$bin" sim "$@" --out "$out/$name" | hash)"
}
sim demo --config config/kobuki.yaml --scenario config/scenarios/demo.yaml --record
sim explore_map --config config/kobuki.yaml --world config/worlds/two_rooms.yaml --mission explore \
  --save-map "$out/two_rooms.tpm"
sim route --config config/kobuki.yaml --world config/worlds/two_rooms.yaml --map "$out/two_rooms.tpm" \
  --route-to 3.5,1.8,0 --duration-s 60 --record
sim plain --duration-s 5 --record
sim world_map_server --world config/worlds/two_rooms.yaml --duration-s 10
sim world_movingai --world "$shared/movingai/arena.map" --duration-s 10
sim world_barn --world "$shared/barn/worlds_sample/world_0.world" --duration-s 10
sim explore_vantage --world config/worlds/two_rooms.yaml --mission explore
sim explore_frontier --world config/worlds/two_rooms.yaml --mission explore --config config/explore_frontier.yaml
# The A* + DWA baseline with its A* on the worker (the default), and inline as the thesis ran it
# (config/thesis_baseline.yaml: on odometry, 24 m window; inline it does not fit beside
# localization).
mkdir -p "$out"
printf 'nav:\n  controller: astar-dwa\n  astar_on_worker: false\n  costmap_size_m: 24\nlocalization:\n  keyframes: false\n' >"$out/astar_dwa.yaml"
printf 'nav:\n  controller: astar-dwa\n' >"$out/astar_worker.yaml"
sim demo_astar_dwa --config "$out/astar_dwa.yaml" --scenario config/scenarios/demo.yaml
sim demo_astar_worker --config "$out/astar_worker.yaml" --scenario config/scenarios/demo.yaml
for s in config/scenarios/nav/*.yaml; do
  sim "$(basename "$s" .yaml)" --config config/kobuki.yaml --scenario "$s"
done
