#!/usr/bin/python3
"""tools/wetgran_study.py and examples/study: the sample-name parser, the stage program
and the stiffness schedule (no LAMMPS); with WETGRAN_LMP (build/lmp): the polydisperse
sampler against the d^-3 law (Kolmogorov-Smirnov) and on 1 and 2 ranks, the --kappa
schedule of a polydisperse sample with d_max = 3 d_min against the one computed here from
the grains' diameters, short studies (32 grains, 3-6 stages: isotropic, isotropic with
drying, oedometric) whose tables are checked against the dumps of every state (the counts
of each class of interaction in the pairs dump, z(h) from every pair of dumped grains,
the pair stress from the dumped normal forces and branch vectors, e from the cell and the
grain volumes) and whose logs show the
physical stiffness in every pair_coeff, and resumption after a kill and after
--stop-after, whose final tables must equal that of the uninterrupted run."""

import csv
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_runs import (DRIVER, ENV, HAVE_LMP, LMP, STUDY, kill_when,  # noqa: E402
                        read_dump, read_table, run_driver)

from wetgran import errors  # noqa: E402
from wetgran import modes  # noqa: E402
from wetgran import names  # noqa: E402
from wetgran import program  # noqa: E402
from wetgran import settings  # noqa: E402
from wetgran import study as ws  # noqa: E402
from wetgran import runner as wl  # noqa: E402
from wetgran import state as wetgran_state  # noqa: E402

MPIRUN = shutil.which("mpirun")

# the short sample: 4 x 2^3 = 32 grains, P* = 1, 1.78, 3.16 and back (5 stages); the
# first stage does the collapse, all stages reach equilibrium in a few thousand steps
SHORT = ["--cells", "2", "--pmin", "1", "--pmax", "3.1622776601683795", "--no-figures"]
TOL_STRESS = 1e-4        # default stress tolerance of compute wetgran/equilibrium
# the material (MODEL.md 1): glass beads and water
E_GLASS, NU_GLASS, GAMMA, D_MIN, KN_D = 70e9, 0.3, 0.0727, 1.18e-4, 4e11


class Names(unittest.TestCase):
    def test_series_names_parse(self):
        all_names = names.series()
        for name in ("F30V1Vm3", "F45V1Vm3", "F30V6Vm3", "F30V1Vm7", "PoV3Vm3", "F30R2V1Vm3",
                     "F30R4V2Vm3", "F30OV1Vm3"):
            names.parse_name(name)
        self.assertEqual(len(all_names), len(set(all_names)))
        for name in all_names:
            self.assertEqual(names.parse_name(name).name, name)
        self.assertIn("F30R4V1Vm3", all_names)
        self.assertIn("F40OV1Vm3", all_names)

    def test_values(self):
        s = names.parse_name("F30V1Vm3")
        self.assertEqual((s.phi0, s.poly, s.mode.name, s.rpr, s.v0, s.vm_ratio),
                         (0.30, False, "isotropic", 0, 0.2041, 1e-3))
        self.assertEqual(s.pmax_default, 1e4)
        s = names.parse_name("F45V1Vm3")
        self.assertAlmostEqual(s.phi0, 0.45)
        s = names.parse_name("F30V6Vm3")
        self.assertEqual(s.v0, 40.8248)
        s = names.parse_name("F30V1Vm7")
        self.assertEqual(s.vm_ratio, 6.25e-5)
        s = names.parse_name("PoV3Vm3")
        self.assertEqual((s.phi0, s.poly, s.v0, s.vm_ratio), (0.24, True, 1.2247, 1e-3))
        s = names.parse_name("F30R2V1Vm3")
        self.assertEqual((s.rpr, s.mur, s.pmax_default), (2, 0.02, 1e3))
        s = names.parse_name("F30R4V2Vm3")
        self.assertEqual((s.rpr, s.mur, s.v0), (4, 0.5, 0.4082))
        s = names.parse_name("F30OV1Vm3")
        self.assertEqual((s.mode.name, s.mode.script, s.mode.flag), ("oedometric", "oedo", 1))
        self.assertFalse(s.rpr)
        s = names.parse_name("F30V1Vm10")
        self.assertEqual(s.vm_ratio, 7.8e-6)
        v = names.parse_name("PoOR1V5Vm2").lammps_vars()
        self.assertEqual((v["poly"], v["rpr"], v["mur"], v["v0"], v["vm"]),
                         ("1", "1", "0.004", "12.2474", "0.005"))

    def test_invalid_names(self):
        for bad in ("", "F30", "F30V1", "F3V1Vm3", "F300V1Vm3", "F09V1Vm3", "F49V1Vm3",
                    "F30V0Vm3", "F30V7Vm3", "F30V1Vm0", "F30V1Vm11", "F30R0V1Vm3", "F30R5V1Vm3",
                    "F30V01Vm3", "F30V1Vm03", "f30v1vm3", "F30V1Vm3 ", "F30V1Vm3x", "P30V1Vm3",
                    "PoV3Vm", "F30RV1Vm3", "F30ROV1Vm3", "Po30V1Vm3", "F30OOV1Vm3"):
            with self.assertRaises(errors.StudyError, msg=bad) as err:
                names.parse_name(bad)
            text = str(err.exception)
            self.assertIn(f"'{bad}'", text)
            self.assertIn("F<ff>[O][R<r>]V<v>Vm<m>", text)
            self.assertIn("Po[O][R<r>]V<v>Vm<m>", text)

    def test_cli_error_lists_the_forms(self):
        done = subprocess.run([sys.executable, DRIVER, "F30V9Vm3"], capture_output=True,
                              text=True)
        self.assertEqual(done.returncode, 2)
        self.assertIn("V9: the agitation levels are V1 ... V6", done.stderr)
        self.assertIn("valid sample names", done.stderr)
        done = subprocess.run([sys.executable, DRIVER, "F30V1Vm3", "--N", "100"],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)
        self.assertIn("4 n^3", done.stderr)
        for opt in ("--quench", "--prep-quench", "--quench-dz", "--cundall", "--pramp"):
            done = subprocess.run([sys.executable, DRIVER, "F30V1Vm3", opt, "-1", "--out",
                                   os.devnull], capture_output=True, text=True)
            self.assertEqual(done.returncode, 2, opt)
            self.assertIn(f"{opt} -1: must be 0 or more", done.stderr)
        done = subprocess.run([sys.executable, DRIVER, "F30V1Vm3", "--cundall", "1", "--out",
                               os.devnull], capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)
        self.assertIn("--cundall 1: must be below 1", done.stderr)
        # the options of the oedometric cap: not for an isotropic sample, and a cap must be
        # above 0, as the strain a stage may need
        for argv, message in ((["F30V1Vm3", "--imax", "1e-3"],
                               "--imax: an option of oedometric samples; F30V1Vm3 is isotropic"),
                              (["F30V1Vm3", "--stage-strain", "0.1"], "--stage-strain: an option"),
                              (["F30OV1Vm3", "--imax", "0"], "--imax 0: must be above 0"),
                              (["F30OV1Vm3", "--stage-strain", "-1"],
                               "--stage-strain -1: must be above 0")):
            done = subprocess.run([sys.executable, DRIVER] + argv + ["--out", os.devnull],
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 2, argv)
            self.assertIn(message, done.stderr)

        done = subprocess.run([sys.executable, DRIVER, "--list"], capture_output=True,
                              text=True)
        self.assertEqual(done.stdout.split(), names.series())

    def test_missing_modules_refused_before_any_run(self):
        # a Python without numpy and matplotlib (here: without its site packages, -S) is
        # refused before anything runs, naming the interpreter; --show needs neither
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "study")
            done = subprocess.run([sys.executable, "-S", DRIVER, "F30V1Vm3", "--out", out,
                                   "--lmp", sys.executable], capture_output=True, text=True)
            self.assertEqual(done.returncode, 2, done.stderr)
            self.assertIn(f"this Python ({sys.executable}) has no numpy, matplotlib",
                          done.stderr)
            self.assertFalse(os.path.exists(out))
            done = subprocess.run([sys.executable, "-S", DRIVER, "F30V1Vm3", "--show"],
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)


class Program(unittest.TestCase):
    def test_isotropic_cycle(self):
        stages = program.build_program(1e-3, 1e4)
        p = [s["P_star"] for s in stages]
        self.assertEqual(len(stages), 29 + 28)
        np.testing.assert_allclose(p[:29], 10 ** (np.arange(-12, 17) / 4), rtol=1e-9)
        np.testing.assert_allclose(p[29:], 10 ** (np.arange(15, -13, -1) / 4), rtol=1e-9)
        self.assertEqual([s["branch"] for s in stages], ["loading"] * 29 + ["unloading"] * 28)
        self.assertEqual(program.build_program(1e-3, 1e3)[-1]["P_star"], 1e-3)

    def test_loops_and_drying(self):
        stages = program.build_program(1e-3, 1e-1, loops=[(1e-2, 1e-3)])
        p = [round(4 * math.log10(s["P_star"])) for s in stages]
        self.assertEqual(p, list(range(-12, -7)) + list(range(-9, -13, -1)) +
                         list(range(-11, -7)) + list(range(-7, -3)) + list(range(-5, -13, -1)))
        self.assertEqual({s["loop"] for s in stages if s["segment"] in ("loop-unload",
                                                                         "reload")}, {1})
        stages = program.build_program(1e-3, 1e2, dry_at=10)
        dry = [s for s in stages if s["dry"]]
        self.assertEqual(dry[0]["P_star"], 10)
        self.assertEqual(dry[0]["segment"], "dry")
        self.assertEqual(stages[-1]["P_star"], 1e-3)
        self.assertEqual(len(dry), 1 + 16)
        self.assertTrue(all(s["branch"] == "unloading" for s in dry))
        # a grid value as the messages print it (6 digits) names that grid point; one
        # that differs in its 6th digit does not
        stages = program.build_program(0.00177828, 3.16228, loops=[(0.316228, 0.0316228)],
                                       dry_at=0.562341)
        self.assertEqual(stages[0]["P_star"], program.p_of(-11))
        loop = [s["P_star"] for s in stages if s["segment"] == "loop-unload"]
        self.assertEqual((loop[0], loop[-1]), (program.p_of(-3), program.p_of(-6)))
        dry = [s["P_star"] for s in stages if s["dry"]]
        self.assertEqual((dry[0], max(s["P_star"] for s in stages)), (program.p_of(-1),) * 2)
        with self.assertRaisesRegex(errors.StudyError,
                                    r"a loop start = 0.31622\d* is not on the stage grid "
                                    r"P\* = 10\^\(k/4\) \(nearest: 0.316228\)"):
            program.build_program(1e-3, 10, loops=[(0.316220, 0.1)])
        for bad in (dict(pmin=1e-3, pmax=3e3), dict(pmin=1e-3, pmax=1e2, dry_at=2.0),
                    dict(pmin=1e-3, pmax=1e2, loops=[(1e3, 1)]),
                    dict(pmin=1, pmax=1e-3)):
            with self.assertRaises(errors.StudyError):
                program.build_program(**bad)

    def test_stiffness_schedule(self):
        stages = program.build_program(1e-3, 1e4)
        f = program.stiffness(stages, 0.01, 32)
        p = [s["P_star"] for s in stages]
        peak = np.maximum.accumulate(p)
        self.assertEqual(f, [0.01 if q <= 32 else 1.0 for q in peak])
        k = [round(4 * math.log10(q)) for q in p]
        self.assertEqual(f[k.index(6)], 0.01)                  # P* = 31.6: still soft
        self.assertEqual(f[k.index(7)], 1.0)                   # P* = 56.2: physical
        self.assertEqual(f[-1], 1.0)                           # never soft again
        self.assertEqual(set(program.stiffness(stages, 0.01, 0)), {1.0})

    def test_kappa_schedule(self):
        # factor = min(1, kappa_unit max(P*_peak, 1)), P*_peak the largest P* so far: with
        # kappa_unit 1e-4, 1e-4 up to P* = 1, then 10^(k/4) 1e-4, 1 from P* = 1e4 on, and 1
        # on the way down; with 1e-5, 0.1 at P* = 1e4 and 0.1 on the way down
        stages = program.build_program(1e-3, 1e4)
        k = [round(4 * math.log10(s["P_star"])) for s in stages]
        f = program.stiffness(stages, 0.01, 32, 1000, 1e-4)
        self.assertEqual(f[:13], [1e-4] * 13)                 # P* = 1e-3 ... 1
        self.assertAlmostEqual(f[k.index(8)], 1e-2, places=15)  # P* = 100
        self.assertEqual(f[28:], [1.0] * 29)                  # P* = 1e4 and down
        g = program.stiffness(stages, 0.01, 32, 1000, 1e-5)
        self.assertAlmostEqual(g[28], 0.1, places=14)
        self.assertEqual(g[28:], [g[28]] * 29)
        # kappa_unit of a monodisperse specimen: P_unit = pi Gamma/d, <d> = d; Hertz
        # kappa^(3/2) P_unit/E~, linear kappa P_unit/(K_N/d)
        scales = {"P_unit": str(math.pi * GAMMA / D_MIN), "d_mean": str(D_MIN)}
        self.assertAlmostEqual(program.kappa_unit(scales, False, {}, 1000) /
                               (1000 ** 1.5 * math.pi * GAMMA / D_MIN /
                                (E_GLASS / (1 - NU_GLASS ** 2))), 1, places=12)
        self.assertAlmostEqual(program.kappa_unit(scales, True, {}, 1000) /
                               (1000 * math.pi * GAMMA / D_MIN / KN_D), 1, places=12)
        # --var E: E~ twice as large, the factor half
        self.assertAlmostEqual(program.kappa_unit(scales, False, {"E": "140e9"}, 1000) /
                               program.kappa_unit(scales, False, {}, 1000), 0.5, places=12)


class Settings(unittest.TestCase):
    """The table of the study's settings (wetgran/settings.py) against the scripts."""

    def script_defaults(self):
        return {script: wl.script_variables(os.path.join(STUDY, script), {"dir": STUDY}).values
                for script in ("in.prepare", "in.stage")}

    def test_script_defaults_are_the_default_preset(self):
        # in.prepare and in.stage run on their own with the default preset's values
        defaults = self.script_defaults()
        self.assertEqual(settings.script_defaults_disagree(defaults), [])
        # a script default that differs is found (the check can fail)
        defaults["in.stage"]["quench"] = "30000"
        defaults["in.prepare"]["tspin"] = "1e-3"
        self.assertEqual(sorted(settings.script_defaults_disagree(defaults)),
                         [("in.prepare", "tspin", "1e-3", "${tvisc}"),
                          ("in.stage", "quench", "30000", "20000")])

    def test_rolling_resistance_samples_have_larger_step_limits(self):
        # the step limits of a sample with rolling resistance, unless given; the others keep
        # the preset's; the manifest of a study records the value it ran with
        for sample, given, stage, prep in (("F30R2V1Vm3", [], 20000000, 20000000),
                                           ("F30V1Vm3", [], 2000000, 5000000),
                                           ("F30R2V1Vm3", ["--max-steps", "123"], 123,
                                            20000000)):
            args = ws.parser().parse_args([sample] + given)
            settings.apply_preset(args, bool(names.parse_name(sample).rpr))
            self.assertEqual((args.max_steps, args.prep_max_steps), (stage, prep), sample)
            self.assertEqual(settings.script_vars(args, "in.stage")["maxsteps"], str(stage))
            self.assertEqual(settings.manifest(args)["max_steps"], stage)
        done = subprocess.run([sys.executable, DRIVER, "F30R2V1Vm3", "--N", "108", "--show"],
                              capture_output=True, text=True, env=ENV)
        self.assertEqual(done.returncode, 0, done.stderr)

    def test_options_reach_the_scripts(self):
        # each option given on the command line is the value of its LAMMPS variable(s), the
        # others the preset's; every variable exists in its script
        known = {s: set(wl.script_variables(os.path.join(STUDY, s), {"dir": STUDY}).known)
                 for s in ("in.prepare", "in.stage")}
        argv = ["F30OV1Vm3", "--preset", "damped", "--prep-quench", "777", "--max-steps",
                "4321", "--prep-max-steps", "99", "--tvisc", "2e-3", "--energy", "total",
                "--cap", "measured"]
        args = ws.parser().parse_args(argv)
        settings.apply_preset(args)
        prepare = settings.script_vars(args, "in.prepare")
        stage = settings.script_vars(args, "in.stage")
        self.assertEqual((prepare["quench"], prepare["mixmax"], prepare["aggmax"]),
                         ("777", "99", "99"))
        self.assertEqual((stage["quench"], stage["maxsteps"]), ("0", "4321"))
        self.assertEqual((stage["tvisc"], stage["tspin"], prepare["tspin"]),
                         ("0.002", "0.002", "0.002"))
        self.assertEqual((stage["energy"], stage["mfac"], stage["cap"]),
                         ("total", "0.03", "measured"))
        for script, variables in (("in.prepare", prepare), ("in.stage", stage)):
            self.assertEqual(set(variables) - known[script], set(), script)

    def test_manifest_before_the_cap_option(self):
        # a study folder written before --cap existed ran the measured cap: it resumes with
        # --cap measured, and the default (prescribed) is refused naming the setting
        args = ws.parser().parse_args(["F30OV1Vm3"])
        settings.apply_preset(args)
        old = {k: v for k, v in settings.manifest(args).items() if k != "cap"}
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "study.json")
            with open(path, "w") as f:
                json.dump(old, f)
            with self.assertRaisesRegex(errors.StudyError,
                                        "cap: recorded 'measured', now 'prescribed'"):
                ws.check_settings(path, settings.manifest(args), "a study")
            args.cap = "measured"
            ws.check_settings(path, settings.manifest(args), "a study")

    def test_presets(self):
        # the presets as doc/results.md describes them
        p = settings.PRESETS
        self.assertEqual(settings.DEFAULT_PRESET, "thesis")
        self.assertEqual((p["thesis"]["prep_soft"], p["thesis"]["mfac"],
                          p["thesis"]["energy"], p["thesis"]["quench"]), (1.0, 1.0, "total", 20000))
        self.assertEqual((p["damped"]["prep_soft"], p["damped"]["quench"],
                          p["damped"]["mfac"]), (0.01, 0, 0.03))
        self.assertEqual((p["quick"]["soft"], p["quick"]["dtoverlap"]), (0.01, 1e-4))


class Modes(unittest.TestCase):
    def test_in_stage_cell_block_is_the_table(self):
        # the cell block of examples/study/in.stage is the one of the table; an edit of it is
        # found
        lines, a, b = modes.current()
        self.assertEqual(lines[a:b + 1], modes.block())
        self.assertEqual(modes.main(["--check"]), 0)
        with tempfile.TemporaryDirectory() as tmp:
            edited = os.path.join(tmp, "in.stage")
            with open(edited, "w") as f:
                f.write("\n".join(lines).replace("imax ${imax}", "imax 1e-2") + "\n")
            lines2, a2, b2 = modes.current(edited)
            self.assertNotEqual(lines2[a2:b2 + 1], modes.block())

    def test_letters(self):
        # the letter of each mode selects it in a sample name; the default has none
        self.assertEqual(names.parse_name("F30V1Vm3").mode, modes.DEFAULT)
        for m in modes.MODES:
            self.assertEqual(names.parse_name(f"F30{m.letter}R2V1Vm3").mode, m)
            self.assertIn(f"{m.name},", names.parse_name(f"Po{m.letter}V1Vm3").describe())


class StateRow(unittest.TestCase):
    def test_state_lmp_is_the_table(self):
        # the header and the value line of examples/study/state.lmp are those of the table
        lines, a, b = wetgran_state.current()
        self.assertEqual(lines[a:b + 1], wetgran_state.block())
        header = re.search(r"print '([^']*)' file", lines[a + 2]).group(1).split(",")
        values = re.search(r'^print "([^"]*)" append', lines[a + 3]).group(1)
        self.assertEqual(len(header), len(set(header)))
        self.assertEqual(values.count(","), len(header) - 1)
        # each column is documented (examples/study/README.md, the columns of states.csv)
        with open(os.path.join(STUDY, "README.md")) as f:
            readme = f.read()
        for name in header:
            self.assertIn(f"`{name}`", readme, name)

    def test_zh_columns_are_the_compute(self):
        # the z_h* columns read the rows of compute zh (measure.lmp) in the order of ZH
        with open(os.path.join(STUDY, "measure.lmp")) as f:
            words = re.search(r"^compute\s+zh\s+all\s+wetgran/contacts\s+zh\s+(.*)$", f.read(),
                              re.M).group(1).split()
        self.assertEqual(int(words[0]), len(words) - 1)
        self.assertEqual([float(w) for w in words[1:]], [h for _, h in wetgran_state.ZH])
        table = dict(wetgran_state.COLUMNS)
        for k, (name, _) in enumerate(wetgran_state.ZH, start=1):
            self.assertEqual(table[f"z_h{name}"], f"$(c_zh[{k}][2]:%.10g)")


# ------------------------------------------------------------------ with LAMMPS

def ks_statistic(x, cdf):
    x = np.sort(x)
    n = len(x)
    f = cdf(x)
    return max(np.max(np.arange(1, n + 1) / n - f), np.max(f - np.arange(n) / n))


def kolmogorov_pvalue(d, n):
    """Asymptotic P(D_n > d) = 2 sum (-1)^(k-1) exp(-2 k^2 n d^2) (with the usual
    small-n correction of the argument)."""
    t = (math.sqrt(n) + 0.12 + 0.11 / math.sqrt(n)) * d
    return max(0.0, min(1.0, 2 * sum((-1) ** (k - 1) * math.exp(-2 * k * k * t * t)
                                     for k in range(1, 101))))


SAMPLER_INPUT = """units si
atom_style sphere
atom_modify map array
boundary p p p
include {study}/material.lmp
include {study}/sample.lmp
lattice fcc 3e-4
region box block 0 ${{cells}} 0 ${{cells}} 0 ${{cells}}
create_box 1 box
create_atoms 1 box
reset_atoms id sort yes
include {study}/diameters.lmp
write_dump all custom {dump} id x y z radius mass modify sort id format float %.17g
"""


def uniform_of_id(i, seed=1):
    """examples/study/diameters.lmp in Python (exact integers)."""
    p = 67108859
    x = (i * 16777259 + seed * 9999991 + 12345) % p
    for a, c in ((40499693, 1299709), (28160239, 15485863), (53109901, 32452843)):
        x = (x * x % p) * x % p
        x = (x * a + c) % p
    return (x + 0.5) / p


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class Sampler(unittest.TestCase):
    """The d^-3 law on [d, 2d] (MODEL.md 6) of 4000 grains (10^3 FCC cells)."""
    ALPHA = 0.01            # significance of the Kolmogorov-Smirnov test

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dumps = {}
        for nprocs in (1, 2) if MPIRUN else (1,):
            dump = os.path.join(cls.tmp.name, f"d{nprocs}.dump")
            script = os.path.join(cls.tmp.name, "in.sampler")
            with open(script, "w") as f:
                f.write(SAMPLER_INPUT.format(study=STUDY, dump=dump))
            wl.run(wl.command(LMP, script, {"cells": 10, "poly": 1}, log="none",
                              screen="none", nocite=False, np=nprocs, mpirun=MPIRUN),
                   cwd=cls.tmp.name, env=ENV, label="the sampler")
            cls.dumps[nprocs] = dump
        cols, data, _ = read_dump(cls.dumps[1])
        cls.ids = data[:, cols.index("id")].astype(int)
        cls.d = 2 * data[:, cols.index("radius")]
        cls.mass = data[:, cols.index("mass")]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def cdf(self, x, dmin=1.18e-4, dmax=2.36e-4):
        return (dmin ** -2 - x ** -2) / (dmin ** -2 - dmax ** -2)

    def test_kolmogorov_smirnov(self):
        n = len(self.d)
        self.assertEqual(n, 4000)
        self.assertTrue(np.all((self.d >= 1.18e-4) & (self.d <= 2.36e-4)))
        d = ks_statistic(self.d, self.cdf)
        # the critical value at ALPHA from the Kolmogorov distribution: p(D) < ALPHA rejects
        p = kolmogorov_pvalue(d, n)
        self.assertGreater(p, self.ALPHA, f"D = {d:.4f}, p = {p:.3g}: not the d^-3 law")
        self.assertLess(d, 1.628 / math.sqrt(n))   # the same at alpha = 0.01, asymptotic
        # the test can fail: the laws next to d^-3 (d^-2 and d^-4) are rejected
        for power in (-2, -4):
            def wrong(x, k=power + 1):
                lo, hi = 1.18e-4 ** k, 2.36e-4 ** k
                return (x ** k - lo) / (hi - lo)
            self.assertLess(kolmogorov_pvalue(ks_statistic(self.d, wrong), n), self.ALPHA)

    def test_moments_and_mass(self):
        dmin, dmax = 1.18e-4, 2.36e-4
        mean = 2 * dmin * dmax / (dmax + dmin)
        # standard error of the mean of 4000 diameters of this law: about 0.4% of <d>
        self.assertAlmostEqual(self.d.mean() / mean, 1, delta=0.015)
        np.testing.assert_allclose(self.mass, 2460 * math.pi / 6 * self.d ** 3, rtol=1e-12)

    def test_uniforms_from_the_ids(self):
        self.assertEqual(sorted(self.ids), list(range(1, 4001)))
        u = np.array([uniform_of_id(int(i)) for i in self.ids])
        d = 1.18e-4 * (1 - u * 0.75) ** -0.5
        np.testing.assert_allclose(self.d, d, rtol=1e-14)
        # consecutive IDs (neighbouring lattice sites) are not correlated
        order = np.argsort(self.ids)
        r = np.corrcoef(u[order][:-1], u[order][1:])[0, 1]
        self.assertLess(abs(r), 4 / math.sqrt(len(u)))

    @unittest.skipUnless(MPIRUN, "no mpirun")
    def test_same_specimen_on_two_ranks(self):
        with open(self.dumps[1]) as a, open(self.dumps[2]) as b:
            self.assertEqual(a.read(), b.read())


def minimum_image(d, box):
    return d - box * np.round(d / box)


def zh_from_grains(grains, gcols, box, hs):
    """z(h) at each h/<d> of HS computed here from the positions and radii of a grains dump:
    every pair of grains at its minimum image in the periodic cell (valid while the longest
    distance asked for is under half the shortest edge: checked), counted for both grains,
    over N. Returns (lowest, highest) per h: the counts with the gaps shifted by -+ the
    round-off of the dumped positions (%.8g), equal where no gap lies at a threshold."""
    radius = grains[:, gcols.index("radius")]
    pos = grains[:, [gcols.index(a) for a in "xyz"]]
    n, dmean = len(radius), 2 * radius.mean()
    reach = 2 * radius.max() + max(hs) * dmean
    assert reach < min(box) / 2, (reach, box)
    i, j = np.triu_indices(n, k=1)
    gap = np.linalg.norm(minimum_image(pos[j] - pos[i], box), axis=1) - radius[i] - radius[j]
    tol = 1e-7 * dmean
    return [(2 * np.count_nonzero(gap <= h * dmean - tol) / n,
             2 * np.count_nonzero(gap <= h * dmean + tol) / n) for h in hs]


def check_zh(test, num, grains, gcols, box, label):
    """The z(h) columns of a row (z_h0 ... z_h01) against zh_from_grains; z(0) = z_c."""
    hs = [h for _, h in wetgran_state.ZH]
    names = [f"z_h{name}" for name, _ in wetgran_state.ZH]
    test.assertEqual(num["z_h0"], num["z_c"], label)
    for name, (lo, hi) in zip(names, zh_from_grains(grains, gcols, box, hs)):
        test.assertTrue(lo - 1e-9 <= num[name] <= hi + 1e-9, f"{label} {name}: row "
                        f"{num[name]}, from the grains {lo} ... {hi}")
        if lo == hi:
            test.assertAlmostEqual(num[name], lo, delta=1e-9, msg=f"{label} {name}")
    values = [num[name] for name in names]
    test.assertEqual(values, sorted(values), label)


def check_table(test, out):
    """Every state of a study folder against its dumps; returns the rows."""
    with open(os.path.join(out, "scales.csv")) as f:
        scales = next(csv.DictReader(f))
    f0, punit = float(scales["F0"]), float(scales["P_unit"])
    rows = read_table(os.path.join(out, "states.csv"))
    for r in rows:
        n = int(r["state"])
        label = f"{out} state {n}"
        gcols, grains, box = read_dump(os.path.join(out, "stages", f"{n:03d}.grains.dump"))
        radius = grains[:, gcols.index("radius")]
        vgrains = np.sum(4 / 3 * math.pi * radius ** 3)
        dmean = 2 * radius.mean()
        n_grains = len(radius)
        num = {k: float(v) for k, v in r.items() if k != "branch"}
        test.assertEqual(r["equilibrium"], "1", label)
        # the cell of the dump; void ratio and solid fraction from the grain volume of the
        # dump (radii printed %.8g)
        vol = float(np.prod(box))
        np.testing.assert_allclose([num["Lx"], num["Ly"], num["Lz"]], box, rtol=1e-7)
        test.assertAlmostEqual(num["vol"] / vol, 1, delta=1e-7)
        test.assertAlmostEqual((vol / vgrains - 1) / num["e"], 1, delta=1e-6, msg=label)
        test.assertAlmostEqual(num["Phi"], vgrains / vol, delta=1e-6 * num["Phi"])
        # z(h) from every pair of grains of the grains dump (the pairs dump has only the
        # interacting pairs)
        check_zh(test, num, grains, gcols, box, label)
        # the coordination numbers: 2 x the interactions of each class in the pairs dump / N
        # (contacts gap <= 0: compressive F_N > 0, tensile F_N < 0, zero-force F_N = 0;
        # distant pairs with a bridge)
        cols, pairs, _ = read_dump(os.path.join(out, "stages", f"{n:03d}.pairs.dump"))
        gap, bridge = pairs[:, cols.index("c_gap")], pairs[:, cols.index("c_bridge")]
        fn = pairs[:, cols.index("c_fn")]
        contact, distant = gap <= 0, (gap > 0) & (bridge > 0)
        counts = {"z": contact | distant, "z_c": contact, "z_d": distant,
                  "z_plus": contact & (fn > 0), "z_minus": contact & (fn < 0),
                  "z_zero": contact & (fn == 0)}
        for k, mask in counts.items():
            test.assertAlmostEqual(num[k], 2 * np.count_nonzero(mask) / n_grains, delta=1e-9,
                                   msg=f"{label} {k}")
        test.assertGreater(np.count_nonzero(contact & (fn > 0)), 0, label)
        if num["dry"]:
            test.assertEqual(np.count_nonzero(bridge), 0)
            test.assertEqual(num["p_cap_kPa"], 0)
        else:
            test.assertGreater(np.count_nonzero(contact & (fn < 0)) +
                               np.count_nonzero(distant), 0, label)
        # the pair stress from the dumped normal forces and the branch vectors between the
        # grain centres of the grains dump (minimum image): sigma = (1/V) sum F_N l l/|l|,
        # compression positive; the tangential forces (not dumped) are normal to l and add
        # nothing to the trace
        index = {int(i): k for k, i in enumerate(grains[:, gcols.index("id")])}
        pos = grains[:, [gcols.index(a) for a in "xyz"]]
        i = [index[int(a)] for a in pairs[:, cols.index("c_id1")]]
        j = [index[int(b)] for b in pairs[:, cols.index("c_id2")]]
        branch = minimum_image(pos[j] - pos[i], box)
        length = np.linalg.norm(branch, axis=1)
        np.testing.assert_allclose(length - radius[i] - radius[j], gap,
                                   atol=1e-6 * dmean, err_msg=label)
        sigma = {part: np.einsum("k,ka,kb->ab", fn[m] / length[m], branch[m], branch[m]) / vol
                 for part, m in (("contacts", contact), ("distant", ~contact))}
        scale = np.sum(np.abs(fn) * length) / (3 * vol)       # no cancellation
        for part in ("contacts", "distant"):
            test.assertAlmostEqual(1000 * num[f"p_{part}_kPa"], np.trace(sigma[part]) / 3,
                                   delta=1e-6 * scale, msg=f"{label} p_{part}")
        test.assertLess(abs(1000 * num["p_tangential_kPa"]), 1e-6 * scale, label)
        # xx: the normal part (the row's xx parts less the tangential one)
        test.assertAlmostEqual(
            1000 * (num["xx_contacts_kPa"] + num["xx_distant_kPa"] - num["xx_tangential_kPa"]),
            sigma["contacts"][0, 0] + sigma["distant"][0, 0], delta=1e-6 * scale, msg=label)
        pressure = np.trace(sigma["contacts"] + sigma["distant"]) / 3
        # the measured mean stress (fix wetgran/cell: with the kinetic part, negligible in
        # equilibrium) is the pair stress of the dumps
        test.assertAlmostEqual(1000 * num["P_kPa"], pressure, delta=1e-3 * abs(pressure))
        # an isotropic state: the pair stress of the dumps at the target within the
        # tolerance of compute wetgran/equilibrium, |P - P*P_unit| < 1e-4 F_1/<d>^2 with
        # F_1 = max(F_0, P <d>^2) (each axis within it, so their mean)
        target = num["P_star"] * punit
        f1 = max(f0, target * dmean ** 2)
        test.assertAlmostEqual(num["F1"] / f1, 1, places=6, msg=label)
        if not num["oedometric"]:
            test.assertLess(abs(pressure - target), TOL_STRESS * f1 / dmean ** 2 +
                            1e-6 * scale, label)
    return rows


def stress_from_dumps(out, n):
    """The diagonal of the stress of state N (Pa, compression positive) computed here from
    its dumps alone: the normal parts from the pair forces of the pairs dump (F_N, F_Ne,
    F_cap) and the branch vectors between the grain centres of the grains dump (minimum
    image), sum F l l/|l| / V, split into contacts (gap <= 0) and distant pairs; the whole
    pair stress from the per-atom pair virials of the grains dump (-sum c_sa / V: they hold
    the tangential forces, of which the pairs dump has only |F_T|), the tangential part as
    the whole less the normal parts; the kinetic part sum m v v / V from the masses and
    velocities of the grains dump. Returns a dict of 3-vectors (xx, yy, zz) and the scale of
    the dumps' round-off (sum of |F| |l| / V over every force of every pair)."""
    gcols, grains, box = read_dump(os.path.join(out, "stages", f"{n:03d}.grains.dump"))
    cols, pairs, _ = read_dump(os.path.join(out, "stages", f"{n:03d}.pairs.dump"))
    vol = float(np.prod(box))
    g = {c: grains[:, gcols.index(c)] for c in gcols}
    p = {c: pairs[:, cols.index(c)] for c in cols}
    index = {int(i): k for k, i in enumerate(g["id"])}
    pos = np.stack([g["x"], g["y"], g["z"]], axis=1)
    i = [index[int(a)] for a in p["c_id1"]]
    j = [index[int(b)] for b in p["c_id2"]]
    branch = minimum_image(pos[j] - pos[i], box)
    length = np.linalg.norm(branch, axis=1)
    contact = p["c_gap"] <= 0

    def normal(force, mask):
        return np.einsum("k,ka->a", force[mask] / length[mask], branch[mask] ** 2) / vol

    everything = np.ones(len(length), bool)
    s = {"contacts_normal": normal(p["c_fn"], contact),
         "distant": normal(p["c_fn"], ~contact),
         "cap": normal(p["c_fcap"], everything),
         "elastic": normal(p["c_fne"], everything),
         "viscous": normal(p["c_fn"] - p["c_fne"] - p["c_fcap"], everything)}
    s["pair"] = -np.array([g[f"c_sa[{k}]"].sum() for k in (1, 2, 3)]) / vol
    s["tangential"] = s["pair"] - s["contacts_normal"] - s["distant"]
    s["contacts"] = s["contacts_normal"] + s["tangential"]
    v = np.stack([g["vx"], g["vy"], g["vz"]], axis=1)
    s["kinetic"] = np.einsum("k,ka->a", g["mass"], v ** 2) / vol
    s["measured"] = s["pair"] + s["kinetic"]
    scale = np.sum((np.abs(p["c_fne"]) + np.abs(p["c_fcap"]) + np.abs(p["c_fn"]) +
                    p["c_ft"]) * length) / vol
    s["ft_bound"] = np.einsum("k,ka->a", p["c_ft"], np.abs(branch)) / vol
    return s, scale


def check_lateral(test, out):
    """Every state of an oedometric study folder: K_0, the lateral split (yy: contacts,
    distant, capillary, elastic, tangential) and the thesis' ratios of the row against
    stress_from_dumps, within the round-off of the dumps (forces %.7g, positions and
    per-atom virials %.8g: 1e-6 of the scale of the sums, no cancellation)."""
    rows = read_table(os.path.join(out, "states.csv"))
    for r in rows:
        n = int(r["state"])
        label = f"{out} state {n}"
        num = {k: float(v) for k, v in r.items() if k != "branch"}
        test.assertEqual(r["equilibrium"], "1", label)
        s, scale = stress_from_dumps(out, n)
        tol = 1e-6 * scale
        # the normal forces add up, F_N = F_Ne + F_cap + F_Nv: the viscous part (small in
        # equilibrium, not nil) is the row's
        test.assertAlmostEqual(1000 * num["p_viscous_kPa"], np.mean(s["viscous"]), delta=tol,
                               msg=label)
        # the tangential forces are normal to the branch vectors (no trace) and bounded by
        # |F_T| of the pairs dump
        test.assertLess(abs(np.sum(s["tangential"])), tol, label)
        test.assertTrue(np.all(np.abs(s["tangential"]) <= s["ft_bound"] + tol), label)
        for axis, a in (("xx", 0), ("yy", 1)):
            for part in ("contacts", "distant", "cap", "elastic", "tangential"):
                test.assertAlmostEqual(1000 * num[f"{axis}_{part}_kPa"], s[part][a], delta=tol,
                                       msg=f"{label} {axis}_{part}")
        # the ratios to the whole lateral pair stress sigma_22
        total = s["pair"][1]
        test.assertGreater(abs(total), 100 * tol, label)
        for part in ("distant", "cap", "tangential"):
            ratio = s[part][1] / total
            test.assertAlmostEqual(num[f"yy_{part}_ratio"], ratio,
                                   delta=tol / abs(total) * (1 + abs(ratio)) + 1e-9,
                                   msg=f"{label} yy_{part}_ratio")
        # the measured stresses (fix wetgran/cell: pair virial and kinetic part) and K_0 =
        # (sigma_yy + sigma_zz) / (2 sigma_xx)
        for axis, a in (("sxx", 0), ("syy", 1), ("szz", 2)):
            test.assertAlmostEqual(1000 * num[f"{axis}_kPa"], s["measured"][a], delta=tol,
                                   msg=f"{label} {axis}")
        m = s["measured"]
        k0 = (m[1] + m[2]) / (2 * m[0])
        test.assertAlmostEqual(num["K0"], k0, delta=tol / abs(m[0]) * (1 + abs(k0)) + 1e-9,
                               msg=f"{label} K0")
    return rows


def show_factors(args):
    """The E factors of the stages of --show."""
    done = run_driver(args + ["--show"])
    if done.returncode != 0:
        raise AssertionError(done.stdout + done.stderr)
    return [float(l.split("E factor")[1].split()[0]) for l in done.stdout.splitlines()
            if "E factor" in l]


PAIR_INPUT = """units si
atom_style sphere
include {study}/material.lmp
include {study}/sample.lmp
region box block 0 1e-3 0 1e-3 0 1e-3
create_box 1 box
pair_style wetgran
variable kfac equal 0.5
include {study}/pair.lmp
"""


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class PairCoeff(unittest.TestCase):
    """examples/study/pair.lmp: the pair_coeff that LAMMPS executes (the echoed line) for
    each sample kind against the one written here from the material (MODEL.md 1), the
    stiffness factor 0.5 and the sample variables."""

    def expected(self, rpr, dry, poly):
        d, mur = D_MIN, 0.02
        if rpr:
            kn = 0.5 * KN_D * d
            words = ["normal", "linear", "kn", kn, "damping", 0.98, "friction", 0.3,
                     "rolling", mur * d, "k", 0.025 * kn * d ** 2,
                     "pivoting", mur * d, "k", 0.025 * kn * d ** 2]
        else:
            words = ["normal", "hertz", "E", 0.5 * E_GLASS, "nu", NU_GLASS, "damping", 0.98,
                     "friction", 0.3]
        if dry:
            return words + ["capillary", "none"]
        return words + ["capillary", "soulie" if poly else "maugis", "gamma", GAMMA, "theta", 0,
                        "volume", 1e-3 * d ** 3] + (["scaled", d / 2] if poly else
                                                    ["creation", 0])

    def test_each_kind(self):
        with tempfile.TemporaryDirectory() as tmp:
            script = os.path.join(tmp, "in.pair")
            with open(script, "w") as f:
                f.write(PAIR_INPUT.format(study=STUDY))
            for rpr in (0, 1):
                for dry in (0, 1):
                    for poly in (0, 1):
                        log = os.path.join(tmp, f"log.{rpr}{dry}{poly}")
                        wl.run(wl.command(LMP, script, {"rpr": rpr, "dry": dry, "poly": poly},
                                          log=log, screen="none"), cwd=tmp, env=ENV)
                        with open(log) as f:
                            executed = [l.split()[3:] for l in f
                                        if l.startswith("pair_coeff * * ") and "$" not in l]
                        want = self.expected(rpr, dry, poly)
                        label = f"rpr {rpr} dry {dry} poly {poly}: {executed}"
                        self.assertEqual(len(executed), 1, label)
                        got = executed[0]
                        self.assertEqual(len(got), len(want), label)
                        for g, w in zip(got, want):
                            if isinstance(w, str):
                                self.assertEqual(g, w, label)
                            else:
                                self.assertAlmostEqual(float(g), w, delta=1e-12 * abs(w),
                                                       msg=label)


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class KappaSchedule(unittest.TestCase):
    """--kappa on a polydisperse sample with d_max = 3 d_min (--var dratio=3): the factors
    from the 32 diameters of the specimen (diameters.lmp from the IDs, uniform_of_id) and
    the definitions, kappa_1 = (factor E~/max(P, P_unit))^(2/3) (Hertz) or factor K_N/(<d>
    max(P, P_unit)) (linear) equal to kappa at the largest P so far, P_unit = F_0/<d^2>,
    F_0 = pi Gamma <d> (theta = 0)."""
    KAPPA = 1000.0
    PEAKS = [10 ** (k / 4) for k in range(-12, 5)] + [10.0] * 16    # 1e-3 ... 10 and down

    def expected(self, linear):
        u = np.array([uniform_of_id(i) for i in range(1, 33)])
        d = D_MIN * (1 - u * (1 - 1 / 3 ** 2)) ** -0.5
        punit = math.pi * GAMMA * d.mean() / np.mean(d ** 2)
        if linear:
            unit = self.KAPPA * punit * d.mean() / (KN_D * D_MIN)
        else:
            unit = self.KAPPA ** 1.5 * punit / (E_GLASS / (1 - NU_GLASS ** 2))
        return [min(1.0, unit * max(p, 1.0)) for p in self.PEAKS], d

    def check(self, name, linear):
        want, d = self.expected(linear)
        got = show_factors([name, "--cells", "2", "--pmax", "10", "--kappa",
                            f"{self.KAPPA:g}", "--var", "dratio=3"])
        self.assertEqual(len(got), len(want))
        np.testing.assert_allclose(got, want, rtol=1e-5)        # --show prints %g
        # the moments of the law with d_max = 2 d_min (<d> = 4/3 d, <d^2> = 8/3 ln 2 d^2)
        # give another P_unit, by far more than the tolerance
        law2 = math.pi * GAMMA * (4 / 3) / ((8 / 3) * math.log(2) * D_MIN)
        punit = math.pi * GAMMA * d.mean() / np.mean(d ** 2)
        self.assertGreater(abs(law2 / punit - 1), 100 * 1e-5)

    def test_hertz(self):
        self.check("PoV1Vm3", linear=False)

    def test_linear(self):
        self.check("PoR2V1Vm3", linear=True)


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class ShortStudy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.base = os.path.join(cls.tmp.name, "whole")
        cls.done = run_driver(["F30V1Vm3", "--out", cls.base] + SHORT[:-1])    # with figures
        cls.dry = os.path.join(cls.tmp.name, "dry")
        cls.done_dry = run_driver(["F30V1Vm3", "--out", cls.dry, "--dry-at",
                                   "3.1622776601683795"] + SHORT)
        # oedometric: P* = 1, 1.78, 1, with --preset quick: the first stage compacts from
        # e = 2.33 to about 1.2 at I <= 1e-3, ~3e5 steps at E/100 (the physical stiffness
        # needs ten times more: its time step is ten times smaller)
        cls.oedo = os.path.join(cls.tmp.name, "oedo")
        cls.done_oedo = run_driver(["F30OV1Vm3", "--out", cls.oedo, "--preset", "quick"] +
                                   SHORT[:4] + ["--pmax", "1.7782794100389228"])

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_run_and_table(self):
        self.assertEqual(self.done.returncode, 0, self.done.stdout + self.done.stderr)
        lines = [l for l in self.done.stdout.splitlines() if l.startswith("stage ")]
        self.assertEqual(len(lines), 6)       # preparation and 5 stages, one line each
        for word in ("P*=", "e=", "z_c=", "steps=", "elapsed", "remaining"):
            self.assertIn(word, lines[-1])
        rows = check_table(self, self.base)
        self.assertEqual([r["branch"] for r in rows], ["loading"] * 3 + ["unloading"] * 2)
        np.testing.assert_allclose([float(r["P_star"]) for r in rows],
                                   [1, 10 ** 0.25, 10 ** 0.5, 10 ** 0.25, 1], rtol=1e-9)
        # --preset thesis (the default): the physical stiffness in every stage, the
        # preparation (stage 0) included: each pair_coeff that LAMMPS executed (the echoed
        # lines of the logs) has E = 70 GPa
        for n in range(0, 6):
            with open(os.path.join(self.base, "stages", f"{n:03d}.log")) as f:
                executed = [l.split() for l in f if l.startswith("pair_coeff") and "$" not in l]
            self.assertGreaterEqual(len(executed), 2 if n == 0 else 1, n)
            for words in executed:
                self.assertEqual(float(words[words.index("E") + 1]), E_GLASS, (n, words))
        e = [float(r["e"]) for r in rows]
        self.assertLess(e[2], e[0])
        for name in ("compression.png", "coordination.png"):
            self.assertTrue(os.path.exists(os.path.join(self.base, "figures", name)))
        with open(os.path.join(self.base, "prepare.csv")) as f:
            prep = next(csv.DictReader(f))
        self.assertEqual(prep["clusters"], "1")
        self.assertEqual(prep["equilibrium"], "1")
        self.assertAlmostEqual(float(prep["Phi"]), 0.30, places=9)

    def test_preparation_progress(self):
        # the preparation's phases are printed as they happen, before the preparation's own
        # stage line: the PREPARE and SETTLE lines of its LAMMPS log (and the scripts' step
        # limit warnings), in its order, each with the time elapsed and the steps so far
        self.assertEqual(self.done.returncode, 0, self.done.stdout + self.done.stderr)
        out = self.done.stdout.splitlines()
        first_stage = next(k for k, l in enumerate(out) if l.startswith("stage "))
        printed = [re.match(r"  prepare (\d+:\d\d:\d\d): (.*)  \[(\d+) steps", l)
                   for l in out[:first_stage] if l.startswith("  prepare ")]
        self.assertTrue(printed and all(printed), out[:first_stage])
        with open(os.path.join(self.base, "stages", "000.log")) as f:
            logged = [l.rstrip("\n") for l in f if l.startswith(("PREPARE ", "SETTLE "))]
        # (the log has LAMMPS' own warnings too: only the scripts' lines are compared)
        self.assertEqual([m.group(2) for m in printed
                          if m.group(2).startswith(("PREPARE ", "SETTLE "))], logged)
        self.assertTrue(any(l.startswith("PREPARE mixing") for l in logged))
        self.assertTrue(logged[-1].startswith("PREPARE done"))
        # the steps so far: the phases' steps as the log states them (mixing, 3a, 3b)
        steps = {}
        for line in logged:
            for phase in ("PREPARE mixing", "PREPARE aggregation 3a", "PREPARE aggregation 3b"):
                if line.startswith(phase):
                    steps[phase] = int(re.search(r"(\d+) steps", line).group(1))
        self.assertEqual(len(steps), 3)
        self.assertEqual(int(printed[-1].group(3)), sum(steps.values()))
        self.assertFalse(glob.glob(os.path.join(self.base, "stages", "*progress*")))

    def test_drying(self):
        self.assertEqual(self.done_dry.returncode, 0, self.done_dry.stdout + self.done_dry.stderr)
        rows = check_table(self, self.dry)
        self.assertEqual([r["dry"] for r in rows], ["0"] * 3 + ["1"] * 3)
        self.assertEqual([r["branch"] for r in rows], ["loading"] * 3 + ["unloading"] * 3)
        np.testing.assert_allclose([float(r["P_star"]) for r in rows],
                                   [1, 10 ** 0.25, 10 ** 0.5, 10 ** 0.5, 10 ** 0.25, 1],
                                   rtol=1e-9)
        wet, dry = rows[2], rows[3]
        self.assertLess(float(wet["p_cap_kPa"]), 0)      # capillary tension before drying
        self.assertEqual(float(dry["p_cap_kPa"]), 0)
        self.assertGreater(float(wet["z_d"]) + float(wet["z_c"]), float(dry["z_c"]) - 1e-12)
        # the wet states of the dry run are those of the plain run (same command up to there)
        base = read_table(os.path.join(self.base, "states.csv"))
        for a, b in zip(rows[:3], base[:3]):
            self.assertEqual(a["e"], b["e"])

    def test_oedometric(self):
        self.assertEqual(self.done_oedo.returncode, 0,
                         self.done_oedo.stdout + self.done_oedo.stderr)
        rows = check_table(self, self.oedo)
        self.assertEqual(len(rows), 3)
        with open(os.path.join(self.oedo, "prepare.csv")) as f:
            prep = next(csv.DictReader(f))
        for r in rows:
            self.assertEqual(r["oedometric"], "1")
            # lateral lengths fixed: those of the prepared cell
            self.assertEqual(float(r["Ly"]), float(prep["Ly"]))
            self.assertEqual(float(r["Lz"]), float(prep["Lz"]))
            k0 = (float(r["syy_kPa"]) + float(r["szz_kPa"])) / (2 * float(r["sxx_kPa"]))
            self.assertAlmostEqual(float(r["K0"]), k0, places=6)
        self.assertLess(float(rows[0]["Lx"]), float(prep["Lx"]))
        for name in modes.BY_LETTER["O"].figures:
            self.assertTrue(os.path.exists(os.path.join(self.oedo, "figures", f"{name}.png")))

    def test_oedometric_stage_budget(self):
        # a capped stage's step limit: --max-steps plus the steps the cap (the thesis': the
        # edge at most at imax sqrt(d Sigma/m) L^0) needs for the strain --stage-strain at
        # the stage's prescribed stress and first time step, computed here from the
        # specimen's scales and the time step the stage's log echoes
        self.assertEqual(self.done_oedo.returncode, 0,
                         self.done_oedo.stdout + self.done_oedo.stderr)
        with open(os.path.join(self.oedo, "scales.csv")) as f:
            sc = next(csv.DictReader(f))
        with open(os.path.join(self.oedo, "study.json")) as f:
            st = json.load(f)
        self.assertEqual((st["stage_strain"], st["imax"], st["cap"]), (0.2, 1e-3, "prescribed"))
        for n, row in enumerate(check_table(self, self.oedo), start=1):
            with open(os.path.join(self.oedo, "stages", f"{n:03d}.log")) as f:
                log = f.read()
            dt = float(re.findall(r"^timestep\s+([-+.eE0-9]+)$", log, re.M)[0])
            budget = int(re.search(r"^variable\s+stagemax equal (\d+)\+(\d+)$", log,
                                   re.M).group(2))
            sigma = float(row["P_star"]) * float(sc["P_unit"])
            speed = st["imax"] * math.sqrt(float(sc["d_mean"]) * sigma / float(sc["m_mean"]))
            # (ceil: within one step)
            self.assertAlmostEqual(budget, st["stage_strain"] / (speed * dt), delta=1.0)

    def test_oedometric_lateral_split(self):
        # K_0 and the split of the lateral stress sigma_22 in every state of the oedometric
        # study against the stress computed here from its dumps (pair forces, branch vectors,
        # per-atom virials, velocities) and the cell volume
        self.assertEqual(self.done_oedo.returncode, 0,
                         self.done_oedo.stdout + self.done_oedo.stderr)
        rows = check_lateral(self, self.oedo)
        self.assertEqual(len(rows), 3)
        # in these loaded states the capillary part of sigma_22 is tensile
        for r in rows:
            self.assertLess(float(r["yy_cap_kPa"]), 0)

    def test_resume_after_kill(self):
        self.assertEqual(self.done.returncode, 0)
        out = os.path.join(self.tmp.name, "killed")
        marker = os.path.join(out, "stages", "001.row.csv")
        # killed (the driver and its LAMMPS) while stage 2 runs
        kill_when(["F30V1Vm3", "--out", out] + SHORT, marker, 120)
        self.assertTrue(os.path.exists(marker))
        self.assertFalse(os.path.exists(os.path.join(out, "stages", "005.row.csv")))
        again = run_driver(["F30V1Vm3", "--out", out] + SHORT)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertNotIn("stage   1/5", again.stdout)        # stage 1 was not run again
        self.assertIn("stage   5/5", again.stdout)
        self.assertEqual(self.comparable(out), self.comparable(self.base))

    def test_resume_after_stop(self):
        out = os.path.join(self.tmp.name, "stopped")
        first = run_driver(["F30V1Vm3", "--out", out, "--stop-after", "3"] + SHORT)
        self.assertEqual(first.returncode, 0, first.stdout + first.stderr)
        self.assertIn("--stop-after", first.stdout)
        self.assertEqual(len(read_table(os.path.join(out, "states.csv"))), 2)
        again = run_driver(["F30V1Vm3", "--out", out] + SHORT)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertEqual(self.comparable(out), self.comparable(self.base))
        # a different command on the same folder is refused
        other = run_driver(["F30V1Vm3", "--out", out, "--tvisc", "1e-4"] + SHORT)
        self.assertEqual(other.returncode, 2)
        self.assertIn("other settings", other.stderr)
        self.assertIn("tvisc", other.stderr)
        # and so is a second driver on a folder in use (its lock held here)
        import fcntl
        with open(os.path.join(out, ".lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            busy = run_driver(["F30V1Vm3", "--out", out] + SHORT)
        self.assertEqual(busy.returncode, 2)
        self.assertIn("another wetgran_study.py is running", busy.stderr)

    def comparable(self, out):
        """The table without wall_s, and the final restart's size and dump."""
        rows = read_table(os.path.join(out, "states.csv"))
        for r in rows:
            r.pop("wall_s")
        with open(os.path.join(out, "stages", "005.grains.dump")) as f:
            dump = f.read()
        return rows, dump


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class Specimen(unittest.TestCase):
    def test_same_specimen_other_settings(self):
        # stage 0 of another folder, loaded with another damping time: the prepared state is
        # byte for byte that folder's, and the loading starts from it
        with tempfile.TemporaryDirectory() as tmp:
            first, second = os.path.join(tmp, "a"), os.path.join(tmp, "b")
            done = run_driver(["F30V1Vm3", "--out", first, "--stop-after", "1"] + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            done = run_driver(["F30V1Vm3", "--out", second, "--specimen", first, "--tvisc",
                               "5e-4", "--stop-after", "2"] + SHORT)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            for kind in ("restart", "row.csv"):
                with open(os.path.join(first, "stages", "000." + kind), "rb") as f:
                    a = f.read()
                with open(os.path.join(second, "stages", "000." + kind), "rb") as f:
                    b = f.read()
                self.assertEqual(a, b, kind)
            self.assertTrue(os.path.exists(os.path.join(second, "stages", "001.row.csv")))
            done = run_driver(["F30V1Vm3", "--out", os.path.join(tmp, "c"), "--specimen", first,
                               "--seed", "2"] + SHORT)
            self.assertNotEqual(done.returncode, 0)
            self.assertIn("seed is 1, this study has 2", done.stdout + done.stderr)


# one prepared specimen loaded both ways: the preparation is not under test, so quick
QUICK = ["--cells", "2", "--pmax", "1e-3", "--preset", "quick", "--no-figures"]


def restart_grains(restart, out):
    """The grains of a restart file as LAMMPS reads them (the IDs, radii, positions and
    velocities a stage starts from), written by LAMMPS itself at full precision."""
    script = ("read_restart ${r}\nwrite_dump all custom ${o} id radius x y z vx vy vz "
              "modify sort id format float %.17g\n")
    r = subprocess.run([LMP, "-log", "none", "-screen", "none", "-var", "r", restart,
                        "-var", "o", out], input=script, text=True, capture_output=True,
                       env=ENV, timeout=60)
    if r.returncode:
        raise AssertionError(f"lmp could not read {restart}: {r.stdout}{r.stderr}")
    with open(out, "rb") as f:
        return f.read()


@unittest.skipUnless(HAVE_LMP, "WETGRAN_LMP (build/lmp) not given")
class TwoLoadings(unittest.TestCase):
    """One prepared specimen loaded isotropically (F30V1Vm3) and oedometrically (F30OV1Vm3:
    --specimen of the isotropic folder, the sample differing only in the mode letter), as
    the thesis does (4.2); a preparation that differs in any variable is refused."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.iso = os.path.join(cls.tmp.name, "iso")
        done = run_driver(["F30V1Vm3", "--out", cls.iso] + QUICK)
        if done.returncode:
            raise AssertionError(done.stdout + done.stderr)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_both_loadings_start_from_the_same_grains(self):
        oedo = os.path.join(self.tmp.name, "oedo")
        done = run_driver(["F30OV1Vm3", "--out", oedo, "--specimen", self.iso] + QUICK)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertIn(f"prepared specimen: that of F30V1Vm3 in {self.iso}", done.stdout)
        # the oedometric run did not prepare: its stage 0 is the isotropic folder's
        self.assertNotIn("PREPARE", done.stdout)
        for kind in ("restart", "grains.dump", "pairs.dump", "log", "row.csv"):
            with open(os.path.join(self.iso, "stages", "000." + kind), "rb") as f:
                a = f.read()
            with open(os.path.join(oedo, "stages", "000." + kind), "rb") as f:
                b = f.read()
            self.assertEqual(a, b, kind)
        for name in ("scales.csv", "prepare.csv"):
            with open(os.path.join(self.iso, name)) as f, \
                    open(os.path.join(oedo, name)) as g:
                self.assertEqual(f.read(), g.read(), name)
        # the first stage of each starts from its own stage 0 restart, and LAMMPS reads the
        # same grains from both (ids, radii, positions, velocities to the last bit)
        grains = []
        for folder in (self.iso, oedo):
            with open(os.path.join(folder, "stages", "001.log")) as f:
                self.assertIn("read_restart    " + os.path.join(folder, "stages",
                                                                 "000.restart"), f.read())
            grains.append(restart_grains(os.path.join(folder, "stages", "000.restart"),
                                         os.path.join(folder, "start.dump")))
        self.assertEqual(grains[0], grains[1])
        self.assertGreater(grains[0].count(b"\n"), 32)
        # and they were loaded otherwise
        iso, oed = (read_table(os.path.join(d, "states.csv"))[0] for d in (self.iso, oedo))
        self.assertEqual((iso["oedometric"], oed["oedometric"]), ("0", "1"))
        prepared = read_table(os.path.join(oedo, "prepare.csv"))[0]
        self.assertEqual(float(oed["Ly"]), float(prepared["Ly"]))
        self.assertNotEqual(float(iso["Ly"]), float(prepared["Ly"]))

    def test_another_preparation_is_refused(self):
        for extra, variables in ((["--prep-quench", "1000"], ["quench (--prep-quench)"]),
                                 (["--var", "vmix=0.5"], ["vmix (--var)"]),
                                 # --tspin follows --tvisc
                                 (["--tvisc", "5e-4"], ["tspin (--tspin)", "tvisc (--tvisc)"]),
                                 (["--np", "2", "--oversubscribe"], ["np (MPI ranks)"]),
                                 (["--prep-soft", "0.001"], ["efac"])):
            out = os.path.join(self.tmp.name, "refused")
            done = run_driver(["F30OV1Vm3", "--out", out, "--specimen", self.iso] + QUICK
                              + extra)
            self.assertEqual(done.returncode, 2, done.stdout + done.stderr)
            self.assertIn("the specimen of F30V1Vm3 was prepared otherwise than F30OV1Vm3",
                          done.stderr)
            # one line per differing variable, and nothing left behind
            lines = [l for l in done.stderr.splitlines() if " there, " in l]
            self.assertEqual(len(lines), len(variables), done.stderr)
            for line, variable in zip(lines, variables):
                self.assertTrue(line.startswith("  " + variable), line)
            self.assertFalse(os.path.exists(os.path.join(out, "study.json")))
        # a stage setting that in.prepare does not see is no difference
        done = run_driver(["F30OV1Vm3", "--out", os.path.join(self.tmp.name, "mfac"),
                           "--specimen", self.iso, "--mfac", "0.1"] + QUICK)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        # a sample that differs in more than the mode, and another seed
        for sample, extra, message in (
                ("F30OV2Vm3", [], "sample is 'F30V1Vm3', this study has 'F30OV2Vm3'"),
                ("F30OV1Vm3", ["--seed", "2"], "seed is 1, this study has 2")):
            done = run_driver([sample, "--out", os.path.join(self.tmp.name, "other"),
                               "--specimen", self.iso] + QUICK + extra)
            self.assertEqual(done.returncode, 2, done.stdout + done.stderr)
            self.assertIn(message, done.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
