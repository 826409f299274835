#!/usr/bin/env python3
"""The plugin and the compiled-in build expose the same WETGRAN styles.

Collects the PairStyle/FixStyle/ComputeStyle lines of src/PKG-WETGRAN/*.h, then requires
that `plugin list` in the stock LAMMPS (plugin auto-loaded through LAMMPS_PLUGIN_PATH)
and `lmp -h` of the compiled-in build both list every one of them. The styles of
src/PKG-WETGRAN/OPENMP/*.h (pair wetgran/omp) are required exactly where that LAMMPS has
the OPENMP package (its `-h` lists the installed packages), and absent elsewhere.

    check_styles.py <package dir> <compiled-in lmp> <stock lmp> <plugin .so>
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "python"))
from wetgran.runner import lammps_help  # noqa: E402


def declared_styles(package):
    styles = set()
    for header in glob.glob(os.path.join(package, "*.h")):
        with open(header) as f:
            for kind, name in re.findall(r"^(Pair|Fix|Compute)Style\(([^,]+),", f.read(), re.M):
                styles.add((kind.lower(), name.strip()))
    return styles


def main():
    package, lmp, stock, plugin = sys.argv[1:5]
    common = declared_styles(package)
    if not common:
        print(f"no styles declared in {package}")
        return 1
    threaded = declared_styles(os.path.join(package, "OPENMP"))
    problems = []
    # the plugin holds the /omp styles where the stock LAMMPS has OPENMP (CMakeLists.txt)
    styles = common | threaded if "OPENMP" in lammps_help(stock)["packages"] else common

    env = dict(os.environ, LAMMPS_PLUGIN_PATH=os.path.dirname(os.path.abspath(plugin)))
    with tempfile.TemporaryDirectory() as work:
        with open(os.path.join(work, "in.list"), "w") as f:
            f.write("plugin list\n")
        listing = subprocess.run([stock, "-in", "in.list", "-log", "none"], cwd=work, env=env,
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                 check=True).stdout
    loaded = set(re.findall(r"^\s*\d+: (\w+) style plugin (\S+)", listing, re.M))
    for style in sorted(styles):
        if style not in loaded:
            problems.append(f"plugin: {style[0]} style {style[1]} not registered")
    for style in sorted(loaded - styles):
        problems.append(f"plugin: registers {style[0]} style {style[1]} that no header declares")

    compiled_in = lammps_help(lmp)
    styles = common | threaded if "OPENMP" in compiled_in["packages"] else common
    sections = compiled_in["styles"]
    for kind, name in sorted(styles):
        # lmp -h hides internal styles (upper-case names such as the history fix); the unit
        # tests, which link the compiled-in library, use that one
        if name.upper() == name:
            continue
        if name not in sections.get(kind, set()):
            problems.append(f"compiled in: {kind} style {name} missing from lmp -h")
    for kind, name in sorted(threaded - styles):
        if name in sections.get(kind, set()):
            problems.append(f"compiled in: {kind} style {name} in a LAMMPS without OPENMP")

    for p in problems:
        print(p)
    print(f"{len(styles)} styles checked: {', '.join(n for _, n in sorted(styles))}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
