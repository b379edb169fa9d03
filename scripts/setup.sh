#!/usr/bin/env bash
# Installs what hatp needs on Debian 12 and builds it.
#
#   bash scripts/setup.sh [--build-dir DIR] [--build-type TYPE] [--werror] [--sanitize] [--no-build]
#
# Packages are installed with apt only when one of them is missing, so re-runs are fast and work
# offline. Run as root (or with sudo available). The default build goes to build/ (RelWithDebInfo),
# where the program is build/hatp. The Python package `hatp` is built for /usr/bin/python3 and
# installed into its site directory, so that `python3 -c "import hatp"` works afterwards (not
# with --sanitize, whose build leaves the Python module out).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$repo_root/build"
build_type="RelWithDebInfo"
werror=OFF
sanitize=OFF
do_build=1

while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --build-type) build_type="$2"; shift 2 ;;
    --werror) werror=ON; shift ;;
    --sanitize) sanitize=ON; shift ;;
    --no-build) do_build=0; shift ;;
    -h|--help) sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done

# Build tools and libraries (the -dev packages carry the CMake configs), plus what the later
# tests drive: tmux (REPL on a real terminal), neovim (LSP client), graphviz (`--format svg`, and
# the pictures rendered in the tests) and python3-jsonschema (the outputs checked against docs/schema).
# The Python module needs python3-dev and pybind11; its tests use pytest, pandas, Dask
# (python3-distributed) and matplotlib (docs/python.md's examples).
packages=(
  cmake ninja-build g++ pkg-config git ccache
  tao-pegtl-dev libfmt-dev catch2 libcli11-dev nlohmann-json3-dev libedit-dev
  tmux neovim graphviz python3-jsonschema
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-pandas python3-distributed python3-matplotlib
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$package")
  fi
done

if [[ ${#missing[@]} -gt 0 ]]; then
  echo "setup.sh: installing ${missing[*]}"
  as_root=()
  if [[ $(id -u) -ne 0 ]]; then
    if command -v sudo >/dev/null; then as_root=(sudo); else
      echo "setup.sh: missing packages (${missing[*]}) and not root; run as root" >&2; exit 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -q
  "${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

[[ $do_build -eq 1 ]] || exit 0

jobs="$(nproc 2>/dev/null || echo 2)"
# Options are passed explicitly every time so that an earlier configuration cached in the build
# directory (say, -DHATP_WERROR=ON) does not leak into this one.
# ccache, where installed, makes rebuilds of unchanged files (another build directory, a re-run
# of CI on the same machine) nearly free; it is optional.
# CCACHE_NOHASHDIR: an object does not depend on which build directory compiled it, so the
# shared-library test's scratch build (tests/CMakeLists.txt) reuses this build's objects.
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); export CCACHE_NOHASHDIR=1; fi
# The Python module is left out of a sanitizer build: an ASan-instrumented extension loads only
# into a Python started with the sanitizer runtime preloaded.
python_module=ON
[[ $sanitize == ON ]] && python_module=OFF
python_args=(-DHATP_PYTHON="$python_module")
if [[ -x /usr/bin/python3 ]]; then python_args+=(-DPython_EXECUTABLE=/usr/bin/python3); fi
cmake -S "$repo_root" -B "$build_dir" -G Ninja "${launcher[@]}" \
  -DCMAKE_BUILD_TYPE="$build_type" -DHATP_WERROR="$werror" -DHATP_SANITIZE="$sanitize" "${python_args[@]}"
cmake --build "$build_dir" -j "$jobs"

# `import hatp` from anywhere: a copy of the built package in Python's site directory (a copy
# rather than a .pth pointing into build/, so that it survives a removed or moved checkout).
if [[ $python_module == ON ]]; then
  as_root=()
  [[ $(id -u) -ne 0 ]] && command -v sudo >/dev/null && as_root=(sudo)
  if "${as_root[@]}" cmake --install "$build_dir" --component python >/dev/null; then
    echo "setup.sh: installed the Python package hatp for /usr/bin/python3"
  else
    echo "setup.sh: could not install the Python package (not root?); use PYTHONPATH=$build_dir/python" >&2
  fi
fi
