#!/usr/bin/env bash
# Install what a fresh Debian 12 machine lacks to build and test WETGRAN (run as root).
set -euo pipefail
# campaigns (doc/campaigns.md): Snakemake, and Slurm with munge for the one-node cluster of
# the Slurm route's test (without recommends: about 3 minutes here)
packages=(build-essential cmake ccache xz-utils openmpi-bin libopenmpi-dev libeigen3-dev
          libgtest-dev python3 python3-numpy python3-matplotlib python3-yaml snakemake
          slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
