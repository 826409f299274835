#!/bin/sh
# Where the time goes in one benchmark case.
#   bench/profile.sh [scene] [model] [steps] [lmp]
# e.g. bench/profile.sh packing wetgran_full 500
# Uses perf (sampled time per function, incl. libm) when it works, else valgrind
# callgrind (instructions per function). Outputs go to $TMPDIR (default /tmp).
scene=${1:-packing}; model=${2:-wetgran_full}; steps=${3:-500}
here=$(cd "$(dirname "$0")" && pwd)
lmp=${4:-$here/../build/lmp}
tmp=${TMPDIR:-/tmp}
cd "$here" || exit 1
args="-in in.$scene -var model $model -var steps $steps -log none -echo none"
if perf record -o "$tmp/wetgran-perf.data" -F 2000 true > /dev/null 2>&1; then
  perf record -o "$tmp/wetgran-perf.data" -F 2000 "$lmp" $args > "$tmp/wetgran-perf.log" 2>&1
  grep "Loop time of .* $steps steps" "$tmp/wetgran-perf.log"
  perf report -i "$tmp/wetgran-perf.data" --no-children --sort symbol --stdio 2>/dev/null |
    grep -v '^#' | grep '%' | head -20
  echo "annotate: perf annotate -i $tmp/wetgran-perf.data --stdio -s '<symbol>'"
else
  out="$tmp/wetgran-callgrind.out"
  valgrind --tool=callgrind --callgrind-out-file="$out" "$lmp" $args > /dev/null 2>&1
  callgrind_annotate "$out" 2>/dev/null | head -30
fi
