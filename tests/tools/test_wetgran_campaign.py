#!/usr/bin/python3
"""tools/wetgran_campaign.py, campaigns/Snakefile and tools/wetgran_series.py.

Without LAMMPS: the shipped campaign files (their runs counted here from the files' text;
the mode twins that share a preparation, and the estimate counting it once),
bad campaign files (each refused with a message naming what is wrong), a folder refusing a
campaign of other settings, Snakemake's dry run listing exactly the expected runs, and the
series figures drawn from tables written here (means, standard errors, the end of Regime I
and lambda known by construction), P(N_c) and the F_N densities by kind drawn from dumps
written here at some of their states (equal to counts made here from the dumps' text).

With WETGRAN_LMP (build/lmp): the `smoke` campaign end to end on 2 cores (every run done,
each sample's ensemble equal to a numpy aggregation of its specimens' tables, P(N_c) and
the F_N densities by kind equal to counts made here from the dumps, a rerun that
recomputes nothing; the iso-oedo pair sharing one preparation per seed: F30OV1Vm3's stage 0
is F30V1Vm3's byte for byte, LAMMPS ran in.prepare 4 times for the 6 runs, and F30OV1Vm3
prepared on its own gives the same specimen and table); a campaign killed (kill -9 of
everything it started) after its first finished run and started again: the finished run
untouched, the others resumed, the tables equal to those of the uninterrupted campaign; a
run that fails and a run that hits its step limit: the campaign goes on, lists both, and a
rerun redoes only the failed run."""

import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

SOURCE = os.environ.get("WETGRAN_SOURCE_DIR",
                        os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
TOOLS = os.path.join(SOURCE, "tools")
CAMPAIGN = os.path.join(TOOLS, "wetgran_campaign.py")
sys.path.insert(0, os.path.join(SOURCE, "python"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from wetgran import campaign as wc  # noqa: E402
from wetgran import series as wsr  # noqa: E402
from png_checks import png_ok  # noqa: E402

LMP = os.environ.get("WETGRAN_LMP", "")
HAVE_LMP = bool(LMP) and os.path.exists(LMP)
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
ENV.pop("LAMMPS_PLUGIN_PATH", None)
if HAVE_LMP:
    ENV["WETGRAN_LMP"] = LMP
HAVE_SNAKEMAKE = shutil.which("snakemake") is not None
SMOKE_RUNS = {(x, k) for x in ("F30V1Vm3", "F30V2Vm3", "F30OV1Vm3") for k in (1, 2)}


def campaign_cli(*args, timeout=900):
    return subprocess.run([sys.executable, CAMPAIGN, *args], env=ENV, capture_output=True,
                          text=True, timeout=timeout)


def write_yaml(folder, text):
    path = os.path.join(folder, "c.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


GOOD = """name: t
N: 32
specimens: 2
options: {pmax: 0.01}
series:
  a: {title: t, parameter: v0, samples: [F30V1Vm3, F30V2Vm3]}
"""


def read(path):
    with open(path) as f:
        return f.read()


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def without_wall(table):
    return [{k: v for k, v in r.items() if k != "wall_s"} for r in table]


class CampaignFiles(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="wetgran-campaign-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_shipped_campaigns_list_their_runs(self):
        for name in ("smoke", "thesis-ch3", "thesis-ch4"):
            with open(os.path.join(SOURCE, "campaigns", f"{name}.yaml")) as f:
                text = f.read()
            # samples counted from the file's text: every sample name once
            names = set(re.findall(r"\b(?:F\d\d|Po)O?(?:R\d)?V\d+Vm\d+\b", text))
            specimens = int(re.search(r"^specimens:\s*(\d+)", text, re.M).group(1))
            c = wc.load(name)
            self.assertEqual(set(c.samples), names, name)
            self.assertEqual(len(c.runs()), len(names) * specimens, name)
        # SCENES.md 3 isotropic series: 6 + 6 + 10 + 6 + 6 + 6 + 4 samples, 40 distinct
        self.assertEqual(len(wc.load("thesis-ch3").samples), 40)
        self.assertEqual(len(wc.load("thesis-ch4").samples), 10)
        # mono- against polydisperse (thesis Fig. 3.33): a series of two categories
        mono_poly = wc.load("thesis-ch3").series["mono-poly"]
        self.assertEqual([wsr.parameter_value(x, mono_poly["parameter"])
                          for x in mono_poly["samples"]], ["monodisperse", "polydisperse"])
        c = wc.load("thesis-ch3", N=108, specimens=3, ranks=1, pmax=10, series="phi0,meniscus")
        # 6 + 10 samples, F30V1Vm3 in both series
        self.assertEqual((c.N, c.specimens, c.ranks, len(c.runs())), (108, 3, 1, 45))
        argv = c.study_argv("F30V1Vm3", 2, "X")
        self.assertEqual(float(argv[argv.index("--pmax") + 1]), 10.0)
        self.assertEqual(argv[argv.index("--dumps") + 1], "0.001,0.01,0.1,1,10")

    def test_mode_twins_share_their_preparation(self):
        # smoke: F30V1Vm3 and F30OV1Vm3 differ only in the mode: one preparation per seed
        c = wc.load("smoke")
        self.assertEqual([c.specimen_source(x) for x in c.samples], [None, None, "F30V1Vm3"])
        self.assertEqual(c.shared_preparations(), {"F30V1Vm3": ["F30OV1Vm3"]})
        self.assertEqual(c.run_inputs("F30OV1Vm3", 2), ["runs/F30V1Vm3/seed2/prepared.json"])
        self.assertEqual(c.run_inputs("F30V1Vm3", 2), ["runs/F30V1Vm3/seed2/prepared.json"])
        self.assertEqual(c.run_inputs("F30V2Vm3", 2), [])
        argv = c.run_argv("OUT", "F30OV1Vm3", 2)
        self.assertEqual(argv[argv.index("--specimen") + 1], wc.run_dir("OUT", "F30V1Vm3", 2))
        self.assertNotIn("--specimen", c.run_argv("OUT", "F30V1Vm3", 2))
        # the estimate counts the shared preparation once
        rates = dict(wc.RATES, source="test")
        total, lines = wc.estimate(c, rates)
        hours = lambda steps: steps * 32 / rates["grain_steps_per_core_s"] / 3600  # noqa
        stages = {x: c.stages(x) * rates["stage_steps"] for x in c.samples}
        prep = rates["preparation_steps"]
        self.assertAlmostEqual(wc.preparation_hours(c, rates, "F30V1Vm3"), hours(prep))
        self.assertAlmostEqual(wc.run_hours(c, rates, "F30OV1Vm3"), hours(stages["F30OV1Vm3"]))
        self.assertAlmostEqual(wc.run_hours(c, rates, "F30V1Vm3"),
                               hours(prep + stages["F30V1Vm3"]))
        # 2 seeds x (3 samples' stages + 2 preparations, not 3)
        self.assertAlmostEqual(total, 2 * hours(sum(stages.values()) + 2 * prep))
        self.assertIn("shared preparations: 2 (F30OV1Vm3 loads the specimens of F30V1Vm3",
                      "\n".join(lines))
        # thesis-ch4: the iso-oedo pair, 8 seeds; thesis-ch3: no oedometric sample
        c = wc.load("thesis-ch4")
        self.assertEqual(c.shared_preparations(), {"F30V1Vm3": ["F30OV1Vm3"]})
        self.assertIn("shared preparations: 8", "\n".join(wc.estimate(c)[1]))
        self.assertEqual(wc.load("thesis-ch3").shared_preparations(), {})
        # the isotropic twin prepares whatever the order; another agitation is no twin
        c = wc.load(write_yaml(self.tmp, GOOD.replace(
            "parameter: v0, samples: [F30V1Vm3, F30V2Vm3]",
            "parameter: mode, samples: [F30OV2Vm3, F30V2Vm3]}\n"
            "  b: {title: t, parameter: v0, samples: [F30OV1Vm3, F30OV2Vm3]")))
        self.assertEqual(c.shared_preparations(), {"F30V2Vm3": ["F30OV2Vm3"]})
        self.assertIsNone(c.specimen_source("F30OV1Vm3"))

    def test_mode_options_reach_their_mode_only(self):
        # a campaign's options are those of every run: the oedometric cap's options go to the
        # oedometric runs only (an isotropic run refuses them), the others to every run
        c = wc.load(write_yaml(self.tmp, GOOD.replace(
            "parameter: v0, samples: [F30V1Vm3, F30V2Vm3]",
            "parameter: mode, samples: [F30V1Vm3, F30OV1Vm3]").replace(
            "pmax: 0.01", "pmax: 0.01, imax: 0.01, cap: measured, max-steps: 300000")))
        iso, oedo = (c.run_argv("OUT", x, 1) for x in ("F30V1Vm3", "F30OV1Vm3"))
        for flag in ("--imax", "--cap"):
            self.assertNotIn(flag, iso)
        self.assertEqual((oedo[oedo.index("--imax") + 1], oedo[oedo.index("--cap") + 1]),
                         ("0.01", "measured"))
        for argv in (iso, oedo):
            self.assertEqual(argv[argv.index("--max-steps") + 1], "300000")

    def check_bad(self, text, *fragments):
        with self.assertRaises(wc.CampaignError) as ctx:
            wc.load(write_yaml(self.tmp, text))
        for fragment in fragments:
            self.assertIn(fragment, str(ctx.exception))

    def test_bad_files(self):
        self.check_bad(GOOD.replace("specimens:", "specimen:"), "unknown key 'specimen'",
                       "did you mean 'specimens'")
        self.check_bad(GOOD.replace("F30V2Vm3", "F30V7Vm3"), "series 'a'", "F30V7Vm3",
                       "agitation levels are V1 ... V6")
        self.check_bad(GOOD.replace("parameter: v0", "parameter: v00"), "parameter 'v00'",
                       "did you mean 'v0'")
        self.check_bad(GOOD.replace("pmax", "pmx"), "'pmx' is not an option",
                       "did you mean 'pmax'")
        self.check_bad(GOOD.replace("pmax: 0.01", "seed: 3"), "'seed' is set by the campaign")
        self.check_bad(GOOD.replace("N: 32", "N: 100"), "N = 100 must be 4 n^3")
        self.check_bad(GOOD.replace("F30V2Vm3", "F30V1Vm3"), "two samples with the same v0")
        self.check_bad(GOOD.replace("pmax: 0.01", "pmax: 0.02"),
                       "runs of F30V1Vm3 would fail", "not on the stage grid")
        self.check_bad(GOOD.replace("specimens: 2", "specimens: 0"), "specimens must be a "
                       "positive integer")
        self.check_bad(GOOD + "  b: [1, 2\n", "not valid YAML")
        self.check_bad("name: t\n", "missing key 'N'")
        with self.assertRaises(wc.CampaignError) as ctx:
            wc.load("thesis-ch5")
        self.assertIn("unknown campaign 'thesis-ch5'", str(ctx.exception))
        self.assertIn("did you mean 'thesis-ch4'", str(ctx.exception))
        with self.assertRaises(wc.CampaignError) as ctx:
            wc.load("smoke", series="agitaton")
        self.assertIn("no series 'agitaton'", str(ctx.exception))
        r = campaign_cli("check", write_yaml(self.tmp, GOOD.replace("N: 32", "N: 33")))
        self.assertEqual(r.returncode, 2)
        self.assertIn("N = 33 must be 4 n^3", r.stderr)

    def test_folder_keeps_its_settings(self):
        out = os.path.join(self.tmp, "out")
        wc.claim(wc.load(write_yaml(self.tmp, GOOD)), out)
        # more specimens and another series: the same campaign, grown
        wc.claim(wc.load(write_yaml(self.tmp, GOOD.replace("specimens: 2", "specimens: 3"))),
                 out)
        with self.assertRaises(wc.CampaignError) as ctx:
            wc.claim(wc.load(write_yaml(self.tmp, GOOD.replace("N: 32", "N: 108"))), out)
        self.assertIn("N: 32 there, 108 here", str(ctx.exception))

    def test_threads_per_rank(self):
        # ranks x threads cores per run: Snakemake's count here, MPI tasks of T CPUs on Slurm,
        # --threads T for every run, the core-hours of a run over all its cores
        c = wc.load(write_yaml(self.tmp, GOOD + "ranks: 2\nthreads: 3\n"))
        self.assertEqual((c.cores("local"), c.cores("slurm")), (6, 1))
        self.assertEqual((c.resources("slurm")["tasks"], c.resources("slurm")["cpus_per_task"]),
                         (2, 3))
        argv = c.run_argv("OUT", "F30V1Vm3", 1)
        self.assertEqual(argv[argv.index("--np") + 1], "2")
        self.assertEqual(argv[argv.index("--threads") + 1], "3")
        one = wc.load(write_yaml(self.tmp, GOOD))
        self.assertNotIn("--threads", one.run_argv("OUT", "F30V1Vm3", 1))
        self.assertNotIn("cpus_per_task", one.resources("slurm"))
        run = os.path.join(self.tmp, "run")
        os.makedirs(run)
        with open(os.path.join(run, "states.csv"), "w") as f:
            f.write("steps,wall_s\n100,1800\n")
        self.assertAlmostEqual(wc.run_cost(run, c.cores_per_run)["core_hours"], 3.0)
        # a folder written before the key existed resumes with one thread, not with two
        out = os.path.join(self.tmp, "out")
        wc.claim(one, out)
        with open(os.path.join(out, "campaign.json")) as f:
            stored = json.load(f)
        del stored["threads"]
        with open(os.path.join(out, "campaign.json"), "w") as f:
            json.dump(stored, f)
        wc.claim(one, out)
        with self.assertRaises(wc.CampaignError) as ctx:
            wc.claim(wc.load(write_yaml(self.tmp, GOOD + "threads: 2\n")), out)
        self.assertIn("threads: 1 there, 2 here", str(ctx.exception))
        self.check_bad(GOOD + "threads: 0\n", "threads must be a positive integer")

    @unittest.skipUnless(HAVE_SNAKEMAKE, "snakemake not installed (tools/install-deps.sh)")
    def test_dry_run_lists_exactly_the_runs(self):
        out = os.path.join(self.tmp, "out")
        r = campaign_cli("run", "smoke", "--out", out, "--dry-run", timeout=300)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        jobs = dry_run_specimens(r.stdout)
        self.assertEqual(jobs, SMOKE_RUNS)
        # one preparation job per seed of the iso-oedo pair, none of its own for F30OV1Vm3
        self.assertEqual(dry_run_specimens(r.stdout, "prepare"),
                         {("F30V1Vm3", 1), ("F30V1Vm3", 2)})
        self.assertEqual(len(re.findall(r"^(?:local)?rule ensemble:", r.stdout, re.M)), 3)
        self.assertEqual(len(re.findall(r"^(?:local)?rule series:", r.stdout, re.M)), 2)
        # a run already complete is not listed again
        done = wc.run_dir(out, "F30V2Vm3", 2)
        os.makedirs(done)
        with open(os.path.join(done, "run.json"), "w") as f:
            f.write("{}\n")
        r = campaign_cli("run", "smoke", "--out", out, "--dry-run", timeout=300)
        self.assertEqual(dry_run_specimens(r.stdout), SMOKE_RUNS - {("F30V2Vm3", 2)})


def dry_run_specimens(text, rule="specimen"):
    """(sample, seed) of the specimen (or RULE) jobs of a Snakemake dry run's output."""
    jobs = set()
    for block in re.split(r"\n(?=rule \w+:)", text):
        if block.startswith(f"rule {rule}:"):
            m = re.search(r"wildcards: sample=(\w+), seed=(\d+)", block)
            jobs.add((m.group(1), int(m.group(2))))
    return jobs


STATE_COLUMNS = ["state", "branch", "P_star", "sigma1_star", "sigma_m_star", "e", "z_c",
                 "z_d", "K0", "equilibrium", "steps", "wall_s"]


class SeriesFigures(unittest.TestCase):
    """Series tables and figures from specimens written here with known values."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="wetgran-series-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_means_bands_and_parameters(self):
        text = GOOD.replace("specimens: 2", "specimens: 3").replace("pmax: 0.01", "pmax: 1e4")
        campaign = wc.load(write_yaml(self.tmp, text))
        out = os.path.join(self.tmp, "out")
        wc.claim(campaign, out)
        ks = list(range(-12, 17)) + list(range(15, -13, -1))
        expected = {}
        for c, sample in enumerate(campaign.series["a"]["samples"]):
            for seed in campaign.seeds:
                # e = e0 up to P_I = 10^(k_end/4) < 0.04, then e0 - lam ln(P*/P_I): Regime
                # I ends at P_I, the slope of e against ln P* over the fit range is lam
                lam, k_end, e0 = 0.2 + 0.05 * seed + 0.1 * c, -10 + seed + c, 2.3 - 0.01 * seed
                p_end = 10 ** (k_end / 4)
                table, emin = [], None
                for n, k in enumerate(ks, start=1):
                    p = 10 ** (k / 4)
                    branch = "loading" if n <= 29 else "unloading"
                    e = e0 - lam * max(0.0, math.log(p / p_end))
                    if branch == "unloading":
                        e = emin
                    emin = e if emin is None else min(emin, e)
                    table.append({"state": n, "branch": branch, "P_star": f"{p:.10g}",
                                  "sigma1_star": p, "sigma_m_star": p, "e": repr(e),
                                  "z_c": 4 + 0.1 * seed, "z_d": 2 - 0.1 * c, "K0": "",
                                  "equilibrium": 1, "steps": 1000, "wall_s": 1})
                    expected.setdefault((sample, n), []).append(e)
                d = wc.run_dir(out, sample, seed)
                os.makedirs(d)
                with open(os.path.join(d, "states.csv"), "w", newline="") as f:
                    w = csv.DictWriter(f, STATE_COLUMNS)
                    w.writeheader()
                    w.writerows(table)
                with open(os.path.join(d, "prepare.csv"), "w") as f:
                    f.write(f"state,e,z_c,steps,wall_s\n0,{e0!r},3.9,1000,1\n")
                expected.setdefault((sample, "lam"), []).append(lam)
                expected.setdefault((sample, "end"), []).append(p_end)
            wsr.ensemble(out, sample)
        wsr.draw(out, campaign, "a")
        folder = os.path.join(out, "series", "a")
        for name in ("compression", "coordination", "parameters", "pnc", "forces",
                     "forces-mean"):
            png_ok(self, os.path.join(folder, f"{name}.png"), 300000)
        drawn = rows(os.path.join(folder, "compression.csv"))
        self.assertEqual(len(drawn), 2 * len(ks))
        for r in drawn:
            sample = r["sample"]
            n = [k for k in range(1, len(ks) + 1)
                 if abs(10 ** (ks[k - 1] / 4) / float(r["P_star"]) - 1) < 1e-6
                 and (k <= 29) == (r["branch"] == "loading")][0]
            v = np.array(expected[(sample, n)])
            self.assertAlmostEqual(float(r["mean"]), v.mean(), places=9)
            self.assertAlmostEqual(float(r["se"] or 0), v.std(ddof=1) / math.sqrt(3), places=9)
        table = {r["sample"]: r for r in rows(os.path.join(folder, "series.csv"))}
        for sample in campaign.series["a"]["samples"]:
            lam = np.array(expected[(sample, "lam")])
            end = np.array(expected[(sample, "end")])
            r = table[sample]
            self.assertAlmostEqual(float(r["lambda_mean"]), lam.mean(), places=6)
            self.assertAlmostEqual(float(r["lambda_se"]), lam.std(ddof=1) / math.sqrt(3), 6)
            # Regime I ends at P_I: the next grid state is lam ln(10)/4 > 0.02 lower
            self.assertAlmostEqual(float(r["P_star_regime_I_end_mean"]), end.mean(), places=9)
            self.assertAlmostEqual(float(r["P_star_regime_I_end_se"]),
                                   end.std(ddof=1) / math.sqrt(3), places=9)
            self.assertEqual(r["specimens"], "3")
        for name in ("pnc", "forces", "forces-mean"):     # no dumps: nothing drawn
            self.assertFalse(rows(os.path.join(folder, f"{name}.csv")), name)
        # the rates of these runs: 1000 steps and 1 s for the preparation and each of the
        # 57 stages of 32 grains, 1 rank: 32000 grain-steps per core-second
        rates = wc.measured_rates(out)
        self.assertAlmostEqual(rates["grain_steps_per_core_s"], 32000.0)
        self.assertEqual((rates["preparation_steps"], rates["stage_steps"]), (1000, 1000))
        self.assertEqual(list(rates["classes"]), ["Hertz isotropic"])
        total, _ = wc.estimate(campaign, rates)
        self.assertAlmostEqual(total, 6 * 58 * 1000 * 32 / 32000 / 3600)

    def test_distributions_from_dumps_written_here(self):
        """P(N_c) and the F_N densities by kind at the dumped states of runs written here:
        dumps at P* = 1e-3, 1e-1, 10 and the largest P* = 100 (none at 1e-2 and 1), with
        zero-force contacts and distant pairs without a bridge (neither of a kind drawn)."""
        campaign = wc.load(write_yaml(self.tmp, GOOD.replace("pmax: 0.01", "pmax: 100")))
        out = os.path.join(self.tmp, "out")
        wc.claim(campaign, out)
        loading = [10 ** (k / 4) for k in range(-12, 9)]
        dumped = {1e-3: 1, 1e-1: 9, 10.0: 17, 100.0: 21}    # P* -> state
        rng = np.random.default_rng(7)
        for c, sample in enumerate(campaign.series["a"]["samples"]):
            for seed in campaign.seeds:
                d = wc.run_dir(out, sample, seed)
                os.makedirs(os.path.join(d, "stages"))
                table = [{"state": n, "branch": "loading", "P_star": f"{p:.10g}",
                          "sigma1_star": p, "sigma_m_star": p, "e": 2.0, "z_c": 4,
                          "z_d": 1, "K0": "", "equilibrium": 1, "steps": 1000, "wall_s": 1}
                         for n, p in enumerate(loading, start=1)]
                with open(os.path.join(d, "states.csv"), "w", newline="") as f:
                    w = csv.DictWriter(f, STATE_COLUMNS)
                    w.writeheader()
                    w.writerows(table)
                with open(os.path.join(d, "scales.csv"), "w") as f:
                    f.write(f"F0,N\n{2.5e-5 * (1 + 0.1 * seed)!r},24\n")
                for p, n in dumped.items():
                    write_dumps(os.path.join(d, "stages", f"{n:03d}"), rng, 24 + 4 * c,
                                40 + 10 * seed, p)
        folder = os.path.join(self.tmp, "figures")
        os.makedirs(folder)
        series = campaign.series["a"]
        wsr.distributions(out, campaign, series, folder)
        for name in ("pnc", "forces", "forces-mean"):
            png_ok(self, os.path.join(folder, f"{name}.png"), 300000)
        check_distributions(self, folder, out, series["samples"], campaign.seeds,
                            {1e-3, 1e-1, 10.0}, {1e-3, 1e-1, 10.0, 100.0})


@unittest.skipUnless(HAVE_LMP and HAVE_SNAKEMAKE, "needs WETGRAN_LMP and snakemake")
class SmokeCampaign(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="wetgran-smoke-")
        cls.out = os.path.join(cls.tmp, "smoke")
        start = time.time()
        cls.result = campaign_cli("run", "smoke", "--out", cls.out, "--cores", "2")
        cls.wall = time.time() - start
        # every test reads this campaign (the rerun of test_rerun_recomputes_nothing leaves it
        # as it is, or fails): none depends on another having run before it
        if cls.result.returncode != 0:
            shutil.rmtree(cls.tmp, ignore_errors=True)
            raise AssertionError("the smoke campaign failed:\n" + cls.result.stdout
                                 + cls.result.stderr)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_run_and_its_ensemble(self):
        r = self.result
        done = [l for l in r.stdout.splitlines() if l.startswith("done ")]
        self.assertEqual(len(done), 6, r.stdout)
        self.assertIn("6 done, 0 running, 0 failed, 0 left", r.stdout)
        for sample in ("F30V1Vm3", "F30V2Vm3", "F30OV1Vm3"):
            tables = [rows(os.path.join(wc.run_dir(self.out, sample, k), "states.csv"))
                      for k in (1, 2)]
            ens = rows(os.path.join(self.out, "runs", sample, "ensemble.csv"))
            self.assertEqual(len(ens), len(tables[0]))
            for n, row in enumerate(ens):
                e = np.array([float(t[n]["e"]) for t in tables if t[n]["equilibrium"] == "1"])
                self.assertEqual(int(row["n_eq"]), len(e))
                self.assertAlmostEqual(float(row["e_mean"]), e.mean(), places=9)
                if len(e) == 2:
                    self.assertAlmostEqual(float(row["e_se"]), abs(e[0] - e[1]) / 2, places=9)
        for name in ("agitation", "iso-oedo"):
            self.assertTrue(os.path.exists(os.path.join(self.out, "series", name,
                                                        "series.csv")))
        png_ok(self, os.path.join(self.out, "series", "agitation", "slices.png"), 400000)
        png_ok(self, os.path.join(self.out, "series", "iso-oedo", "k0.png"), 300000)

    def test_pnc_counted_from_the_dumps(self):
        # the runs end at P* (sigma_1*) = 1e-2: P(N_c) at 1e-3 only (not 1e-1, 10), the
        # force densities at 1e-3 and 1e-2 (the largest P*, drawn once)
        for name in ("agitation", "iso-oedo"):
            samples = wc.from_folder(self.out).series[name]["samples"]
            for sample in samples:
                for k in (1, 2):
                    first = rows(os.path.join(wc.run_dir(self.out, sample, k), "states.csv"))[0]
                    self.assertEqual((float(first["P_star"]), first["state"]), (1e-3, "1"))
            check_distributions(self, os.path.join(self.out, "series", name), self.out,
                                samples, (1, 2), {1e-3}, {1e-3, 1e-2})

    def test_iso_oedo_share_their_preparations(self):
        r = self.result
        for k in (1, 2):
            iso, oedo = (wc.run_dir(self.out, x, k) for x in ("F30V1Vm3", "F30OV1Vm3"))
            self.assertIn(f"prepared F30V1Vm3 seed {k} (also for F30OV1Vm3)", r.stdout)
            # the oedometric run's stage 0 is the isotropic run's, copied byte for byte: its
            # LAMMPS log wrote the restart file into the isotropic run's folder
            # (the campaign dumps no prepared state: --dumps without 0)
            for kind in ("restart", "row.csv", "log"):
                self.assertEqual(read_bytes(os.path.join(iso, "stages", "000." + kind)),
                                 read_bytes(os.path.join(oedo, "stages", "000." + kind)), kind)
            self.assertFalse(os.path.exists(os.path.join(oedo, "stages", "000.grains.dump")))
            self.assertIn(os.path.join(iso, "stages", "000.restart.tmp"),
                          read(os.path.join(oedo, "stages", "000.log")))
            with open(os.path.join(oedo, "study.json")) as f:
                self.assertEqual(json.load(f)["specimen"], iso)
            record = json.loads(read(os.path.join(oedo, "run.json")))
            self.assertEqual((record["preparation_steps"], record["adopted"]), (0, iso))
            self.assertGreater(json.loads(read(os.path.join(iso, "run.json")))[
                "preparation_steps"], 0)
        # LAMMPS ran in.prepare 4 times for 6 runs: F30V1Vm3's 2 (rule prepare), F30V2Vm3's 2
        logs = os.path.join(self.out, "logs")
        prepared = sorted(f for f in os.listdir(logs) if "PREPARE done" in read(
            os.path.join(logs, f)))
        self.assertEqual(prepared, ["F30V1Vm3-seed1-prepare.log", "F30V1Vm3-seed2-prepare.log",
                                    "F30V2Vm3-seed1.log", "F30V2Vm3-seed2.log"])
        # the measured rates count 4 preparations; the estimate of the folder's campaign
        # counts the shared ones once
        self.assertIn("4 preparations", wc.measured_rates(self.out)["source"])
        est = campaign_cli("estimate", "smoke", "--rates", self.out)
        self.assertIn("shared preparations: 2", est.stdout)
        # the same seed prepares the same specimen: F30OV1Vm3 seed 1 prepared on its own
        # gives the same stage 0 and the same table
        c = wc.from_folder(self.out)
        alone = os.path.join(self.tmp, "alone")
        done = subprocess.run([sys.executable, os.path.join(TOOLS, "wetgran_study.py")]
                              + c.study_argv("F30OV1Vm3", 1, alone), env=ENV,
                              capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertIn("PREPARE done", done.stdout)
        shared = wc.run_dir(self.out, "F30OV1Vm3", 1)
        self.assertEqual(read_bytes(os.path.join(alone, "stages", "000.restart")),
                         read_bytes(os.path.join(shared, "stages", "000.restart")))
        self.assertEqual(without_wall(rows(os.path.join(alone, "states.csv"))),
                         without_wall(rows(os.path.join(shared, "states.csv"))))

    def test_rerun_recomputes_nothing(self):
        marks = {run: os.stat(os.path.join(wc.run_dir(self.out, *run), "run.json")).st_mtime_ns
                 for run in SMOKE_RUNS}
        marks.update({("prepared", k): os.stat(os.path.join(wc.run_dir(
            self.out, "F30V1Vm3", k), "prepared.json")).st_mtime_ns for k in (1, 2)})
        with open(os.path.join(self.out, "progress.log")) as f:
            lines = f.read()
        r = campaign_cli("run", "smoke", "--out", self.out, "--cores", "2")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertNotIn("done ", r.stdout)
        for run, mtime in marks.items():
            path = (os.path.join(wc.run_dir(self.out, "F30V1Vm3", run[1]), "prepared.json")
                    if run[0] == "prepared" else os.path.join(wc.run_dir(self.out, *run),
                                                               "run.json"))
            self.assertEqual(os.stat(path).st_mtime_ns, mtime)
        with open(os.path.join(self.out, "progress.log")) as f:
            self.assertEqual(f.read(), lines)
        status = campaign_cli("status", self.out)
        self.assertIn("6 done, 0 running, 0 failed, 0 left", status.stdout)

    def test_killed_and_restarted(self):
        out = os.path.join(self.tmp, "killed")
        argv = [sys.executable, CAMPAIGN, "run", "smoke", "--out", out, "--cores", "1",
                "--series", "agitation", "--specimens", "1"]
        child = subprocess.Popen(argv, env=ENV, stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
        log = os.path.join(out, "progress.log")
        deadline = time.time() + 600
        while time.time() < deadline and not (os.path.exists(log) and "done " in read(log)):
            time.sleep(0.5)
        # everything the campaign started: driver, Snakemake, the runs and LAMMPS
        subprocess.run(["pkill", "-9", "-f", out])
        child.wait()
        finished = [run for run in SMOKE_RUNS
                    if os.path.exists(os.path.join(wc.run_dir(out, *run), "run.json"))]
        self.assertEqual(len(finished), 1, "expected one finished run at the kill")
        first = finished[0]
        table = os.path.join(wc.run_dir(out, *first), "states.csv")
        before = (os.stat(table).st_mtime_ns, read(table))
        r = subprocess.run(argv, env=ENV, capture_output=True, text=True, timeout=900)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual((os.stat(table).st_mtime_ns, read(table)), before)
        self.assertNotIn(f"done   {first[0]} seed {first[1]}:", r.stdout)
        for sample in ("F30V1Vm3", "F30V2Vm3"):
            for k in (1,):
                self.assertEqual(
                    without_wall(rows(os.path.join(wc.run_dir(out, sample, k), "states.csv"))),
                    without_wall(rows(os.path.join(wc.run_dir(self.out, sample, k),
                                                   "states.csv"))), (sample, k))

    def test_failed_and_step_limited_runs(self):
        text = GOOD.replace("specimens: 2", "specimens: 1").replace(
            "pmax: 0.01", "pmax: 0.001, max-steps: 3000")
        path = write_yaml(self.tmp, text)
        out = os.path.join(self.tmp, "bad")
        # a folder of another study where the run of F30V2Vm3 goes: wetgran_study refuses
        bad = wc.run_dir(out, "F30V2Vm3", 1)
        os.makedirs(bad)
        with open(os.path.join(bad, "study.json"), "w") as f:
            json.dump({"sample": "F45V1Vm3"}, f)
        r = campaign_cli("run", path, "--out", out, "--cores", "2")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertRegex(r.stdout, r"done   F30V1Vm3 seed 1: 0/1 states in equilibrium.*NOT "
                                   r"in equilibrium \(step limit")
        self.assertRegex(r.stdout, r"FAILED F30V2Vm3 seed 1 \(exit 2\): .*other settings")
        self.assertIn("1 done, 0 running, 1 failed, 0 left", r.stdout)
        self.assertIn("failed: F30V2Vm3 seed 1", r.stdout)
        self.assertIn("F30V1Vm3 seed 1: 1 state(s) not in equilibrium", r.stdout)
        mark = os.path.join(wc.run_dir(out, "F30V1Vm3", 1), "run.json")
        mtime = os.stat(mark).st_mtime_ns
        shutil.rmtree(bad)
        r = campaign_cli("run", path, "--out", out, "--cores", "2")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("done   F30V2Vm3 seed 1", r.stdout)
        self.assertNotIn("done   F30V1Vm3", r.stdout)
        self.assertEqual(os.stat(mark).st_mtime_ns, mtime)


def write_dumps(base, rng, grains, pairs, p_star):
    """BASE.grains.dump and BASE.pairs.dump of GRAINS grains (IDs shuffled, not 1..N) and
    PAIRS random pairs: contacts (a few with F_N = 0), distant pairs with and without a
    bridge, forces of both signs growing with P* (<F_N> of the contacts positive)."""
    ids = rng.permutation(np.arange(1, 3 * grains))[:grains] + 100
    box = "ITEM: BOX BOUNDS pp pp pp\n" + "0 1\n" * 3
    with open(base + ".grains.dump", "w") as f:
        f.write(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{grains}\n{box}"
                "ITEM: ATOMS id type radius x y z\n")
        for i in ids:
            f.write(f"{i} 1 0.05 {rng.random()} {rng.random()} {rng.random()}\n")
    with open(base + ".pairs.dump", "w") as f:
        f.write(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF BONDS\n{pairs}\n{box}"
                "ITEM: BONDS c_id1 c_id2 c_fn c_gap c_bridge c_fne c_fcap c_ft\n")
        for n in range(pairs):
            a, b = rng.choice(ids, 2, replace=False)
            gap = rng.choice([-1e-7, -1e-9, 1e-8, 2e-6])
            bridge = int(gap < 0 or rng.random() < 0.6)
            fn = 0.0 if n % 13 == 0 else 2.5e-5 * (rng.normal(scale=0.5) + 1
                                                    + math.log10(p_star) / 4)
            f.write(f"{a} {b} {fn:.6e} {gap:.6e} {bridge} 0 0 0\n")


def dump_table(path, item):
    """The rows of the last ITEM: ITEM block of a dump, as dicts of floats, from its text."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = [k for k, l in enumerate(lines) if l.startswith(f"ITEM: {item}")][-1]
    cols = lines[start].split()[2:]
    return [dict(zip(cols, map(float, l.split()))) for l in lines[start + 1:] if l.strip()]


def count_contacts(grains, pairs):
    """Contacts (gap <= 0) per grain, read here from the text of the two dumps."""
    count = {int(r["id"]): 0 for r in dump_table(grains, "ATOMS")}
    for r in dump_table(pairs, "BONDS"):
        if r["c_gap"] <= 0:
            count[int(r["c_id1"])] += 1
            count[int(r["c_id2"])] += 1
    return np.array(list(count.values()))


def forces_by_kind(pairs):
    """F_N of the compressive contacts (gap <= 0, F_N > 0: positive is repulsive), tensile
    contacts (gap <= 0, F_N < 0) and distant bridges (gap > 0, bridge 1), the number of
    interactions (contacts, zero-force ones included, and distant bridges) and <F_N> of the
    contacts, read here from the text of a pairs dump."""
    table = dump_table(pairs, "BONDS")
    contacts = [r["c_fn"] for r in table if r["c_gap"] <= 0]
    kinds = {"compressive": [f for f in contacts if f > 0],
             "tensile": [f for f in contacts if f < 0],
             "distant": [r["c_fn"] for r in table if r["c_gap"] > 0 and r["c_bridge"] == 1]}
    return ({k: np.array(v) for k, v in kinds.items()},
            len(contacts) + len(kinds["distant"]), np.mean(contacts))


def dumps_at(folder, p_star):
    """The grains and pairs dumps of the run's loading state at P_STAR, None without."""
    for r in rows(os.path.join(folder, "states.csv")):
        if r["branch"] == "loading" and abs(float(r["P_star"]) / p_star - 1) < 1e-6:
            base = os.path.join(folder, "stages", f"{int(r['state']):03d}")
            if os.path.exists(base + ".pairs.dump"):
                return base + ".grains.dump", base + ".pairs.dump"
    return None


def check_distributions(test, folder, out, samples, seeds, pnc_states, force_states):
    """pnc.csv, forces.csv and forces-mean.csv of the series figures in FOLDER against
    P(N_c) and the F_N densities by kind computed here from the dumps of the runs of OUT:
    the states drawn, P(N_c) and its standard error at each state, per kind the mean number
    of pairs and fraction of the interactions (the integral of its density), the bins and
    the mean density and its standard error in each bin."""
    pnc = rows(os.path.join(folder, "pnc.csv"))
    test.assertEqual({float(r["P_star"]) for r in pnc}, pnc_states)
    for name in ("forces", "forces-mean"):
        test.assertEqual({float(r["P_star"]) for r in rows(os.path.join(folder, f"{name}.csv"))},
                         force_states, name)
    for sample in samples:
        runs = [wc.run_dir(out, sample, k) for k in seeds]
        f0 = [float(rows(os.path.join(d, "scales.csv"))[0]["F0"]) for d in runs]
        for p in pnc_states:
            n_c = [count_contacts(*dumps_at(d, p)) for d in runs]
            per = np.array([np.bincount(n, minlength=32)[:32] / len(n) for n in n_c])
            got = [r for r in pnc if r["sample"] == sample and float(r["P_star"]) == p]
            test.assertEqual(len(got), max(n.max() for n in n_c) + 1)
            for r in got:
                n = int(r["N_c"])
                test.assertAlmostEqual(float(r["P_mean"]), per[:, n].mean(), places=9)
                test.assertAlmostEqual(float(r["P_se"]), per[:, n].std(ddof=1)
                                       / math.sqrt(len(runs)), places=9)
            test.assertAlmostEqual(sum(float(r["P_mean"]) for r in got), 1.0, places=9)
        for p in force_states:
            specimens = [forces_by_kind(dumps_at(d, p)[1]) for d in runs]
            for name, scale in (("forces", "f0"), ("forces-mean", "mean")):
                units = f0 if scale == "f0" else [mean for _, _, mean in specimens]
                check_force_densities(test, [r for r in rows(os.path.join(
                    folder, f"{name}.csv")) if r["sample"] == sample and float(r["P_star"]) == p],
                    specimens, units, (sample, p, name))


def check_force_densities(test, drawn, specimens, units, where):
    """The rows of one sample and state of a forces table against the specimens'
    forces_by_kind: F_N / unit binned here on wetgran.series' FORCE_BINS bins from the
    smallest to the largest value of the sample."""
    scaled = [{k: v / u for k, v in kinds.items()} for (kinds, _, _), u in zip(specimens, units)]
    values = np.concatenate([v for kinds in scaled for v in kinds.values()])
    edges = np.linspace(values.min(), values.max(), wsr.FORCE_BINS + 1)
    width = edges[1] - edges[0]
    fractions = 0.0
    for kind in ("compressive", "tensile", "distant"):
        got = [r for r in drawn if r["kind"] == kind]
        test.assertEqual(len(got), wsr.FORCE_BINS, (where, kind))
        counts = [len(kinds[kind]) for kinds in scaled]
        fraction = np.mean([len(kinds[kind]) / n for kinds, (_, n, _) in zip(scaled, specimens)])
        dens = np.array([np.histogram(kinds[kind], bins=edges)[0] / (n * width)
                         for kinds, (_, n, _) in zip(scaled, specimens)])
        for r, lo, hi, mean, se in zip(got, edges[:-1], edges[1:], dens.mean(axis=0),
                                       dens.std(axis=0, ddof=1) / math.sqrt(len(dens))):
            test.assertEqual(int(r["specimens"]), len(specimens))
            test.assertAlmostEqual(float(r["pairs_mean"]), np.mean(counts), places=9)
            test.assertAlmostEqual(float(r["fraction_mean"]), fraction, places=9)
            for column, value in (("bin_lo", lo), ("bin_hi", hi), ("density_mean", mean),
                                  ("density_se", se)):
                test.assertAlmostEqual(float(r[column]) / value if value else float(r[column]),
                                       1.0 if value else 0.0, places=8, msg=(where, kind, column))
        # the density of the kind integrates to its fraction of the interactions
        integral = sum(float(r["density_mean"]) * (float(r["bin_hi"]) - float(r["bin_lo"]))
                       for r in got)
        test.assertAlmostEqual(integral, fraction, places=7, msg=(where, kind))
        fractions += fraction
    # the kinds leave out the zero-force contacts only
    zero = np.mean([(n - sum(len(v) for v in kinds.values())) / n for kinds, n, _ in specimens])
    test.assertAlmostEqual(fractions + zero, 1.0, places=9)


if __name__ == "__main__":
    unittest.main(verbosity=2)
