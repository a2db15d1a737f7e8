#!/usr/bin/env bash
# The hostile-input half of CI: builds reachgraph with clang under
# AddressSanitizer and UndefinedBehaviorSanitizer into build-sanitize/, runs
# the Catch2 suite there, then each libFuzzer target of fuzz/ for
# FUZZ_SECONDS (default 60) from the committed seeds. Any sanitizer report,
# crash, uncaught exception, input slower than 20 s or test failure fails
# the run; a fuzzer's failing input is kept in build-sanitize/findings/ and
# printed in base64, so a CI log alone is enough to reproduce it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --sanitizers
build_dir=${REACHGRAPH_SANITIZE_DIR:-build-sanitize}
fuzz_seconds=${FUZZ_SECONDS:-60}
# Line tables only: reports with file and line, at a fraction of -g's build time.
flags="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined -fsanitize=fuzzer-no-link"
CC=clang-16 CXX=clang++-16 cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DREACHGRAPH_BUILD_BENCH=OFF -DREACHGRAPH_FUZZ=ON -DREACHGRAPH_TEST_TIMEOUT=1500 >/dev/null
cmake --build "$build_dir" -j"$(nproc)"

# halt_on_error and abort_on_error so that a report is a failing exit, in
# the suite and in forked children alike.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0}
# Reports with file and line: llvm-16's symbolizer, else any on the PATH.
for symbolizer in /usr/lib/llvm-16/bin/llvm-symbolizer "$(command -v llvm-symbolizer || true)"; do
  if [ -x "$symbolizer" ]; then
    export ASAN_SYMBOLIZER_PATH=$symbolizer
    break
  fi
done
# The Catch2 suite. The CLI, curl smoke, schema and replica scripts plan
# whole examples against the request's time limit (the replicas' against
# lease expiries too), which a program 5-10x slower under the sanitizers
# runs out of; they run in the plain build.
echo "sanitize: the Catch2 suite under ASan+UBSan"
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" --timeout 900 -E '^(cli|smoke|schema|replicas):'

findings="$build_dir/findings"
mkdir -p "$findings"
failed=0
run_fuzzer() {  # run_fuzzer NAME SEED_DIR...
  local name=$1
  shift
  local corpus="$build_dir/corpus/$name"
  mkdir -p "$corpus"
  rm -f "$findings/$name"-*  # only this run's findings
  echo "sanitize: fuzzing $name for ${fuzz_seconds} s"
  if ! "$build_dir/fuzz/$name" "$corpus" "$@" -max_total_time="$fuzz_seconds" -timeout=20 -rss_limit_mb=4096 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/$name-" >"$findings/$name.log" 2>&1; then
    failed=1
    tail -60 "$findings/$name.log"
    for input in "$findings/$name"-*; do
      [ -f "$input" ] || continue
      echo "sanitize: $name failed on $input (base64 follows)"
      base64 -w 0 "$input"
      echo
    done
  else
    grep -E "^stat::number_of_executed_units|^Done" "$findings/$name.log" | tr '\n' ' '
    echo
  fi
}
run_fuzzer strict_json_fuzz fuzz/corpus/json examples
run_fuzzer request_reader_fuzz fuzz/corpus/json examples
run_fuzzer base64_fuzz fuzz/corpus/base64
run_fuzzer urdf_reader_fuzz fuzz/corpus/urdf
run_fuzzer mesh_loader_fuzz fuzz/corpus/mesh
if [ "$failed" -ne 0 ]; then
  echo "sanitize: a fuzzer found an input that fails (above)"
  exit 1
fi
echo "sanitize: all fuzzers ran clean"
