#!/usr/bin/env python3
"""Threads against ranks (Python 3 standard library only): pair wetgran/omp on T OpenMP
threads (-sf omp -pk omp T) against pair wetgran on 1 rank and on T MPI ranks, and against
gran/hertz/history(/omp) on the same layouts, for the scenes of run_bench.py (bench/in.<scene>)
at one or more sizes (FCC cells per edge of the packing: 10 = 4000 grains, 20 = 32000; the
aggregate at the same sizes: 10 or 20, i.e. in.aggregate's scale 1 or 2).

Every case runs once per round, the rounds interleaved (the case order rotated from round
to round), so that the machine's load falls on every case alike; the median atom-steps/s
per case and the same-run ratios

    wetgran/omp on T threads / wetgran on 1 rank      (target >= 1.8 for T = 2)
    wetgran/omp on T threads / wetgran on T ranks     (target >= 1.15)
    (wetgran/omp / gran_hertz_history/omp) / (wetgran / gran_hertz_history), both on T
                                                      (target >= 1: not further behind)

go to bench/results-threads.md and bench/results-threads.csv, the logs of the last round to
bench/logs-threads/.

    /usr/bin/python3 bench/threads.py [--lmp PATH] [--threads 2] [--cells 10,20]
        [--steps 2000] [--rounds 3] [--scenes packing,aggregate]
        [--models wetgran_full,wetgran_dry,gran_hertz_history]
"""

import argparse
import csv
import os
import statistics
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run_bench as rb  # noqa: E402
from run_bench import wl  # noqa: E402


def layouts(threads):
    """(name, MPI ranks, OpenMP threads per rank) of the comparison."""
    return [("1 rank", 1, 1), (f"{threads} ranks", threads, 1),
            (f"1 rank x {threads} threads", 1, threads)]


def run_case(lmp, scene, model, cells, steps, np, threads, logdir):
    # in.packing: FCC cells per edge; in.aggregate: its box edge, 10 cells = scale 1
    size = {"cells": cells} if scene == "packing" else {"scale": cells // 10}
    variables = {"model": model, "steps": steps, **size}
    cmd = wl.command(lmp, "in." + scene, variables, log="none", echo="none", nocite=False,
                     cwd=rb.HERE, np=np, mpi_args=wl.mpi_binding(np, threads),
                     args=wl.thread_args(threads))
    proc = wl.run(cmd, cwd=rb.HERE, env=rb.ENV, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"{scene}/{model} np {np} threads {threads}: "
                           f"{wl.error_tail(proc.output)[-400:]}")
    if threads > 1 and "/omp" not in proc.output:
        raise RuntimeError(f"{scene}/{model}: -sf omp ran no /omp style")
    if logdir:
        with open(os.path.join(logdir, f"{scene}_{cells}_{model}_{np}x{threads}.log"), "w") as f:
            f.write(proc.output)
    return rb.parse_log(proc.output)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lmp", default=os.path.join(os.path.dirname(HERE), "build", "lmp"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--cells", default="10,20")
    ap.add_argument("--steps", type=int, default=2000,
                    help="timed steps at 10 cells (scaled by (10/cells)^3 above)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--scenes", default="packing,aggregate")
    ap.add_argument("--models", default="wetgran_full,wetgran_dry,gran_hertz_history")
    ap.add_argument("--output", default=os.path.join(HERE, "results-threads.md"))
    args = ap.parse_args()
    cells = [int(c) for c in args.cells.split(",")]
    if "aggregate" in args.scenes.split(",") and any(c % 10 for c in cells):
        sys.exit(f"--cells {args.cells}: the aggregate comes in sizes 10, 20, ... (4000 x "
                 "(cells/10)^3 grains)")
    scenes, models = args.scenes.split(","), args.models.split(",")
    logdir = os.path.join(HERE, "logs-threads")
    os.makedirs(logdir, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="wetgran-threads-")
    lmp = rb.snapshot(os.path.abspath(args.lmp), tmp)
    if not wl.has_style(lmp, "pair", "wetgran/omp"):
        sys.exit(f"{args.lmp} has no pair wetgran/omp (a LAMMPS without the OPENMP package)")
    cases = [(s, m, c, lay) for c in cells for s in scenes for m in models
             for lay in layouts(args.threads)]
    rates = {case: [] for case in cases}
    info = {}
    start = time.time()
    for r in range(args.rounds):
        order = cases[r % len(cases):] + cases[:r % len(cases)]
        for case in order:
            scene, model, c, (name, np, threads) = case
            steps = max(100, round(args.steps * (10 / c) ** 3))
            out = run_case(lmp, scene, model, c, steps, np, threads,
                           logdir if r == args.rounds - 1 else None)
            rates[case].append(out["rate"])
            info[case] = out
            print(f"round {r + 1} {scene:9s} N {out['atoms']:6d} {model:20s} {name:22s} "
                  f"{out['rate']:.4g} atom-steps/s (pair {out['pair_pct']:.0f} %, CPU "
                  f"{out['cpu']:.0f} %)", flush=True)
    median = {case: statistics.median(v) for case, v in rates.items()}
    one, ranks, thr = layouts(args.threads)

    def ratio(a, b):
        return a / b if b else float("nan")

    lines = [f"# Threads against ranks ({args.threads} threads), "
             f"{time.strftime('%Y-%m-%d %H:%M')}", "",
             f"`/usr/bin/python3 bench/threads.py --threads {args.threads} --cells {args.cells} "
             f"--steps {args.steps} --rounds {args.rounds} --scenes {args.scenes} --models "
             f"{args.models}`", "",
             f"Machine: {rb.machine_info()}; load average at the end {rb.loadavg()}; "
             f"{args.rounds} interleaved rounds, {time.time() - start:.0f} s; LAMMPS "
             f"{rb.file_fingerprint(args.lmp)}, commit {rb.git_head()}.", "",
             "Median atom-steps/s (Pair share of the loop, last round):", "",
             "| scene | N | model | " + " | ".join(n for n, _, _ in layouts(args.threads))
             + f" | threads / 1 rank | threads / {args.threads} ranks |",
             "|---|--:|---|" + "--:|" * (len(layouts(args.threads)) + 2)]
    rows = []
    for c in cells:
        for s in scenes:
            for m in models:
                vals = [median[(s, m, c, lay)] for lay in layouts(args.threads)]
                n = info[(s, m, c, one)]["atoms"]
                cols = " | ".join(f"{v:.4g} ({info[(s, m, c, lay)]['pair_pct']:.0f} %)"
                                  for v, lay in zip(vals, layouts(args.threads)))
                lines.append(f"| {s} | {n} | {m} | {cols} | {ratio(vals[2], vals[0]):.2f} | "
                             f"{ratio(vals[2], vals[1]):.2f} |")
                rows.append({"scene": s, "N": n, "model": m, "threads": args.threads,
                             **{lay[0]: f"{v:.6g}" for v, lay in zip(vals, layouts(args.threads))},
                             "threads_over_1rank": f"{ratio(vals[2], vals[0]):.4f}",
                             "threads_over_ranks": f"{ratio(vals[2], vals[1]):.4f}"})
    lines += ["", "wetgran against gran_hertz_history on the same layout (same-run ratios):",
              "", "| scene | N | model | " + " | ".join(n for n, _, _ in layouts(args.threads))
              + " |", "|---|--:|---|" + "--:|" * len(layouts(args.threads))]
    if "gran_hertz_history" in models:
        for c in cells:
            for s in scenes:
                for m in models:
                    if m == "gran_hertz_history":
                        continue
                    cols = " | ".join(
                        f"{ratio(median[(s, m, c, lay)], median[(s, 'gran_hertz_history', c, lay)]):.2f}"
                        for lay in layouts(args.threads))
                    lines.append(f"| {s} | {info[(s, m, c, one)]['atoms']} | {m} | {cols} |")
    with open(args.output, "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.splitext(args.output)[0] + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
