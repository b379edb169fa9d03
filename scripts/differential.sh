#!/usr/bin/env bash
# Runs the differential test (the planner against a naive tree search on generated domains)
# over more seeds than CI does.
#
#   bash scripts/differential.sh [FIRST [COUNT]] [--build-dir DIR]
#
# Defaults: seeds 1..5000. The test program is built first (in build/ unless --build-dir is
# given). A disagreement prints the generated domain, the problem, the model and both answers;
# regenerate the same domain with the same seed.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$repo_root/build"
first=1
count=5000
positional=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) positional+=("$1"); shift ;;
  esac
done
[[ ${#positional[@]} -ge 1 ]] && first="${positional[0]}"
[[ ${#positional[@]} -ge 2 ]] && count="${positional[1]}"

if [[ ! -d "$build_dir" ]]; then
  bash "$repo_root/scripts/setup.sh" --build-dir "$build_dir" --no-build
  cmake -S "$repo_root" -B "$build_dir" -G Ninja
fi
cmake --build "$build_dir" --target test_differential
cd "$repo_root"
HATP_DIFFERENTIAL_SEEDS="$first:$count" "$build_dir/tests/test_differential" "the planner agrees*"
