#!/usr/bin/env bash
# The whole test suite (ctest: unit tests, mpi.two_ranks, the examples on 1 and 2 ranks, the
# plugin in the stock LAMMPS, the Python tools) under AddressSanitizer + UndefinedBehavior-
# Sanitizer, in a build of its own (doc/sanitizers.md). .ci/run runs it after ctest.
#
#   tools/sanitize.sh [build dir]     configure, build (nice -n 10, -j2), run, summarise
#   tools/sanitize.sh --env [dir]     print the sanitizer environment (to run a test by hand:
#                                     eval "$(tools/sanitize.sh --env)")
#
# The build dir defaults to build-sanitize/ (ignored by git). Reports go to
# <build dir>/sanitizer-reports/{asan,ubsan}.<program>.<pid>; every run starts with that
# folder empty. Exit status 0 only when every test passed and no report was written.
# WETGRAN_SANITIZE_JOBS (default 2) sets the build and ctest parallelism,
# WETGRAN_SANITIZE_CTEST_ARGS adds ctest arguments (e.g. "-R Normal"),
# WETGRAN_SANITIZE_EXCLUDE (default: the campaign tests, which drive through Snakemake and
# Slurm the same LAMMPS runs as the study tests, at several times their cost) the tests left
# out ("" for none).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

print_env=0
if [ "${1:-}" = "--env" ]; then
  print_env=1
  shift
fi
build=${1:-build-sanitize}
case "$build" in /*) ;; *) build="$here/$build" ;; esac
reports="$build/sanitizer-reports"
jobs=${WETGRAN_SANITIZE_JOBS:-2}

# halt on the first error of a process (ASan's default; UBSan through
# -fno-sanitize-recover=undefined): the test fails and the report names the first error.
# Leak checking stays on; Open MPI's allocations kept until exit are suppressed by
# tools/lsan.supp, which needs complete allocation stacks (slow unwinder on malloc) and MCA
# components that stay mapped.
sanitizer_env=(
  "ASAN_OPTIONS=log_path=$reports/asan:log_exe_name=1:halt_on_error=1:detect_leaks=1:fast_unwind_on_malloc=0:check_initialization_order=1:strict_init_order=1:print_suppressions=0"
  "UBSAN_OPTIONS=log_path=$reports/ubsan:log_exe_name=1:print_stacktrace=1:halt_on_error=1:print_suppressions=0"
  "LSAN_OPTIONS=suppressions=$here/tools/lsan.supp:print_suppressions=0"
  "OMPI_MCA_mca_base_component_disable_dlclose=1"
)
if [ "$print_env" = 1 ]; then
  echo "mkdir -p '$reports'"
  for v in "${sanitizer_env[@]}"; do echo "export '$v'"; done
  exit 0
fi

start=$(date +%s)
src=$(tools/fetch-lammps.sh)
stock=$(nice -n 10 tools/build-lammps.sh)
echo "sanitize: LAMMPS source $src, stock LAMMPS $stock, build in $build"

rm -rf "$reports"
mkdir -p "$reports"
export "${sanitizer_env[@]}"

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# as in tools/setup.sh: relative paths in ccache's keys, so the unsanitized LAMMPS objects
# are those of build/ and the stock build
export CCACHE_BASEDIR="$here"
cmake -S . -B "$build" -DLAMMPS_SOURCE_DIR="$src/src" -DLAMMPS_BINARY_DIR="$stock" \
  -DWETGRAN_SANITIZE=ON -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}"
# the build runs the unit test binary once (gtest_discover_tests), under the environment above
nice -n 10 cmake --build "$build" -j "$jobs"
built=$(date +%s)
echo "sanitize: configured and built in $(( built - start )) s"

set +e
# shellcheck disable=SC2086
exclude=${WETGRAN_SANITIZE_EXCLUDE-tools.test_wetgran_campaign}
nice -n 10 ctest --test-dir "$build" --output-on-failure -j "$jobs" \
  ${exclude:+-E "$exclude"} ${WETGRAN_SANITIZE_CTEST_ARGS:-} 2>&1 |
  tee "$build/sanitize-ctest.log"
ctest_rc=${PIPESTATUS[0]}
set -e
finished=$(date +%s)

echo
echo "== sanitize summary"
grep -E "tests passed, [0-9]+ tests? failed out of" "$build/sanitize-ctest.log" ||
  echo "ctest printed no summary (exit status $ctest_rc)"
sed -n '/The following tests FAILED/,$p' "$build/sanitize-ctest.log"
mapfile -t found < <(find "$reports" -type f -size +0 | sort)
echo "sanitizer reports (non-empty files in $reports): ${#found[@]}"
for f in "${found[@]}"; do
  echo "-- $f"
  # the kind of error, the first WETGRAN frame and the unit test it happened in
  grep -m 1 -E "ERROR: |runtime error:" "$f" | sed 's/^/   /' || true
  grep -m 1 -E "src/PKG-WETGRAN/" "$f" | sed 's/^/   first WETGRAN frame:/' || true
  grep -m 1 -oE "[A-Za-z0-9]+_[A-Za-z0-9]+_Test::TestBody" "$f" | sed 's/^/   in test /' || true
done
echo "build $(( built - start )) s, tests $(( finished - built )) s"

if [ "$ctest_rc" != 0 ] || [ "${#found[@]}" != 0 ]; then
  echo "sanitize: NOT clean"
  exit 1
fi
echo "sanitize: clean"
