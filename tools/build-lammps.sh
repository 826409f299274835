#!/usr/bin/env bash
# Build the stock LAMMPS (no WETGRAN) that the plugin is loaded into, once per LAMMPS
# release, option set and compiler; the build is cached outside the clone.
# Prints the build folder (holding lmp and liblammps.so) on stdout.
#
#   tools/build-lammps.sh [4Feb2025|4Jul2026]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
release=${1:-${WETGRAN_LAMMPS_RELEASE:-4Feb2025}}
src=$("$here/tools/fetch-lammps.sh" "$release")
cache=${WETGRAN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/wetgran}
key=$( (cat "$here/cmake/LammpsOptions.cmake"; echo "$release"; c++ --version | head -n 1;
        mpicxx --showme:version 2>/dev/null || true) | sha256sum | cut -c1-12)
build="$cache/build/lammps-$release-$key"
if [ -f "$build/.complete" ] && [ -x "$build/lmp" ]; then
  echo "$build"
  exit 0
fi
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
echo "build-lammps: building LAMMPS $release in $build" >&2
cmake -S "$src/cmake" -B "$build" -C "$here/cmake/LammpsOptions.cmake" "${launcher[@]}" >&2
cmake --build "$build" -j "$(nproc)" >&2
touch "$build/.complete"
echo "$build"
