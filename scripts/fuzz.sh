#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/) with clang and runs each for a while on its seed corpus.
#
#   bash scripts/fuzz.sh [--seconds N] [--build-dir DIR] [--jobs N] [HARNESS...]
#
# Harnesses: fuzz_check fuzz_plan fuzz_lsp fuzz_document (default: all). Each runs N seconds
# (default 30: the smoke run of .ci/run; use 3600 for a real campaign). New coverage is kept in
# fuzz-corpus/HARNESS/ (reused by the next run); a crash, leak or timeout is written to
# fuzz-findings/ and makes the script exit 1. docs/fuzzing.md says how to reproduce a finding
# and turn it into a regression test.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=30
build_dir="$repo_root/build-fuzz"
jobs="$(nproc 2>/dev/null || echo 2)"
harnesses=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --build-dir) build_dir="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1'" >&2; exit 2 ;;
    *) harnesses+=("$1"); shift ;;
  esac
done
[[ ${#harnesses[@]} -gt 0 ]] || harnesses=(fuzz_check fuzz_plan fuzz_lsp fuzz_document)

# Everything else the build needs comes from setup.sh; the fuzzers add clang and its runtimes.
bash "$repo_root/scripts/setup.sh" --no-build
missing=()
for package in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed' || missing+=("$package")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q && apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$repo_root" -B "$build_dir" -G Ninja "${launcher[@]}" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHATP_FUZZ=ON -DBUILD_TESTING=OFF -DHATP_PYTHON=OFF >/dev/null
cmake --build "$build_dir" -j "$jobs" --target fuzzers

# Seeds: every domain in the repository (examples and test files) for the language harnesses,
# recorded editor sessions for the server's message loop.
seeds="$build_dir/seeds"
rm -rf "$seeds" && mkdir -p "$seeds/hatp" "$seeds/lsp"
find "$repo_root/examples" "$repo_root/tests" -name '*.hatp' -exec cp {} "$seeds/hatp/" \;
cp "$repo_root"/fuzz/seeds/lsp/* "$seeds/lsp/"
findings="$repo_root/fuzz-findings"
mkdir -p "$findings"

export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="abort_on_error=1:halt_on_error=1:print_stacktrace=1"
status=0
for harness in "${harnesses[@]}"; do
  corpus="$repo_root/fuzz-corpus/$harness"
  mkdir -p "$corpus"
  extra=()
  if [[ $harness == fuzz_lsp ]]; then
    extra=(-dict="$repo_root/fuzz/lsp.dict"); seed_dir="$seeds/lsp"
  else
    seed_dir="$seeds/hatp"
  fi
  echo "== $harness: ${seconds}s =="
  # -timeout: one input taking longer than this is a hang (the planner's own limits are far
  # smaller); -rss_limit_mb: memory the limits should have prevented.
  if ! "$build_dir/fuzz/$harness" "$corpus" "$seed_dir" "${extra[@]}" -max_total_time="$seconds" \
      -timeout=20 -rss_limit_mb=3072 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$findings/$harness-" 2>"$build_dir/$harness.log"; then
    echo "fuzz.sh: $harness found a problem (log: $build_dir/$harness.log):" >&2
    grep -E "ERROR|SUMMARY|Test unit written" "$build_dir/$harness.log" >&2 || tail -20 "$build_dir/$harness.log" >&2
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$build_dir/$harness.log" | tr '\n' ' ' || true
  echo
done
exit $status
