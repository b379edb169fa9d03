#!/usr/bin/env bash
# Installs, builds and runs every test; fails when any test fails.
#
#   bash scripts/test.sh [--sanitize] [--werror] [-- CTEST_ARGS...]
#
# The default run builds build/ and runs ctest there. `--sanitize` builds build-asan/ with
# AddressSanitizer and UndefinedBehaviorSanitizer instead: any finding aborts the process and
# fails its test. ctest also checks that `cmake --install` yields a package usable through
# `find_package(hatp)` (the `install:` tests). After ctest, the Python package's tests run with
# pytest against the freshly built package (build/python), except with --sanitize, whose build
# has no Python module.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
setup_args=()
build_dir="$repo_root/build"
ctest_args=()

while [[ $# -gt 0 ]]; do
  case "$1" in
    --sanitize) setup_args+=(--sanitize); build_dir="$repo_root/build-asan"; shift ;;
    --werror) setup_args+=(--werror); shift ;;
    --) shift; ctest_args=("$@"); break ;;
    -h|--help) sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "test.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done

bash "$repo_root/scripts/setup.sh" --build-dir "$build_dir" "${setup_args[@]}"

# A sanitizer finding must end the process with a signal, never a plain exit status that a CLI
# test could mistake for one of hatp's own exit codes.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="abort_on_error=1:halt_on_error=1:print_stacktrace=1"

jobs="$(nproc 2>/dev/null || echo 2)"
ctest --test-dir "$build_dir" --output-on-failure --no-tests=error -j "$jobs" --timeout 900 "${ctest_args[@]}"

if [[ -d "$build_dir/python/hatp" && ${#ctest_args[@]} -eq 0 ]]; then
  echo "test.sh: Python tests (pytest)"
  PYTHONPATH="$build_dir/python" HATP_BINARY="$build_dir/hatp" \
    /usr/bin/python3 -m pytest -q -p no:cacheprovider "$repo_root/python/tests"
fi
