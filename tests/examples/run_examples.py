#!/usr/bin/env python3
"""Example regression tests of WETGRAN.

Runs every input listed in <example>/regression.json with the LAMMPS that has WETGRAN
compiled in (1 and 2 MPI ranks as listed) and compares the named thermo columns of every
thermo line with the example's reference log, log.<version>.<name>.g++.<nprocs>, within
the stated relative/absolute tolerances. With --stock-lmp it also runs each input on one
rank with the stock LAMMPS and the plugin (auto-loaded through LAMMPS_PLUGIN_PATH) and
requires the same numbers as the compiled-in run: both ways in expose the same styles and
give the same results. With --omp N it also runs each input on one rank with `-sf omp -pk
omp N` (pair wetgran/omp and the other /omp styles) and requires the one-rank numbers
within the example's tolerances (threads change the order of the force sums, as ranks do),
unless regression.json says "omp": false (a chaotic example, which is then also compared
on one rank only).
--update rewrites the reference logs (after a reviewed change).

Standard library only.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

VERSION = "4Feb2025"


def thermo_blocks(text):
    """Thermo tables of a LAMMPS log: a list of (columns, rows)."""
    blocks = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        words = lines[i].split()
        if words and words[0] == "Step":
            columns, rows = words, []
            i += 1
            while i < len(lines):
                fields = lines[i].split()
                if len(fields) != len(columns):
                    break
                try:
                    rows.append([float(f) for f in fields])
                except ValueError:
                    break
                i += 1
            blocks.append((columns, rows))
        else:
            i += 1
    return blocks


def table(text, wanted, partial=False):
    """All thermo rows of the log as dicts of the wanted columns (plus Step). With partial,
    thermo blocks that lack a wanted column are left out (inputs that change thermo_style
    between phases); at least one row must remain."""
    out = []
    for columns, rows in thermo_blocks(text):
        missing = [c for c in wanted if c not in columns]
        if missing and partial:
            continue
        if missing:
            raise SystemExit(f"log lacks thermo columns {missing}")
        for row in rows:
            values = dict(zip(columns, row))
            out.append({c: values[c] for c in ["Step"] + list(wanted)})
    if not out:
        raise SystemExit(f"log has no thermo block with the columns {list(wanted)}")
    return out


def compare(reference, actual, tolerances, label):
    """List of mismatch descriptions (empty when all values agree)."""
    problems = []
    if len(reference) != len(actual):
        return [f"{label}: {len(actual)} thermo lines, reference has {len(reference)}"]
    for ref, act in zip(reference, actual):
        for column, tol in tolerances.items():
            a, b = ref[column], act[column]
            if abs(a - b) > tol["abs"] + tol["rel"] * abs(a):
                problems.append(f"{label}: step {int(act['Step'])} {column} = {b!r}, "
                                f"reference {a!r}")
    return problems


def run_lammps(cmd, workdir, env, log):
    result = subprocess.run(cmd + ["-log", log, "-nocite"], cwd=workdir, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        print(result.stdout[-4000:])
        raise SystemExit(f"LAMMPS failed ({result.returncode}): {' '.join(cmd)}")
    with open(os.path.join(workdir, log)) as f:
        return f.read()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("example", help="example folder holding regression.json")
    parser.add_argument("--lmp", required=True, help="LAMMPS with WETGRAN compiled in")
    parser.add_argument("--stock-lmp", default="", help="stock LAMMPS for the plugin check")
    parser.add_argument("--plugin", default="", help="wetgranplugin.so")
    parser.add_argument("--omp", type=int, default=0,
                        help="also run on one rank with -sf omp -pk omp OMP threads")
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("--workdir", required=True)
    parser.add_argument("--update", action="store_true", help="rewrite the reference logs")
    args = parser.parse_args()

    example = os.path.abspath(args.example)
    args.lmp = os.path.abspath(args.lmp)
    if args.stock_lmp:
        args.stock_lmp = os.path.abspath(args.stock_lmp)
    with open(os.path.join(example, "regression.json")) as f:
        spec = json.load(f)
    tolerances = spec["columns"]
    partial = spec.get("partial_blocks", False)
    os.makedirs(args.workdir, exist_ok=True)
    for name in os.listdir(example):
        if re.match(r"^(in\..*|.*\.lmp|.*\.data)$", name):
            shutil.copy(os.path.join(example, name), args.workdir)
    env = dict(os.environ)
    env.pop("LAMMPS_PLUGIN_PATH", None)
    if "potentials" in spec:
        env["LAMMPS_POTENTIALS"] = os.path.normpath(os.path.join(example, spec["potentials"]))

    problems, checked = [], 0
    for run in spec["runs"]:
        name = run.get("name", run["input"][3:])
        var_args = []
        for key, value in run.get("vars", {}).items():
            var_args += ["-var", key, str(value)]
        compiled = {}
        for nprocs in run["nprocs"]:
            log = f"log.{VERSION}.{name}.g++.{nprocs}"
            cmd = [args.lmp, "-in", run["input"]] + var_args
            if nprocs > 1:
                cmd = [args.mpirun, "-np", str(nprocs)] + cmd
            text = run_lammps(cmd, args.workdir, env, log)
            actual = table(text, tolerances, partial)
            compiled[nprocs] = actual
            reference_path = os.path.join(example, log)
            if args.update:
                shutil.copy(os.path.join(args.workdir, log), reference_path)
                print(f"updated {reference_path}")
                continue
            if not os.path.exists(reference_path):
                problems.append(f"{name}: no reference log {log}")
                continue
            with open(reference_path) as f:
                reference = table(f.read(), tolerances, partial)
            found = compare(reference, actual, tolerances, f"{name} np={nprocs}")
            problems += found
            checked += 1
            print(f"{'FAIL' if found else 'ok  '} {name} on {nprocs} rank(s): "
                  f"{len(actual)} thermo lines against {log}")

        if len(compiled) > 1 and not args.update:
            first = min(compiled)
            for nprocs in sorted(compiled)[1:]:
                found = compare(compiled[first], compiled[nprocs], tolerances,
                                f"{name} np={nprocs} vs np={first}")
                problems += found
                checked += 1
                print(f"{'FAIL' if found else 'ok  '} {name}: {nprocs} ranks == {first} rank")

        def against_one_rank(text, tol, label, claim):
            """The thermo of another run of the input against the compiled-in 1-rank run."""
            nonlocal problems, checked
            found = compare(compiled[min(compiled)], table(text, tolerances, partial), tol,
                            f"{name} {label}")
            problems += found
            checked += 1
            print(f"{'FAIL' if found else 'ok  '} {name}: {claim}")

        if args.omp and spec.get("omp", True) and not args.update:
            log = f"log.omp.{name}.{args.omp}"
            text = run_lammps([args.lmp, "-in", run["input"], "-sf", "omp", "-pk", "omp",
                               str(args.omp)] + var_args, args.workdir, env, log)
            if "pair wetgran/omp" not in text:
                problems.append(f"{name}: -sf omp did not run pair wetgran/omp")
            against_one_rank(text, tolerances, f"omp x{args.omp}",
                             f"{args.omp} threads == 1 thread")

        if args.stock_lmp and args.plugin and not args.update:
            plugin_env = dict(env)
            plugin_env["LAMMPS_PLUGIN_PATH"] = os.path.dirname(os.path.abspath(args.plugin))
            log = f"log.plugin.{name}.1"
            text = run_lammps([args.stock_lmp, "-in", run["input"]] + var_args, args.workdir,
                              plugin_env, log)
            if "Loaded 1 plugins" not in text and "Loading plugin" not in text:
                problems.append(f"{name}: the stock LAMMPS did not load the plugin")
            against_one_rank(text, {c: spec["plugin_check"] for c in tolerances}, "plugin",
                             "plugin in stock LAMMPS == compiled in")

    for p in problems[:40]:
        print(p)
    if problems:
        print(f"{len(problems)} mismatches")
        return 1
    if not args.update and checked == 0:
        print("nothing was checked")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
