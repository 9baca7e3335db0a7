#!/bin/sh
# Build the reply fuzzer in a separate clang tree (build/fuzz) and run it for N seconds.
#   tests/fuzz/run_fuzz.sh [seconds=30] [extra libFuzzer flags...]
# Needs clang and libclang-rt-dev (Debian 12: clang-14, libclang-rt-14-dev). New corpus entries
# go to build/fuzz/tests/fuzz/corpus_work; crash reproducers to build/fuzz/tests/fuzz/.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-30}
[ $# -gt 0 ] && shift
jobs=${JOBS:-2}
cd "$root"
CC=${CC:-clang} CXX=${CXX:-clang++} cmake -S . -B build/fuzz -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROMSCOPE_BUILD_BENCH=OFF
cmake --build build/fuzz -j"$jobs" --target romscope_fuzz_replies
out=build/fuzz/tests/fuzz
mkdir -p "$out/corpus_work"
exec "$out/romscope_fuzz_replies" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -dict=tests/fuzz/replies.dict -artifact_prefix="$out/" -print_final_stats=1 "$@" \
  "$out/corpus_work" tests/fuzz/corpus
