#!/usr/bin/env bash
# The main job:
#   1. the capillary-bridge example (examples/bridge): force against gap of one bridge, both
#      capillary laws, a few seconds;
#   2. the reference sample F30V1Vm3 of the study (examples/study, tools/wetgran_study.py) at
#      demo size: 500 grains on 2 ranks, prepared, loaded isotropically from P* = 1e-3 to 1e4
#      and unloaded back (57 stages, about 2-4 minutes on 2 cores), with its table, the figures and
#      slice views of the contact network at P* = 1e-3, 1 and 1e4.
# Everything goes to build/main-job/. WETGRAN_DEMO_CELLS (5) sets the sample size (4 n^3
# grains), WETGRAN_DEMO_NP (1) the MPI ranks (at 500 grains one rank is faster than two:
# 14-17k against 11k steps/s here); WETGRAN_DEMO_CELLS=0 skips the study.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out="$here/build/main-job"
mkdir -p "$out"
cp "$here"/examples/bridge/in.* "$here"/examples/bridge/*.lmp "$out"/
cd "$out"
export LAMMPS_POTENTIALS="$here/potentials"
for law in maugis soulie; do
  "$here/build/lmp" -in "in.$law" -log "log.$law" -screen none
  echo "== $law: gap/D_r and F/F_0 on the way out (bridge flag)"
  awk '/^ *Step/ {block++} block == 2 && $1 ~ /^[0-9]+$/ && NR % 5 == 0 {
         printf "  h/D_r %8.4f   F/F0 %9.5f   bridge %d\n", $3, $5, $7 }' "log.$law"
done

cells=${WETGRAN_DEMO_CELLS:-5}
ranks=${WETGRAN_DEMO_NP:-1}
if [ "$cells" -gt 0 ]; then
  study="$out/F30V1Vm3"
  echo "== F30V1Vm3, $((4 * cells * cells * cells)) grains, $ranks rank(s): the isotropic cycle"
  /usr/bin/python3 "$here/tools/wetgran_study.py" F30V1Vm3 --cells "$cells" --np "$ranks" \
    --lmp "$here/build/lmp" --out "$study"
  # slice views at the first state, at P* = 1 on loading and at the largest P*
  stages=$(/usr/bin/python3 - "$study/states.csv" <<'PY'
import csv, math, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#"))]
loading = [r for r in rows if r["branch"] == "loading"]
pick = [loading[0], min(loading, key=lambda r: abs(math.log(float(r["P_star"])))), loading[-1]]
print(" ".join(r["state"] for r in pick))
PY
)
  for s in $stages; do
    n=$(printf "%03d" "$s")
    /usr/bin/python3 "$here/tools/wetgran_slices.py" dumps "$study/stages/$n.grains.dump" \
      "$study/stages/$n.pairs.dump" --state "$n" -o "$study/slices" > /dev/null
  done
  echo "F30V1Vm3: table $study/states.csv, figures $study/figures, slices $study/slices"
fi
echo "main job: logs in $out"
