#!/usr/bin/python3
"""tools/wetgran_ensemble.py and wetgran_study.py --seeds: the per-state aggregation (mean,
standard deviation, standard error over the members in equilibrium) and the paired
comparison of two ensembles, state by state and at equal measured mean stress (lines in
log sigma_m* whose difference is known), against values computed here with numpy from the
per-specimen tables; lambda, the steepest decade and the end of Regime I (absolute and
relative rules) of a member against fits done here with numpy and of curves whose answer is
known in closed form; bad ensembles. With WETGRAN_LMP (build/lmp): an ensemble of 3 short
32-grain specimens (2 at a time) whose ensemble.csv equals the aggregation of its members' tables, resumed
after a kill with the same table as an uninterrupted run; the Soulie law selected for a
polydisperse sample (the pair coefficients of its preparation and first stage, the
echoed pair_coeff lines); a stage with no background damping at all that reaches the four
criteria on the contact damping alone."""

import csv
import math
import os
import random
import re
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_runs import HAVE_LMP, TOOLS, kill_when, run_driver  # noqa: E402

from wetgran import ensemble as we  # noqa: E402
from wetgran import regimes  # noqa: E402
from wetgran import state as wetgran_state  # noqa: E402

COLUMNS = ["state", "branch", "P_star", "e", "z", "z_c", "z_d", "z_plus", "z_minus",
           "equilibrium", "steps", "wall_s", "yy_cap_kPa", "yy_distant_ratio", "yy_cap_ratio",
           "yy_tangential_ratio", "z_h0", "z_h005", "z_h01"]
PROGRAM = [(1, "loading", 0.001), (2, "loading", 0.01), (3, "loading", 0.1),
           (4, "loading", 1.0), (5, "unloading", 0.1), (6, "unloading", 0.001)]


def write_member(folder, seed, rows, e_prepared):
    d = os.path.join(folder, f"seed{seed}")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "states.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(d, "prepare.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["state", "e"])
        w.writerow([0, repr(e_prepared)])


def synthetic(folder, seeds, offset=0.0, rng=None, noneq=()):
    """Members with random states; (seed, state) in noneq are not in equilibrium."""
    rng = rng or random.Random(7)
    data = {}
    for seed in seeds:
        rows = []
        for state, branch, p in PROGRAM:
            zc = 3.8 + rng.uniform(-0.3, 0.3) + 0.2 * state
            zd = 1.0 + rng.uniform(-0.2, 0.2)
            zp = zc / 2 + rng.uniform(0, 0.2)
            rows.append({"state": state, "branch": branch, "P_star": p,
                         "e": 2.3 - 0.2 * math.log10(p / 0.001) + rng.gauss(0, 0.05) + offset,
                         "z": zc + zd, "z_c": zc, "z_d": zd, "z_plus": zp, "z_minus": zc - zp,
                         "equilibrium": 0 if (seed, state) in noneq else 1,
                         "steps": rng.randint(1000, 5000), "wall_s": rng.uniform(1, 3),
                         "yy_cap_kPa": -rng.uniform(0.1, 1), "yy_distant_ratio":
                         -rng.uniform(0, 0.2), "yy_cap_ratio": -rng.uniform(0.5, 3),
                         "yy_tangential_ratio": rng.uniform(-0.1, 0.1),
                         "z_h0": zc, "z_h005": zc + rng.uniform(0.5, 1),
                         "z_h01": zc + rng.uniform(1, 2)})
        write_member(folder, seed, rows, 2.4 + offset)
        data[seed] = rows
    return data


class Aggregate(unittest.TestCase):
    def test_mean_sd_se_per_state(self):
        with tempfile.TemporaryDirectory() as tmp:
            data = synthetic(tmp, [1, 2, 3, 5], noneq={(3, 2), (5, 2), (1, 4)})
            rows = we.aggregate(tmp, figures=True)
            self.assertEqual(len(rows), len(PROGRAM))
            table = list(csv.DictReader(open(os.path.join(tmp, "ensemble.csv"))))
            for k, (state, branch, p) in enumerate(PROGRAM):
                r = table[k]
                self.assertEqual((int(r["state"]), r["branch"], float(r["P_star"])),
                                 (state, branch, p))
                eq = [data[s][k] for s in data if data[s][k]["equilibrium"] == 1]
                self.assertEqual(int(r["n"]), 4)
                self.assertEqual(int(r["n_eq"]), len(eq))
                for q in ("e", "z_c", "z_d", "z_plus", "steps", "yy_cap_kPa",
                          "yy_distant_ratio", "yy_cap_ratio", "yy_tangential_ratio",
                          "z_h0", "z_h005", "z_h01"):
                    x = np.array([m[q] for m in eq], dtype=float)
                    self.assertAlmostEqual(float(r[f"{q}_mean"]), x.mean(), places=8)
                    self.assertAlmostEqual(float(r[f"{q}_sd"]), x.std(ddof=1), places=8)
                    self.assertAlmostEqual(float(r[f"{q}_se"]),
                                           x.std(ddof=1) / np.sqrt(len(x)), places=8)
                # a quantity the members' tables lack (z(h) at h/d = 0.025 here: tables
                # written before a column existed) has empty cells
                self.assertEqual((r["z_h0025_mean"], r["z_h0025_se"]), ("", ""))
            # state 2 has two members in equilibrium, state 4 three
            self.assertEqual([int(r["n_eq"]) for r in table], [4, 2, 4, 3, 4, 4])
            for name in ("ensemble-compression.png", "ensemble-coordination.png"):
                self.assertGreater(os.path.getsize(os.path.join(tmp, "figures", name)), 10000)
            # z(h): these members lack z_h0025, so no curve is whole and none is drawn
            self.assertEqual(we.zh_curves(we.stored_table(os.path.join(tmp, "ensemble.csv"))),
                             [])
            self.assertFalse(os.path.exists(os.path.join(tmp, "figures", "ensemble-zh.png")))

    def test_zh_against_h_at_whole_decades(self):
        # z(h) curves at the loading states of whole decades of P*, from every z_h column,
        # mean and se over the members in equilibrium, computed here
        with tempfile.TemporaryDirectory() as tmp:
            rng = random.Random(5)
            data = {}
            for seed in (1, 2, 3):
                rows = []
                for state, branch, p in PROGRAM + [(7, "loading", 0.00316)]:
                    zc = 4 + rng.uniform(0, 0.5)
                    row = {"state": state, "branch": branch, "P_star": p, "e": 2.0, "z_c": zc,
                           "equilibrium": 1}
                    row.update({f"z_h{label}": zc + 10 * h + rng.uniform(0, 0.2)
                                for label, h in wetgran_state.ZH})
                    rows.append(row)
                data[seed] = rows
                d = os.path.join(tmp, f"seed{seed}")
                os.makedirs(d)
                with open(os.path.join(d, "states.csv"), "w", newline="") as f:
                    w = csv.DictWriter(f, list(rows[0]))
                    w.writeheader()
                    w.writerows(rows)
            # the last row (P* = 0.00316, loading) is no whole decade: program order kept
            we.aggregate(tmp)
            curves = we.zh_curves(we.stored_table(os.path.join(tmp, "ensemble.csv")))
            self.assertEqual([c[0] for c in curves], [0.001, 0.01, 0.1, 1.0])
            for p, h, m, se in curves:
                k = next(i for i, (_, b, q) in enumerate(PROGRAM) if q == p and b == "loading")
                self.assertEqual(h, [x for _, x in wetgran_state.ZH])
                for (label, _), mean, err in zip(wetgran_state.ZH, m, se):
                    x = np.array([data[s][k][f"z_h{label}"] for s in (1, 2, 3)])
                    self.assertAlmostEqual(mean, x.mean(), places=9)
                    self.assertAlmostEqual(err, x.std(ddof=1) / math.sqrt(3), places=9)
            self.assertGreater(os.path.getsize(os.path.join(tmp, "figures", "ensemble-zh.png")),
                               10000)

    def test_member_lambda_and_regime_i(self):
        with tempfile.TemporaryDirectory() as tmp:
            data = synthetic(tmp, [1, 2, 3])
            we.aggregate(tmp, fit=(0.004, 2.0), figures=False)
            members = list(csv.DictReader(open(os.path.join(tmp, "members.csv"))))
            for m in members:
                rows = data[int(m["seed"])]
                use = [r for r in rows if r["branch"] == "loading" and 0.004 <= r["P_star"] <= 2]
                slope = np.polyfit(np.log([r["P_star"] for r in use]), [r["e"] for r in use], 1)[0]
                self.assertAlmostEqual(float(m["lambda"]), -slope, places=8)
                e0 = rows[0]["e"]
                end = None
                for r in rows[:4]:
                    if r["e"] < e0 - regimes.REGIME_I_DROP:
                        break
                    end = r["P_star"]
                self.assertEqual(float(m["P_star_regime_I_end"]), end)
                # the end of the collapse: slopes between the loading states 1-4 here
                load = rows[:4]
                slopes = [-(b["e"] - a["e"]) / math.log(b["P_star"] / a["P_star"])
                          for a, b in zip(load, load[1:])]
                k = int(np.argmax(slopes))
                below = [j for j in range(k, 3) if slopes[j] < 0.25 * -slope]
                expect = load[below[0]]["P_star"] if below else None
                got = m["P_star_regime_III_start"]
                self.assertEqual(float(got) if got else None, expect)
                self.assertEqual(int(m["steps"]), sum(r["steps"] for r in rows))
            summary = open(os.path.join(tmp, "summary.md")).read()
            lam = np.array([float(m["lambda"]) for m in members])
            self.assertIn(f"{lam.mean():.4f} ± {lam.std(ddof=1) / np.sqrt(3):.4f}", summary)

    def test_regime_boundaries_of_a_known_curve(self):
        # e = 2.30, 2.29, 1.60, 0.95, 0.90, 0.89 at P* = 1e-3 ... 100: Regime I ends at 0.01
        # (1.60 < 2.30 - 0.02); lambda over [0.04, 2] = (1.60 - 0.95)/ln 10 = 0.2823; the
        # local slopes 0.0043, 0.2997, 0.2823, 0.0217, 0.0043: after the largest, the first
        # one below lambda/4 = 0.0706 starts at P* = 1
        rows = [{"state": k + 1, "branch": "loading", "P_star": p, "e": e}
                for k, (p, e) in enumerate(zip([1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0],
                                               [2.30, 2.29, 1.60, 0.95, 0.90, 0.89]))]
        self.assertEqual(regimes.regime_i_end(rows), 0.01)
        lam = regimes.collapse_slope(rows, 0.04, 2.0)
        self.assertAlmostEqual(lam, 0.65 / math.log(10), places=12)
        self.assertEqual(regimes.regime_iii_start(rows, lam), 1.0)
        self.assertIsNone(regimes.regime_iii_start(rows[:3], lam))

    def test_steepest_decade_of_a_known_curve(self):
        # on the grid P* = 10^(k/4) from 1e-3 to 100, e piecewise linear in ln P*: slope 0.05
        # below P* = 0.1, 0.4 from 0.1 to 1, 0.1 above: the one decade whose 5 states lie on
        # the line of slope 0.4 is the steepest (every other window mixes in a gentler part)
        def e_of(p):
            x = math.log(p)
            return (2.3 - 0.05 * (min(x, math.log(0.1)) - math.log(1e-3))
                    - 0.4 * (min(max(x, math.log(0.1)), 0.0) - math.log(0.1))
                    - 0.1 * max(x, 0.0))
        grid = [float(f"{10 ** (k / 4):.10g}") for k in range(-12, 9)]
        rows = [{"branch": "loading", "P_star": p, "e": e_of(p)} for p in grid]
        # the unloading branch and a reload (loading states below the largest P*) take no
        # part: a window does not run across the drop of P* back to the reload
        rows += [{"branch": "unloading", "P_star": p, "e": 0.5} for p in grid[-2::-1]]
        rows += [{"branch": "loading", "P_star": p, "e": 0.5 - p} for p in grid[:5]]
        lam, lo, hi = regimes.lambda_steepest_decade(rows)
        self.assertAlmostEqual(lam, 0.4, places=12)
        self.assertEqual((lo, hi), (0.1, 1.0))
        # the thesis' interval 0.04 <= P* <= 2 mixes in the gentler parts
        self.assertLess(regimes.collapse_slope(rows[:len(grid)], *regimes.LAMBDA_RANGE), 0.4)
        # less than a decade of loading states: no window
        self.assertIsNone(regimes.lambda_steepest_decade(rows[:4]))

    def test_steepest_decade_of_a_curved_collapse(self):
        # e falls along a logistic curve in ln P*: every window of 5 consecutive grid states
        # fitted here with numpy, the largest slope and its window expected
        grid = [float(f"{10 ** (k / 4):.10g}") for k in range(-12, 9)]
        e = [2.3 - 1.4 / (1 + math.exp(-(math.log(p) - math.log(0.3)) / 0.9)) for p in grid]
        rows = [{"branch": "loading", "P_star": p, "e": y} for p, y in zip(grid, e)]
        slopes = [-np.polyfit(np.log(grid[k:k + 5]), e[k:k + 5], 1)[0]
                  for k in range(len(grid) - 4)]
        k = int(np.argmax(slopes))
        lam, lo, hi = regimes.lambda_steepest_decade(rows)
        self.assertAlmostEqual(lam, slopes[k], places=10)
        self.assertEqual((lo, hi), (grid[k], grid[k + 4]))
        # a curved collapse: steeper than the fit over the thesis' interval
        self.assertGreater(lam, regimes.collapse_slope(rows, *regimes.LAMBDA_RANGE))

    def test_relative_end_of_regime_i(self):
        # e = 2.30, 2.27, 2.22, 1.60, 0.95, 0.90 on loading at P* = 1e-3 ... 100, then an
        # unloading state at e = 1.90: the total collapse is 2.30 - 0.90 = 1.40 (to the
        # largest loading P*, not to the last state), 5 % of it 0.07: e first falls below
        # 2.23 at P* = 0.1, so Regime I ends at 0.01; with 10 % (0.14, below 2.16) at 0.1;
        # the absolute rule (below 2.28) ends it at 1e-3
        rows = [{"branch": "loading", "P_star": p, "e": e}
                for p, e in zip([1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0],
                                [2.30, 2.27, 2.22, 1.60, 0.95, 0.90])]
        rows.append({"branch": "unloading", "P_star": 10.0, "e": 1.90})
        self.assertEqual(regimes.REGIME_I_RELATIVE_DROP, 0.05)
        self.assertEqual(regimes.regime_i_end_relative(rows), 0.01)
        self.assertEqual(regimes.regime_i_end_relative(rows, fraction=0.1), 0.1)
        self.assertEqual(regimes.regime_i_end(rows), 1e-3)
        # no collapse (e does not fall to the largest loading P*), no loading state: None
        flat = [dict(r, e=2.3) for r in rows]
        self.assertIsNone(regimes.regime_i_end_relative(flat))
        self.assertIsNone(regimes.regime_i_end_relative(rows[-1:]))

    def test_member_steepest_decade_and_relative_regime_i(self):
        # members loaded on the grid 1e-3 ... 10 (4 states a decade) along logistic curves
        # of different centres, then unloaded; members.csv against numpy fits done here
        grid = [float(f"{10 ** (k / 4):.10g}") for k in range(-12, 5)]
        rng = random.Random(11)
        expect = {}
        with tempfile.TemporaryDirectory() as tmp:
            for seed, centre in ((1, 0.1), (2, 0.3), (3, 0.3), (4, 1.0)):
                e = [2.3 - 1.4 / (1 + math.exp(-(math.log(p / centre)) / 0.9))
                     + rng.gauss(0, 0.005) for p in grid]
                rows = [{"state": k + 1, "branch": "loading", "P_star": p, "e": y,
                         "equilibrium": 1, "steps": 1000}
                        for k, (p, y) in enumerate(zip(grid, e))]
                rows += [{"state": len(grid) + k + 1, "branch": "unloading", "P_star": p,
                          "e": e[-1] + 0.01 * k, "equilibrium": 1, "steps": 1000}
                         for k, p in enumerate(grid[-2::-4])]
                write_member(tmp, seed, rows, 2.31)
                slopes = [-np.polyfit(np.log(grid[k:k + 5]), e[k:k + 5], 1)[0]
                          for k in range(len(grid) - 4)]
                k = int(np.argmax(slopes))
                use = [(p, y) for p, y in zip(grid, e) if 0.04 <= p <= 2]
                lam = -np.polyfit(np.log([p for p, _ in use]), [y for _, y in use], 1)[0]
                threshold = e[0] - regimes.REGIME_I_RELATIVE_DROP * (e[0] - e[-1])
                below = int(np.argmax(np.array(e) < threshold))
                expect[seed] = (slopes[k], grid[k], grid[k + 4], lam, grid[below - 1])
            we.aggregate(tmp, figures=False)
            with open(os.path.join(tmp, "members.csv"), newline="") as f:
                members = list(csv.DictReader(f))
            with open(os.path.join(tmp, "summary.md")) as f:
                summary = f.read()
        self.assertEqual([int(m["seed"]) for m in members], [1, 2, 3, 4])
        for m in members:
            steepest, lo, hi, lam, end = expect[int(m["seed"])]
            self.assertAlmostEqual(float(m["lambda_steepest"]), steepest, places=10)
            self.assertEqual((float(m["P_star_steepest_lo"]), float(m["P_star_steepest_hi"])),
                             (lo, hi))
            self.assertAlmostEqual(float(m["lambda"]), lam, places=10)
            self.assertEqual(float(m["P_star_regime_I_end_relative"]), end)
        excess = np.array([expect[s][0] - expect[s][3] for s in sorted(expect)])
        self.assertTrue((excess > 0).all())
        self.assertIn("- lambda over the steepest decade - lambda: "
                      f"{excess.mean():.4f} ± {excess.std(ddof=1) / 2:.4f} (4 specimens)",
                      summary)
        # centres 0.1, 0.3, 0.3, 1: three windows, the middle one twice
        self.assertEqual(len({expect[s][1] for s in expect}), 3)
        steepest = np.array([expect[s][0] for s in sorted(expect)])
        self.assertIn("- lambda over the steepest decade of the loading (windows: "
                      f"{expect[1][1]:.4g} <= P* <= {expect[1][2]:.4g} in 1, "
                      f"{expect[2][1]:.4g} <= P* <= {expect[2][2]:.4g} in 2, "
                      f"{expect[4][1]:.4g} <= P* <= {expect[4][2]:.4g} in 1): "
                      f"{steepest.mean():.4f} ± {steepest.std(ddof=1) / 2:.4f} (4 specimens)",
                      summary)
        relative = np.array([expect[s][4] for s in sorted(expect)])
        self.assertIn("- end of Regime I (P*, e within 5 % of the total collapse below the "
                      f"first state): {relative.mean():.4f} ± {relative.std(ddof=1) / 2:.4f}",
                      summary)

    def test_unfinished_member(self):
        # a member that is still running contributes the states it has
        with tempfile.TemporaryDirectory() as tmp:
            data = synthetic(tmp, [1, 2, 3])
            write_member(tmp, 4, data[1][:2], 2.4)
            table = we.aggregate(tmp, figures=False)
            self.assertEqual([r["n"] for r in table], [4, 4, 3, 3, 3, 3])

    def test_bad_ensembles(self):
        with tempfile.TemporaryDirectory() as tmp:
            with self.assertRaisesRegex(we.EnsembleError, "no member"):
                we.aggregate(tmp, figures=False)
            data = synthetic(tmp, [1, 2])
            rows = [dict(r) for r in data[2]]
            rows[3]["P_star"] = 3.0
            write_member(tmp, 2, rows, 2.4)
            with self.assertRaisesRegex(we.EnsembleError, "not the same program"):
                we.aggregate(tmp, figures=False)
        with self.assertRaisesRegex(we.EnsembleError, "no such ensemble folder"):
            we.members("/nonexistent/ensemble")


class Compare(unittest.TestCase):
    def test_paired_difference(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
            da = synthetic(a, [1, 2, 3, 4], rng=random.Random(1))
            db = synthetic(b, [2, 3, 4, 5], offset=0.05, rng=random.Random(2),
                           noneq={(3, 1)})
            rows, summary = we.compare(a, b, label_a="A", label_b="B")
            table = list(csv.DictReader(open(os.path.join(b, "compare.csv"))))
            self.assertEqual(len(table), len(PROGRAM))
            for k, r in enumerate(table):
                seeds = [s for s in (2, 3, 4) if not (s == 3 and k == 0)]
                self.assertEqual(int(r["n_pairs"]), len(seeds))
                for q in ("e", "z_c", "z_d"):
                    d = np.array([db[s][k][q] - da[s][k][q] for s in seeds])
                    self.assertAlmostEqual(float(r[f"d_{q}_mean"]), d.mean(), places=8)
                    self.assertAlmostEqual(float(r[f"d_{q}_se"]),
                                           d.std(ddof=1) / np.sqrt(len(d)), places=8)
            # the ranges: states 1-2 Regime I, 3-4 collapse, 5-6 rest
            self.assertEqual({k: v["states"] for k, v in summary.items()},
                             {"I": 2, "collapse": 2, "rest": 2})
            self.assertGreater(os.path.getsize(os.path.join(b, "compare-e.png")), 10000)
            md = open(os.path.join(b, "compare.md")).read()
            self.assertIn("B against A", md)
            steps_a = sum(r["steps"] for s in (2, 3, 4) for r in da[s])
            steps_b = sum(r["steps"] for s in (2, 3, 4) for r in db[s])
            self.assertIn(f"{steps_b / steps_a:.3f}", md)

    def test_against_a_stored_table(self):
        # A is the ensemble.csv of an earlier aggregation (its members gone), B a folder: the
        # difference of the means per state, standard error sqrt(se_A^2 + se_B^2), each side
        # over its own members in equilibrium (computed here from the synthetic states)
        with tempfile.TemporaryDirectory() as tmp:
            a, b, out = (os.path.join(tmp, x) for x in ("a", "b", "out"))
            da = synthetic(a, [1, 2, 3, 4, 5], rng=random.Random(3), noneq={(2, 4)})
            db = synthetic(b, [1, 2, 3], offset=-0.03, rng=random.Random(4))
            we.aggregate(a, figures=False)
            stored = os.path.join(tmp, "stored-ensemble.csv")
            os.rename(os.path.join(a, "ensemble.csv"), stored)
            rows, summary = we.compare(stored, b, out=out, label_a="stored", label_b="new")
            table = list(csv.DictReader(open(os.path.join(out, "compare.csv"))))
            self.assertEqual(len(table), len(PROGRAM))
            for k, r in enumerate(table):
                sa = [s for s in da if (s, k + 1) != (2, 4)]
                self.assertEqual((int(r["n_a"]), int(r["n_b"])), (len(sa), 3))
                for q in ("e", "z_c", "z_d", "steps"):
                    xa = np.array([da[s][k][q] for s in sa], dtype=float)
                    xb = np.array([db[s][k][q] for s in db], dtype=float)
                    se = math.sqrt(xa.var(ddof=1) / len(xa) + xb.var(ddof=1) / len(xb))
                    self.assertAlmostEqual(float(r[f"d_{q}_mean"]), xb.mean() - xa.mean(),
                                           places=8)
                    self.assertAlmostEqual(float(r[f"d_{q}_se"]), se, places=8)
            md = open(os.path.join(out, "compare.md")).read()
            self.assertIn("Not paired", md)
            steps_a = sum(np.mean([da[s][k]["steps"] for s in da if (s, k + 1) != (2, 4)])
                          for k in range(len(PROGRAM)))
            steps_b = sum(np.mean([db[s][k]["steps"] for s in db]) for k in range(len(PROGRAM)))
            self.assertIn(f"{steps_b / steps_a:.3f}", md)
            self.assertGreater(os.path.getsize(os.path.join(out, "compare-e.png")), 10000)
            # the command line, B's folder by default; a file that is no ensemble table
            cli = subprocess.run([sys.executable, os.path.join(TOOLS, "wetgran_ensemble.py"),
                                  "compare", stored, b], capture_output=True, text=True)
            self.assertEqual(cli.returncode, 0, cli.stderr)
            self.assertTrue(os.path.exists(os.path.join(b, "compare.csv")))
            bad = os.path.join(tmp, "states.csv")
            with open(bad, "w") as f:
                f.write("state,branch,P_star,e\n1,loading,0.001,2.3\n")
            with self.assertRaisesRegex(we.EnsembleError, "not an ensemble table"):
                we.compare(bad, b, out=out)
            with self.assertRaisesRegex(we.EnsembleError, "no such ensemble folder or"):
                we.compare(os.path.join(tmp, "missing.csv"), b, out=out)

    def test_at_equal_mean_stress(self):
        # e and z_c linear in log10 sigma_m* on each branch (so that the interpolation is
        # exact), B's mean stress 0.7 of A's at the same state (the oedometric program's
        # sigma_m* < sigma_1*): B - A at A's prescribed P* is the offset of the lines plus
        # the specimens' own offsets, computed here; A's largest P* is beyond B's reach
        with tempfile.TemporaryDirectory() as tmp:
            rng = random.Random(11)
            offsets = {}
            for name, ratio, shift in (("a", 1.0, 0.0), ("b", 0.7, -0.05)):
                for seed in (1, 2, 3):
                    de, dz = rng.gauss(0, 0.02), rng.gauss(0, 0.05)
                    offsets[name, seed] = (de, dz)
                    rows = []
                    for state, branch, p in PROGRAM:
                        x = ratio * p
                        slope = 0.2 if branch == "loading" else 0.01
                        rows.append({"state": state, "branch": branch, "P_star": p,
                                     "sigma_m_star": x, "e": 2.3 - slope * math.log10(x)
                                     + shift + de, "z_c": 4 + 0.3 * math.log10(x) + dz,
                                     "z_d": 1.0, "equilibrium": 1, "steps": 1000})
                    d = os.path.join(tmp, name, f"seed{seed}")
                    os.makedirs(d)
                    with open(os.path.join(d, "states.csv"), "w", newline="") as f:
                        w = csv.DictWriter(f, list(rows[0]))
                        w.writeheader()
                        w.writerows(rows)
            a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
            rows = we.compare_at(a, b, "sigma_m_star", label_a="iso", label_b="oedo")
            # loading: A's P* 0.001 (B reaches 0.0007 only from below) to 0.1 (B's top is
            # 0.7); A's P* = 1 is beyond B's loading branch; unloading: 0.001 only (B's
            # unloading spans 0.0007 - 0.07)
            got = {(r["branch"], r["sigma_m_star"]): r for r in rows}
            self.assertEqual(sorted(got), sorted([("loading", 0.001), ("loading", 0.01),
                                                  ("loading", 0.1), ("unloading", 0.001)]))
            for r in rows:
                de = np.array([offsets["b", s][0] - offsets["a", s][0] for s in (1, 2, 3)])
                dz = np.array([offsets["b", s][1] - offsets["a", s][1] for s in (1, 2, 3)])
                # B's line at A's x: the same x, so only the shift and the offsets remain
                self.assertAlmostEqual(r["d_e_mean"], -0.05 + de.mean(), places=10)
                self.assertAlmostEqual(r["d_e_se"], de.std(ddof=1) / math.sqrt(3), places=10)
                self.assertAlmostEqual(r["d_z_c_mean"], dz.mean(), places=10)
                self.assertEqual(r["n_pairs_e"], 3)
            md = open(os.path.join(b, "compare-at-sigma_m_star.md")).read()
            self.assertIn("0.0007 - 0.7", md)      # B's loading span
            self.assertGreater(os.path.getsize(os.path.join(b, "compare-at-sigma_m_star.png")),
                               10000)
            # not paired, from stored tables: the mean lines' difference, se from both
            for name in ("a", "b"):
                we.aggregate(os.path.join(tmp, name), figures=False)
            ta, tb = (os.path.join(tmp, n, "ensemble.csv") for n in ("a", "b"))
            rows = we.compare_at(ta, tb, "sigma_m_star", out=os.path.join(tmp, "u"))
            for r in rows:
                ea = np.array([offsets["a", s][0] for s in (1, 2, 3)])
                eb = np.array([offsets["b", s][0] for s in (1, 2, 3)])
                self.assertAlmostEqual(r["d_e_mean"], -0.05 + eb.mean() - ea.mean(), places=10)
                self.assertAlmostEqual(r["d_e_se"], math.sqrt(
                    (ea.var(ddof=1) + eb.var(ddof=1)) / 3), places=10)
            with self.assertRaisesRegex(we.EnsembleError, "--at P_star: not one of"):
                we.compare_at_stress({}, {}, "P_star")

    def test_no_common_seed(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
            synthetic(a, [1, 2])
            synthetic(b, [3, 4])
            with self.assertRaisesRegex(we.EnsembleError, "no common seeds"):
                we.compare(a, b)
            cli = subprocess.run([sys.executable, os.path.join(TOOLS, "wetgran_ensemble.py"),
                                  "compare", a, b], capture_output=True, text=True)
            self.assertEqual(cli.returncode, 2)
            self.assertIn("no common seeds", cli.stderr)


class Seeds(unittest.TestCase):
    def test_seed_lists(self):
        from wetgran import study as ws  # noqa: E402
        self.assertEqual(ws.parse_seeds("1-4"), [1, 2, 3, 4])
        self.assertEqual(ws.parse_seeds("1,3,5-6"), [1, 3, 5, 6])
        for bad in ("0-3", "3-1", "1,1", "a", ""):
            with self.assertRaises(ws.StudyError):
                ws.parse_seeds(bad)


# 32 grains, P* = 1, 1.78 and back to 1 (3 stages)
SHORT = ["--cells", "2", "--pmin", "1", "--pmax", "1.7782794100389228", "--no-figures",
         "--dumps", "none"]


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class EnsembleRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.base = os.path.join(cls.tmp.name, "whole")
        cls.done = run_driver(["F30V1Vm3", "--seeds", "1-3", "--jobs", "2", "--out", cls.base]
                              + SHORT)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def comparable(self, folder):
        rows = list(csv.DictReader(open(os.path.join(folder, "ensemble.csv"))))
        return [{k: v for k, v in r.items() if not k.startswith("wall_s")} for r in rows]

    def test_ensemble_table(self):
        self.assertEqual(self.done.returncode, 0, self.done.stdout + self.done.stderr)
        self.assertIn("[seed 3] stage   3/3", self.done.stdout)
        self.assertIn("3/3 specimens complete", self.done.stdout)
        table = list(csv.DictReader(open(os.path.join(self.base, "ensemble.csv"))))
        members = {s: list(csv.DictReader(open(os.path.join(self.base, f"seed{s}",
                                                            "states.csv")))) for s in (1, 2, 3)}
        self.assertEqual(len(table), 3)
        # the specimens differ (other seeds), and the table is their aggregate
        self.assertNotEqual(members[1][0]["e"], members[2][0]["e"])
        for k, r in enumerate(table):
            eq = [m[k] for m in members.values() if m[k]["equilibrium"] == "1"]
            self.assertEqual(int(r["n_eq"]), len(eq))
            e = np.array([float(m["e"]) for m in eq])
            self.assertAlmostEqual(float(r["e_mean"]), e.mean(), places=8)
            if len(e) > 1:
                self.assertAlmostEqual(float(r["e_se"]), e.std(ddof=1) / np.sqrt(len(e)),
                                       places=8)

    def test_resume_after_kill(self):
        self.assertEqual(self.done.returncode, 0)
        out = os.path.join(self.tmp.name, "killed")
        marker = os.path.join(out, "seed1", "stages", "001.row.csv")
        kill_when(["F30V1Vm3", "--seeds", "1-3", "--jobs", "2", "--out", out] + SHORT,
                  marker, 300)
        self.assertTrue(os.path.exists(marker))
        self.assertFalse(os.path.exists(os.path.join(out, "seed3", "states.csv")) and
                         os.path.exists(os.path.join(out, "seed3", "stages", "003.row.csv")))
        again = run_driver(["F30V1Vm3", "--seeds", "1-3", "--jobs", "2", "--out", out] + SHORT)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn("[seed 1] resuming", again.stdout)
        self.assertEqual(self.comparable(out), self.comparable(self.base))
        # other settings on the same ensemble folder are refused
        other = run_driver(["F30V1Vm3", "--seeds", "1-3", "--out", out, "--mfac", "0.5"]
                           + SHORT)
        self.assertEqual(other.returncode, 2)
        self.assertIn("other settings", other.stderr)
        self.assertIn("mfac", other.stderr)


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def thermo_column(log, column):
    """[(step, value)] of a thermo column in every thermo block of a LAMMPS log"""
    out, index = [], None
    with open(log) as f:
        lines = f.readlines()
    for line in lines:
        words = line.split()
        if words[:1] == ["Step"]:
            index = words.index(column) if column in words else None
            continue
        if index is None:
            continue
        try:
            out.append((int(words[0]), float(words[index])))
        except (ValueError, IndexError):
            index = None
    return out


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class Protocol(unittest.TestCase):
    def loaded(self, tmp, name, options):
        """a 32-grain specimen prepared with the default, then loaded (--specimen) with
        options; the folder of the loading"""
        first, out = os.path.join(tmp, "thesis"), os.path.join(tmp, name)
        done = run_driver(["F30V1Vm3", "--out", first, "--stop-after", "1"] + SHORT)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        done = run_driver(["F30V1Vm3", "--out", out, "--specimen", first] + options + SHORT)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        return out

    def coefficients(self, out):
        """The pair_coeff lines LAMMPS executed in the preparation and in stage 1 (after
        variable substitution, as echoed in their logs)."""
        lines = []
        for log in ("000.log", "001.log"):
            with open(os.path.join(out, "stages", log)) as f:
                lines += [l for l in f if l.startswith("pair_coeff") and "capillary" in l
                          and "$" not in l]
        return lines

    def test_soulie_for_polydisperse_samples(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "po")
            done = run_driver(["PoV1Vm3", "--out", out, "--stop-after", "2"] + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            lines = self.coefficients(out)
            self.assertGreater(len(lines), 1)
            for line in lines:
                self.assertIn("capillary soulie", line)
                self.assertIn("scaled", line)
            # a monodisperse sample keeps Maugis
            out = os.path.join(tmp, "mono")
            done = run_driver(["F30V1Vm3", "--out", out, "--stop-after", "2"] + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            for line in self.coefficients(out):
                self.assertIn("capillary maugis", line)
            # and --var law=maugis overrides the choice for a polydisperse sample
            out = os.path.join(tmp, "po-maugis")
            done = run_driver(["PoV1Vm3", "--out", out, "--stop-after", "1", "--var",
                               "law=maugis"] + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            with open(os.path.join(out, "stages", "000.log")) as f:
                self.assertIn("capillary maugis", f.read())

    def test_undamped_stage_reaches_the_criteria(self):
        # a specimen of the thesis' protocol, loaded by a stage with no background damping
        # at all (--tvisc 0): the stage reaches the four criteria (total kinetic energy
        # per grain) on the contact damping alone; the cell mass is the grain mass
        with tempfile.TemporaryDirectory() as tmp:
            out = self.loaded(tmp, "undamped", ["--tvisc", "0", "--stop-after", "2"])
            rows = list(csv.DictReader(open(os.path.join(out, "states.csv"))))
            prep = list(csv.DictReader(open(os.path.join(out, "prepare.csv"))))
            for r in prep + rows:
                self.assertEqual(r["equilibrium"], "1")
                for q in ("eq_force", "eq_moment", "eq_kinetic"):
                    self.assertLess(float(r[q]), 1.0)
                self.assertEqual(r["E_factor"], "1")
            self.assertLess(float(rows[0]["eq_stress"]), 1.0)
            stage = open(os.path.join(out, "stages", "001.log")).read()
            self.assertIn("energy total", stage)
            self.assertIsNone(re.search(r"^\s*fix\s+\S+\s+all\s+viscous", stage, re.M))
            # the cell mass is the total grain mass rho Phi V of the prepared specimen
            mass = float(re.search(r"wetgran/cell iso v_ptarget mass ([0-9][0-9.eE+-]*)", stage).group(1))
            grains = 2460 * float(prep[0]["Phi"]) * float(prep[0]["vol"])
            self.assertAlmostEqual(mass / grains, 1.0, places=5)

    def test_stress_ramp(self):
        # --pramp: from the first step of a stage the cell's target stress is P_unit p_prev
        # (p / p_prev)^(min(1, (step - s0) / pramp)) (p_prev the previous stage's P*), read
        # from the thermo column v_ptarget of the stage log; equilibrium is not accepted
        # before the ramp's end; stage 1 (no previous stage) has no ramp
        ramp = 3000
        with tempfile.TemporaryDirectory() as tmp:
            out = self.loaded(tmp, "ramp", ["--pramp", str(ramp), "--var", "thermo=500",
                                            "--stop-after", "3"])
            punit = float(read_rows(os.path.join(out, "scales.csv"))[0]["P_unit"])
            rows = read_rows(os.path.join(out, "states.csv"))
            p1, p2 = (float(r["P_star"]) for r in rows[:2])
            self.assertEqual(p1, 1.0)
            for n, p_prev, p in ((1, p1, p1), (2, p1, p2)):
                table = thermo_column(os.path.join(out, "stages", f"{n:03d}.log"),
                                      "v_ptarget")
                s0 = table[0][0]
                self.assertGreater(len([1 for step, _ in table if step <= s0 + ramp]), 5)
                for step, value in table:
                    f = min(1.0, (step - s0) / ramp)
                    self.assertAlmostEqual(value / (punit * p_prev * (p / p_prev) ** f), 1.0,
                                           places=5, msg=f"stage {n} step {step}")
            self.assertGreaterEqual(int(rows[1]["steps"]), ramp)
            for r in rows:
                self.assertEqual(r["equilibrium"], "1")
                self.assertAlmostEqual(float(r["P_kPa"]) * 1e3 / (punit * float(r["P_star"])),
                                       1.0, places=3)

    def test_cundall_damping(self):
        # --cundall G: the damped runs of settle.lmp use fix damping/cundall G (each force
        # and torque component reduced by G of its magnitude against the motion) in place
        # of fix viscous and viscous/sphere; the state is accepted on the interaction forces
        # alone (the verification without the damping)
        with tempfile.TemporaryDirectory() as tmp:
            out = self.loaded(tmp, "cundall", ["--cundall", "0.5", "--quench", "0",
                                               "--stop-after", "3"])
            for n in (1, 2):
                with open(os.path.join(out, "stages", f"{n:03d}.log")) as f:
                    log = f.read()
                damped = re.findall(r"^SETTLE damped \((.*)\) at (\d+) steps", log, re.M)
                self.assertTrue(damped, f"stage {n}")
                self.assertEqual(damped[0], ("fix damping/cundall 0.5", "0"))
                self.assertEqual({how for how, _ in damped}, {"fix damping/cundall 0.5"})
            for r in read_rows(os.path.join(out, "states.csv")):
                self.assertEqual(r["equilibrium"], "1")
                for q in ("eq_force", "eq_moment", "eq_stress", "eq_kinetic"):
                    self.assertLess(float(r[q]), 1.0)

    def test_undamped_windows_follow_the_change_of_z_c(self):
        # the aggregation's undamped windows (settle.lmp) go on while z_c changes by more
        # than --quench-dz per window and stop at the first window that changes it less;
        # read from the SETTLE lines (z_c at the start and end of each window) of the
        # preparation log. An agitated 32-grain aggregate in short windows still
        # rearranges: with a threshold below one contact (1/16 of z_c here) the windows
        # go on while any contact changes; with a larger one the run is the same up to
        # the first window that changes z_c by less, and the damping starts after it
        def windows(tmp, dz):
            out = os.path.join(tmp, f"dz{dz:g}")
            done = run_driver(["F30V6Vm3", "--seed", "2", "--out", out, "--stop-after", "1",
                               "--prep-quench", "2000", "--quench-dz", f"{dz:g}"] + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            log = open(os.path.join(out, "stages", "000.log")).read()
            found = [(float(a), float(b), int(n)) for a, b, n in re.findall(
                r"^SETTLE window: z_c (\S+) -> (\S+) at (\d+) steps", log, re.M)]
            self.assertEqual([n for _, _, n in found], [2000 * (k + 1) for k in range(len(found))])
            for (a, b, _), (c, _, _) in zip(found, found[1:]):
                self.assertGreater(abs(b - a), dz)    # this window continued ...
                self.assertEqual(b, c)                # ... into the next
            a, b, _ = found[-1]
            if abs(b - a) > dz:    # then the last window ended because the criterion held
                prep = next(csv.DictReader(open(os.path.join(out, "prepare.csv"))))
                self.assertEqual(prep["equilibrium"], "1")
            return found

        with tempfile.TemporaryDirectory() as tmp:
            fine = windows(tmp, 0.001)
            changes = [abs(b - a) for a, b, _ in fine]
            self.assertGreaterEqual(len(fine), 3)
            for c in changes[:-1]:
                self.assertAlmostEqual(c * 16, round(c * 16), places=4)
                self.assertGreaterEqual(round(c * 16), 1)
            # half a contact above the change of the first window that changed z_c less
            # than every window before it (and still continued): the run of that threshold
            # is the fine run's up to that window
            stop = next(k for k in range(1, len(changes)) if changes[k] < min(changes[:k]))
            self.assertLess(stop, len(changes) - 1)
            mid = changes[stop] + 1.0 / 32
            self.assertEqual(windows(tmp, mid), fine[:stop + 1])
            self.assertEqual(windows(tmp, 10.0), fine[:1])


if __name__ == "__main__":
    unittest.main()
