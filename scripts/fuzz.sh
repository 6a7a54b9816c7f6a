#!/usr/bin/env bash
# Builds the libFuzzer targets of both device decoders with clang-14 (address and undefined
# behaviour sanitizers) and runs each for a bounded time. Usage: scripts/fuzz.sh [seconds] [outdir]
# Exits non-zero on the first crash, leak or sanitizer report (the reproducer is left in outdir).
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
# Seed corpora: the real URG-04LX capture and the protocol test vectors.
mkdir -p "$out/corpus_scip" "$out/corpus_kobuki"
cp ../shared/data/hokuyo_scip2/*.txt "$out/corpus_scip/" 2>/dev/null || true
cp tests/data/*.bin "$out/corpus_kobuki/" 2>/dev/null || true
for target in kobuki scip; do
  echo "fuzz: $target for ${seconds} s"
  (cd "$out" && "./${target}_fuzz" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=1024 \
     -print_final_stats=1 "corpus_${target}" 2>&1 | tail -n 12)
done
