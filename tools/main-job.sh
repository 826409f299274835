#!/usr/bin/env bash
# The main job: the capillary-bridge example (examples/bridge), both capillary laws, run
# with build/lmp. Logs go to build/main-job/; the force-gap table is printed.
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
echo "main job: logs in $out"
