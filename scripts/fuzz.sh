#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (address and undefined behaviour sanitizers) and runs
# each for a bounded time: both device decoders, the YAML config reader, the scenario and world
# loaders, and the ROS bag reader. Usage: scripts/fuzz.sh [seconds] [outdir]
# Exits non-zero on the first crash, leak or sanitizer report (the reproducer is left in outdir).
# A fixed seed (-seed=1) keeps the runs repeatable: a longer run explores a superset.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
out="${2:-build/fuzz}"
mkdir -p "$out/views"
# The decoders only need their own headers (hal/base.h and the protocol headers).
ln -sfn "$PWD" "$out/views/src"
cxx="${CLANGXX:-clang++-14}"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I "$PWD")
"$cxx" "${flags[@]}" tests/fuzz/kobuki_fuzz.cc hal/kobuki/kobuki_protocol.cc -o "$out/kobuki_fuzz"
"$cxx" "${flags[@]}" tests/fuzz/scip_fuzz.cc hal/urg/scip_protocol.cc -o "$out/scip_fuzz"
# The config's keys are the parameter tables in the tasks' and algorithms' headers.
"$cxx" "${flags[@]}" -isystem /usr/include/eigen3 tests/fuzz/config_fuzz.cc \
  exec/app/config/config.cc exec/app/config/config_fields.cc exec/app/config/config_keys.cc \
  exec/app/config/config_reader.cc \
  exec/task_table.cc -lyaml-cpp -o "$out/config_fuzz"
"$cxx" "${flags[@]}" tests/fuzz/scenario_world_fuzz.cc hal/sim/scenario_loader.cc \
  hal/sim/world_loader.cc algorithms/geometry/occupancy_grid.cc -I/usr/include/opencv4 -lyaml-cpp \
  -lopencv_imgcodecs -lopencv_core -o "$out/world_fuzz"
"$cxx" "${flags[@]}" tests/fuzz/bag_fuzz.cc exec/log/bag_reader.cc exec/log/ros_wire.cc \
  -lbz2 -lroslz4 -o "$out/bag_fuzz"
# Seed corpora: the real URG-04LX capture and the protocol test vectors.
mkdir -p "$out/corpus_scip" "$out/corpus_kobuki" "$out/corpus_config" "$out/corpus_world" \
  "$out/corpus_bag"
cp ../shared/data/hokuyo_scip2/*.txt "$out/corpus_scip/" 2>/dev/null || true
cp tests/data/*.bin "$out/corpus_kobuki/" 2>/dev/null || true
cp config/kobuki.yaml "$out/corpus_config/"
# The world corpus: the first byte picks the loader (0 scenario, 1 map_server YAML, 3 .map, 4
# .world).
for s in config/scenarios/*.yaml; do (printf '\000'; cat "$s") > "$out/corpus_world/$(basename "$s")"; done
(printf '\001'; cat config/worlds/two_rooms.yaml) > "$out/corpus_world/map_server.yaml"
(printf '\003'; head -c 3000 ../shared/data/movingai/arena.map) > "$out/corpus_world/arena.map" 2>/dev/null || true
# A short recorded run seeds the bag reader, when the binary is built.
if [ -x build/toponav ]; then
  build/toponav sim --out "$out/seed_run" --duration-s 0.5 --record > /dev/null 2>&1 &&
    cp "$out/seed_run/run.bag" "$out/corpus_bag/" || true
fi
for target in kobuki scip config world bag; do
  echo "fuzz: $target for ${seconds} s"
  (cd "$out" && "./${target}_fuzz" -seed=1 -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=1024 \
     -print_final_stats=1 "corpus_${target}" 2>&1 | tail -n 12)
done
