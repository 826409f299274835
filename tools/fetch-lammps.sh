#!/usr/bin/env bash
# Fetch a pinned LAMMPS source tree from Debian's source package `lammps`, verify its
# checksum and unpack it into the cache. Prints the path of the unpacked tree on stdout.
#   4Feb2025: lammps 20250204+dfsg.1-2 (Debian 13 "trixie"), the default
#   4Jul2026: lammps 20260704+dfsg-2 (Debian unstable "sid"), for compatibility checks
#
#   tools/fetch-lammps.sh [4Feb2025|4Jul2026]
#
# A temporary deb-src entry is derived from the machine's existing apt sources (the first
# Debian archive URI found there), for the suite that carries the requested version; no
# archive host name is written into this repository.
set -euo pipefail

release=${1:-${WETGRAN_LAMMPS_RELEASE:-4Feb2025}}
case "$release" in
  4Feb2025)
    debver=20250204+dfsg.1-2
    suite=trixie
    orig=lammps_20250204+dfsg.1.orig.tar.xz
    sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
    ;;
  4Jul2026)
    debver=20260704+dfsg-2
    suite=sid
    orig=lammps_20260704+dfsg.orig.tar.gz
    sha256=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
    ;;
  *)
    echo "fetch-lammps: unknown LAMMPS release '$release' (known: 4Feb2025, 4Jul2026)" >&2
    exit 2
    ;;
esac

cache=${WETGRAN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/wetgran}
srcroot="$cache/src/lammps-$release"
if [ -f "$srcroot/.complete" ]; then
  cat "$srcroot/.path"
  exit 0
fi
mkdir -p "$cache/download"

# Derive the archive URI from the existing sources (deb822 or one-line format).
uri=$( (grep -hE '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null | awk '{print $2}';
        grep -hE '^deb ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
          sed -E 's/^deb (\[[^]]*\] )?//' | awk '{print $1}') |
      grep -E '/debian/?$' | head -n 1 || true)
if [ -z "$uri" ]; then
  echo "fetch-lammps: no Debian archive URI found in /etc/apt/sources.list*" >&2
  exit 1
fi

aptdir=$(mktemp -d)
trap 'rm -rf "$aptdir"' EXIT
mkdir -p "$aptdir/lists/partial" "$aptdir/sources.list.d"
echo "deb-src [trusted=yes] $uri $suite main" > "$aptdir/sources.list"
aptopts=(-o "Dir::Etc::SourceList=$aptdir/sources.list" -o "Dir::Etc::SourceParts=$aptdir/sources.list.d"
         -o "Dir::State::Lists=$aptdir/lists" -o "APT::Get::AllowUnauthenticated=true"
         -o "Acquire::AllowInsecureRepositories=true" -o "Debug::NoLocking=1")
echo "fetch-lammps: reading the $suite source index (temporary deb-src entry)" >&2
apt-get "${aptopts[@]}" update -qq >&2

cd "$cache/download"
if [ ! -f "$orig" ] || ! echo "$sha256  $orig" | sha256sum -c --status; then
  # Some mirrors refuse the .dsc while serving the tarballs; the orig tarball and its
  # pinned checksum are what matter, so a failure is judged by what arrived.
  apt-get "${aptopts[@]}" source --download-only -qq "lammps=$debver" >&2 ||
    echo "fetch-lammps: apt-get source lammps=$debver reported an error; checking what arrived" >&2
fi
if [ ! -f "$orig" ]; then
  echo "fetch-lammps: the source tarball of lammps=$debver did not arrive (suite $suite)" >&2
  exit 1
fi
actual=$(sha256sum "$orig" | awk '{print $1}')
if [ "$actual" != "$sha256" ]; then
  echo "fetch-lammps: checksum mismatch for $orig" >&2
  echo "  expected $sha256" >&2
  echo "  got      $actual" >&2
  exit 1
fi
echo "fetch-lammps: $orig sha256 $actual" >&2

rm -rf "$srcroot"
mkdir -p "$srcroot"
tar -xf "$orig" -C "$srcroot"
# the tarball holds either one top folder or the tree itself
top="$srcroot"
[ -f "$top/src/version.h" ] || top=$(find "$srcroot" -mindepth 1 -maxdepth 1 -type d | head -n 1)
if [ ! -f "$top/src/version.h" ]; then
  echo "fetch-lammps: $orig does not unpack to a LAMMPS tree" >&2
  exit 1
fi
echo "$top" > "$srcroot/.path"
echo "$release $debver $actual" > "$srcroot/.complete"
echo "$top"
