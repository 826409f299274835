#!/usr/bin/env bash
# Set up WETGRAN on a fresh Debian 12 machine and run its main job:
#   1. install the Debian packages it needs (tools/install-deps.sh),
#   2. fetch the pinned LAMMPS source (tools/fetch-lammps.sh) and build the stock LAMMPS the
#      plugin loads into (tools/build-lammps.sh), both cached in ~/.cache/wetgran,
#   3. configure and build WETGRAN in build/: build/wetgranplugin.so, build/lmp (LAMMPS with
#      WETGRAN compiled in) and the tests,
#   4. run the main job (tools/main-job.sh).
# WETGRAN_SKIP_MAIN_JOB=1 stops after the build.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
start=$(date +%s)

if [ "$(id -u)" = 0 ]; then
  tools/install-deps.sh
else
  echo "setup: not root, skipping the package installation (see tools/install-deps.sh)"
fi

src=$(tools/fetch-lammps.sh)
stock=$(tools/build-lammps.sh)
echo "setup: LAMMPS source $src"
echo "setup: stock LAMMPS build $stock"

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# relative paths in ccache's keys let every clone share the cached LAMMPS objects
export CCACHE_BASEDIR="$here"
cmake -S . -B build -DLAMMPS_SOURCE_DIR="$src/src" -DLAMMPS_BINARY_DIR="$stock" \
  -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}"
cmake --build build -j "$(nproc)"
echo "setup: built in $(( $(date +%s) - start )) s"

if [ "${WETGRAN_SKIP_MAIN_JOB:-0}" != 1 ]; then
  tools/main-job.sh
fi
