#!/usr/bin/python3
"""tools/wetgran_study.py, the study's variants of the program, with WETGRAN_LMP
(build/lmp), on 32-grain specimens: a loop and a drying branching off a stored primary
curve (--branch-from) against the same programs run whole; a preparation that missed its
criteria refused, then loaded and marked (--load-unfinished); a rolling-resistance
aggregate that closes to one cluster and whose stage meets the four criteria recomputed
from the dumped grains; the isotropic cap (--iso-imax); the cohesionless reference
(--cohesionless 1) against the wet material's scales and the stress criterion; OpenMP
threads (--threads: pair wetgran/omp where the LAMMPS has it). (Split
from test_wetgran_study.py so that each file runs within its time limit under the
sanitizers.)"""

import csv
import glob
import json
import math
import os
import re
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "python"))
from wetgran import runner as wl  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_runs import HAVE_LMP, LMP, STUDY, run_driver  # noqa: E402

# the short sample of test_wetgran_study.py: 32 grains, P* = 1, 1.78, 3.16 and back
SHORT = ["--cells", "2", "--pmin", "1", "--pmax", "3.1622776601683795", "--no-figures"]


def table_without_wall(folder):
    """states.csv of a study folder, the wall_s column left out."""
    with open(os.path.join(folder, "states.csv")) as f:
        rows = list(csv.DictReader(f))
    return [{k: v for k, v in r.items() if k != "wall_s"} for r in rows]


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class Branch(unittest.TestCase):
    def test_loop_and_drying_branch_off_a_stored_primary_curve(self):
        # a loop and a drying started from the stored primary curve (--branch-from) give the
        # table of the same program run from the prepared specimen, every stage run (all
        # columns but wall_s): the same grains at the branch point; the shared stages are
        # copied (their logs byte for byte), not run again
        with tempfile.TemporaryDirectory() as tmp:
            d = lambda name: os.path.join(tmp, name)    # noqa: E731
            done = run_driver(["F30V1Vm3", "--out", d("primary"), "--keep-restarts", "-1"]
                              + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            for name, extra in (("loop", ["--loops", "1.77828:1"]),
                                ("dry", ["--dry-at", "1.77828"])):
                whole = run_driver(["F30V1Vm3", "--out", d(name), "--specimen", d("primary")]
                                   + extra + SHORT)
                self.assertEqual(whole.returncode, 0, whole.stdout + whole.stderr)
                branch = run_driver(["F30V1Vm3", "--out", d(f"{name}-branch"),
                                     "--branch-from", d("primary")] + extra + SHORT)
                self.assertEqual(branch.returncode, 0, branch.stdout + branch.stderr)
                self.assertIn(f"branch: stages 0-2, up to P* = 1.77828 (load) taken from "
                              f"{d('primary')}", branch.stdout)
                self.assertIn("branch: 2 stage(s) not run again", branch.stdout)
                self.assertEqual(table_without_wall(d(f"{name}-branch")),
                                 table_without_wall(d(name)), name)
                for n in (1, 2):
                    with open(os.path.join(d("primary"), "stages", f"{n:03d}.log")) as a, \
                            open(os.path.join(d(f"{name}-branch"), "stages",
                                              f"{n:03d}.log")) as b:
                        self.assertEqual(a.read(), b.read(), f"{name}: stage {n}")
            # a primary curve that kept only its last restarts: the branch starts from the
            # prepared specimen and runs the shared stages again, with the same table
            done = run_driver(["F30V1Vm3", "--out", d("short"), "--specimen", d("primary")]
                              + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            branch = run_driver(["F30V1Vm3", "--out", d("loop-from-short"), "--branch-from",
                                 d("short"), "--loops", "1.77828:1"] + SHORT)
            self.assertEqual(branch.returncode, 0, branch.stdout + branch.stderr)
            self.assertIn("whose restart", branch.stdout)
            self.assertIn("stages 1-2 run again", branch.stdout)
            self.assertEqual(table_without_wall(d("loop-from-short")), table_without_wall(
                d("loop")))
            # other settings than the source's, or with --specimen: refused
            bad = run_driver(["F30V1Vm3", "--out", d("bad"), "--branch-from", d("primary"),
                              "--tvisc", "5e-4", "--dry-at", "1.77828"] + SHORT)
            self.assertNotEqual(bad.returncode, 0)
            self.assertIn("tvisc: 0.001 there, 0.0005 here", bad.stderr)
            self.assertFalse(os.path.exists(d("bad")))
            bad = run_driver(["F30V1Vm3", "--out", d("bad"), "--branch-from", d("primary"),
                              "--specimen", d("primary")] + SHORT)
            self.assertIn("--specimen and --branch-from: give one", bad.stderr)


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class UnfinishedPreparation(unittest.TestCase):
    def test_a_specimen_that_missed_the_criteria_is_not_loaded_unless_asked(self):
        # a preparation cut short (2000 steps per phase) leaves several clusters out of
        # equilibrium (its row says how many): the study stops before stage 1; the same
        # command with --load-unfinished resumes, loads it and marks every state, and an
        # ensemble of it names it; a specimen that met the criteria is marked 1
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "ensemble")
            args = ["F30V1Vm3", "--out", out, "--seeds", "1", "--prep-max-steps", "2000"] + SHORT
            done = run_driver(args)
            self.assertEqual(done.returncode, 1, done.stdout + done.stderr)   # a member failed
            folder = os.path.join(out, "seed1")
            with open(os.path.join(folder, "prepare.csv")) as f:
                prep = next(csv.DictReader(f))
            clusters = int(float(prep["clusters"]))
            self.assertGreater(clusters, 1)
            self.assertEqual(prep["equilibrium"], "0")
            self.assertIn(f"missed the preparation's criteria ({clusters} clusters, no "
                          "equilibrium at the step limit", done.stdout)
            self.assertFalse(os.path.exists(os.path.join(folder, "stages", "001.row.csv")))
            done = run_driver(args + ["--load-unfinished"])
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            self.assertIn("WARNING: loading a specimen that missed", done.stdout)
            with open(os.path.join(folder, "states.csv")) as f:
                states = list(csv.DictReader(f))
            self.assertEqual(len(states), 5)
            self.assertEqual({r["preparation_met"] for r in states}, {"0"})
            with open(os.path.join(out, "members.csv")) as f:
                member = next(csv.DictReader(f))
            self.assertEqual((member["preparation_met"], member["prepared_clusters"]),
                             ("0", repr(float(clusters))))
            with open(os.path.join(out, "summary.md")) as f:
                self.assertIn("missed the preparation's criteria** (several clusters or no "
                              "equilibrium, loaded with --load-unfinished): seeds 1", f.read())
            done = run_driver(["F30V1Vm3", "--out", os.path.join(tmp, "met")] + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            with open(os.path.join(tmp, "met", "states.csv")) as f:
                self.assertEqual({r["preparation_met"] for r in csv.DictReader(f)}, {"1"})


def dumped_atoms(path):
    """{column: numpy array} of the atoms of a one-snapshot LAMMPS dump custom, read here."""
    with open(path) as f:
        lines = f.read().splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    columns = lines[k].split()[2:]
    data = np.array([[float(x) for x in line.split()] for line in lines[k + 1:] if line])
    return {c: data[:, i] for i, c in enumerate(columns)}


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class RollingResistance(unittest.TestCase):
    def test_small_aggregate_closes_and_its_stage_meets_the_criteria(self):
        # F30R2V1Vm3 at N = 32 with the default protocol: the aggregation ends with one
        # cluster in equilibrium, the first stage (P* = 1e-3) in equilibrium; its four
        # criterion ratios (MODEL.md 4) recomputed here from the grains dumped with the row
        # (net forces, moments, velocities and spins) and the row's measured stresses:
        # max |f| / (1e-4 F_1), max |M| / (1e-4 F_1 d), max_a |sigma_aa - P| / (1e-4 F_1 /
        # d^2), <m v^2/2 + I w^2/2> / (1e-8 F_1 d), I = 2/5 m r^2 (criterion 4 on the total
        # kinetic energy, the thesis preset)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "rpr")
            done = run_driver(["F30R2V1Vm3", "--cells", "2", "--pmin", "1e-3", "--pmax", "1e-3",
                               "--no-figures", "--out", out])
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            with open(os.path.join(out, "prepare.csv")) as f:
                prep = next(csv.DictReader(f))
            self.assertEqual((prep["clusters"], prep["equilibrium"]), ("1", "1"))
            with open(os.path.join(out, "states.csv")) as f:
                row = next(csv.DictReader(f))
            with open(os.path.join(out, "scales.csv")) as f:
                scales = next(csv.DictReader(f))
            self.assertEqual((row["equilibrium"], row["preparation_met"]), ("1", "1"))
            a = dumped_atoms(os.path.join(out, "stages", "001.grains.dump"))
            self.assertEqual(len(a["id"]), 32)
            d = 2 * a["radius"].mean()
            p = float(row["P_star"]) * float(scales["P_unit"])
            f1 = max(float(scales["F0"]), p * d * d)
            self.assertAlmostEqual(float(row["F1"]) / f1, 1.0, places=8)
            norm = lambda *c: np.sqrt(sum(a[x] ** 2 for x in c))    # noqa: E731
            kinetic = 0.5 * a["mass"] * norm("vx", "vy", "vz") ** 2 + 0.2 * a["mass"] * \
                a["radius"] ** 2 * norm("omegax", "omegay", "omegaz") ** 2
            residual = max(abs(1000 * float(row[f"s{x}{x}_kPa"]) - p) for x in "xyz")
            expected = {"eq_force": norm("fx", "fy", "fz").max() / (1e-4 * f1),
                        "eq_moment": norm("tqx", "tqy", "tqz").max() / (1e-4 * f1 * d),
                        "eq_stress": residual / (1e-4 * f1 / d ** 2),
                        "eq_kinetic": kinetic.mean() / (1e-8 * f1 * d)}
            for q, value in expected.items():
                self.assertLess(float(row[q]), 1.0, q)
                self.assertAlmostEqual(float(row[q]), value, delta=1e-5 * max(value, 1e-3),
                                       msg=q)


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class IsotropicCap(unittest.TestCase):
    def test_iso_imax_caps_the_isotropic_cell(self):
        # --iso-imax (issue 25, item 5): the isotropic stages' cell gets the oedometric
        # cap (imax, cap prescribed) and the capped budget (in.stage); without it the cell
        # of the thesis' isotropic program has none; refused for an oedometric sample and
        # below 0
        with tempfile.TemporaryDirectory() as tmp:
            plain, capped = os.path.join(tmp, "plain"), os.path.join(tmp, "capped")
            done = run_driver(["F30V1Vm3", "--out", plain, "--stop-after", "2"] + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            done = run_driver(["F30V1Vm3", "--out", capped, "--specimen", plain, "--iso-imax",
                               "1e-3", "--stop-after", "2"] + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            fix = re.compile(r"^fix cell all wetgran/cell iso v_ptarget mass \S+ *(.*)$", re.M)
            for folder, rest in ((plain, ""), (capped, "imax 0.001 cap prescribed")):
                with open(os.path.join(folder, "stages", "001.log")) as f:
                    log = f.read()
                self.assertEqual([m.strip() for m in fix.findall(log)
                                  if not m.startswith("$")], [rest], folder)
                budget = re.findall(r"^variable capsteps equal (\d+)", log, re.M)
                self.assertEqual(bool(budget), bool(rest), folder)
            for bad, message in ((["F30OV1Vm3", "--iso-imax", "1e-3"], "an option of isotropic"),
                                 (["F30V1Vm3", "--iso-imax", "-1"], "--iso-imax")):
                done = run_driver(bad + ["--out", os.path.join(tmp, "bad")] + SHORT)
                self.assertEqual(done.returncode, 2, done.stdout + done.stderr)
                self.assertIn(message, done.stderr)


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class Cohesionless(unittest.TestCase):
    def test_the_cohesionless_reference(self):
        # --cohesionless 1 (thesis Fig. 3.9b): the prepared specimen is the mixed gas at rest
        # (no contact, no bridge, in equilibrium; its many "clusters" no criterion), every
        # stage dry (no bridge, no capillary stress); the scales and the criteria those of
        # the wet material: F_0 = pi <d> gamma cos(theta) from material.lmp's gamma and
        # theta, and each state's measured mean stress within the stress criterion of the
        # prescribed P* P_unit, with F_1 = max(F_0, P <d>^2)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "dry")
            args = ["F30V1Vm3", "--cells", "2", "--pmin", "0.01", "--pmax", "1",
                    "--cohesionless", "1", "--no-figures", "--dumps", "none", "--out", out]
            done = run_driver(args)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            with open(os.path.join(out, "prepare.csv")) as f:
                prep = next(csv.DictReader(f))
            self.assertEqual((prep["dry"], prep["equilibrium"], float(prep["z"])), ("1", "1", 0))
            self.assertGreater(int(prep["clusters"]), 1)
            with open(os.path.join(STUDY, "material.lmp")) as f:
                text = f.read()
            gamma = float(re.search(r"^variable gamma\s+index\s+(\S+)", text, re.M).group(1))
            theta = float(re.search(r"^variable theta\s+index\s+(\S+)", text, re.M).group(1))
            with open(os.path.join(out, "scales.csv")) as f:
                scales = next(csv.DictReader(f))
            d = float(scales["d_mean"])
            f0 = math.pi * d * gamma * math.cos(math.radians(theta))
            self.assertAlmostEqual(float(scales["F0"]) / f0, 1.0, places=9)
            with open(os.path.join(out, "states.csv")) as f:
                states = list(csv.DictReader(f))
            self.assertEqual(len(states), 17)
            for r in states:
                self.assertEqual((r["dry"], r["equilibrium"], r["preparation_met"]),
                                 ("1", "1", "1"))
                self.assertEqual((float(r["z_d"]), float(r["p_cap_kPa"])), (0.0, 0.0))
                p = float(r["P_star"]) * float(scales["P_unit"])
                f1 = max(f0, p * d * d)
                self.assertAlmostEqual(float(r["F1"]) / f1, 1.0, places=8)
                self.assertLess(abs(1000 * float(r["P_kPa"]) - p), 1e-4 * f1 / d ** 2)
            bad = run_driver(args + ["--dry-at", "0.1", "--out", os.path.join(tmp, "bad")])
            self.assertIn("--dry-at with --cohesionless 1", bad.stderr)


if __name__ == "__main__":
    unittest.main()


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class Threads(unittest.TestCase):
    def test_threads_run_pair_wetgran_omp(self):
        # --threads 2: every LAMMPS run of the study with -sf omp -pk omp 2, i.e. pair
        # wetgran/omp on 2 threads; the thread count is a setting of the folder (a resume
        # with another is refused) and of the preparation (summed in another order, the
        # aggregation parts); where LAMMPS lacks the OPENMP package, a clear error
        self.assertFalse(wl.has_style(LMP, "pair", "wetgran/kk"))
        self.assertTrue(wl.has_style(LMP, "pair", "wetgran"))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "threads")
            args = ["F30V1Vm3", "--out", out, "--threads", "2"] + SHORT
            done = run_driver(args)
            if not wl.has_style(LMP, "pair", "wetgran/omp"):
                self.assertNotEqual(done.returncode, 0)
                self.assertIn("has no pair wetgran/omp", done.stderr)
                return
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            with open(os.path.join(out, "study.json")) as f:
                self.assertEqual(json.load(f)["threads"], 2)
            logs = sorted(glob.glob(os.path.join(out, "stages", "*.log")))
            self.assertGreater(len(logs), 5)
            for log in logs:
                with open(log) as f:
                    text = f.read()
                self.assertIn("pair wetgran/omp", text, log)
                self.assertIn("set 2 OpenMP thread(s) per MPI task", text, log)
            with open(os.path.join(out, "states.csv")) as f:
                states = list(csv.DictReader(f))
            self.assertTrue(all(r["equilibrium"] == "1" for r in states), states)
            again = run_driver(["F30V1Vm3", "--out", out] + SHORT)
            self.assertNotEqual(again.returncode, 0)
            self.assertIn("threads", again.stderr)
