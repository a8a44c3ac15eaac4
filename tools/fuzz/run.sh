#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/*_fuzz.cpp) with clang++-14 in their own
# build directory and runs each one:
#   tools/fuzz/run.sh [SECONDS_PER_TARGET]   default 10 (the short run of ctest and CI);
#                                            e.g. 3600 for a long run
# Every target first replays its seed corpus (tests/fuzz/corpus/TARGET/) and its kept
# findings (tests/fuzz/regressions/TARGET/, each once: a fixed crash must stay fixed),
# then mutates for SECONDS_PER_TARGET. New interesting inputs go to the scratch corpus in
# the build directory (copy the good ones into tests/fuzz/corpus/ by hand); a crash writes
# BUILD/findings/TARGET-crash-* and fails the run. Exit 0 when nothing was found.
set -euo pipefail
seconds=${1:-10}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${CAMSTICK_FUZZ_BUILD_DIR:-$here/build-fuzz}
compiler=${CAMSTICK_FUZZ_CXX:-clang++-14}
if ! command -v "$compiler" >/dev/null; then
  echo "fuzz: $compiler not found (Debian: clang-14 libclang-rt-14-dev)" >&2
  exit 77  # ctest SKIP_RETURN_CODE
fi
# A compiler without libFuzzer (no libclang-rt-14-dev) skips rather than fails.
probe=$(mktemp -d)
printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' >"$probe/p.cpp"
if ! "$compiler" -fsanitize=fuzzer,address "$probe/p.cpp" -o "$probe/p" 2>/dev/null; then
  rm -rf "$probe"
  echo "fuzz: $compiler cannot build a libFuzzer target (libclang-rt-14-dev missing?)" >&2
  exit 77
fi
rm -rf "$probe"
mkdir -p "$build"
cmake -S "$here/tools/fuzz" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="$compiler" >"$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "${CAMSTICK_FUZZ_JOBS:-2}" >"$build/build.log" 2>&1 || { tail -40 "$build/build.log" >&2; exit 1; }

status=0
mkdir -p "$build/findings"
for harness in "$here"/tests/fuzz/*_fuzz.cpp; do
  target=$(basename "$harness" .cpp)
  name=${target%_fuzz}
  seeds="$here/tests/fuzz/corpus/$name"
  regressions="$here/tests/fuzz/regressions/$name"
  scratch="$build/corpus/$name"
  mkdir -p "$scratch"
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    if ! "$build/$target" -runs=0 "$regressions"/* >"$build/$name.regressions.log" 2>&1; then
      echo "fuzz: $name: a kept finding fails again (log: $build/$name.regressions.log)" >&2
      status=1
    fi
  fi
  # A bag's connection headers carry the message definitions: its smallest seed is ~8 kB.
  max_len=8192
  [ "$name" = rosbag ] && max_len=32768
  # The smallest MCAP seed with its message definitions is ~3 kB, a .db3 of 512-byte pages ~4 kB.
  [ "$name" = mcap ] && max_len=16384
  [ "$name" = rosbag2_sqlite ] && max_len=16384
  if "$build/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
      -artifact_prefix="$build/findings/$name-" "$scratch" "$seeds" >"$build/$name.log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$build/$name.log" | grep -o '[0-9]*$' || true)
    [ -n "$runs" ] || runs=$(grep -oE '#[0-9]+' "$build/$name.log" | tail -1 | tr -d '#')
    echo "fuzz: $name: ${runs:-?} inputs in ${seconds} s, no finding"
  else
    echo "fuzz: $name: FINDING (log: $build/$name.log; input: $(ls "$build/findings/$name-"* 2>/dev/null | head -1))" >&2
    grep -m3 -E 'fuzz finding|ERROR: AddressSanitizer|runtime error|SUMMARY' "$build/$name.log" >&2 || true
    status=1
  fi
done
exit $status
