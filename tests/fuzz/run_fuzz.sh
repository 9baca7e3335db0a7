#!/bin/sh
# Build one fuzzer in a separate clang tree (build/fuzz) and run it for N seconds.
#   [FUZZ_TARGET=name] tests/fuzz/run_fuzz.sh [seconds=30] [extra libFuzzer flags...]
# name: replies (the default: the NDI reply framer and parsers), c3d, trc, carriers,
# calibration, recording or rom (romscope_fuzz_<name>, seed corpus tests/fuzz/corpus_<name>).
# Needs clang and libclang-rt-dev (Debian 12: clang-14, libclang-rt-14-dev). New corpus entries
# go to build/fuzz/tests/fuzz/corpus_work (corpus_<name>_work for the others); crash
# reproducers to build/fuzz/tests/fuzz/.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-30}
[ $# -gt 0 ] && shift
jobs=${JOBS:-2}
name=${FUZZ_TARGET:-replies}
case "$name" in
  replies | c3d | trc | carriers | calibration | recording | rom) ;;
  *) echo "run_fuzz.sh: unknown FUZZ_TARGET '$name'" >&2; exit 2 ;;
esac
cd "$root"
CC=${CC:-clang} CXX=${CXX:-clang++} cmake -S . -B build/fuzz -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROMSCOPE_BUILD_BENCH=OFF
cmake --build build/fuzz -j"$jobs" --target "romscope_fuzz_$name"
out=build/fuzz/tests/fuzz
if [ "$name" = replies ]; then
  mkdir -p "$out/corpus_work"
  exec "$out/romscope_fuzz_replies" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -dict=tests/fuzz/replies.dict -artifact_prefix="$out/" -print_final_stats=1 "$@" \
    "$out/corpus_work" tests/fuzz/corpus
fi
mkdir -p "$out/corpus_${name}_work"
exec "$out/romscope_fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -malloc_limit_mb=1024 -max_len=65536 -artifact_prefix="$out/$name-" -print_final_stats=1 "$@" \
  "$out/corpus_${name}_work" "tests/fuzz/corpus_$name"
