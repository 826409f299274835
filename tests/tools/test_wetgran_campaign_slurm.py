#!/usr/bin/python3
"""The campaign's Slurm route against a real Slurm: a one-node cluster (munged, slurmctld,
slurmd of Debian's slurm-wlm, tools/slurm-local.sh) started and stopped by this test.

A small campaign (smoke's agitation series, one specimen per sample, 1 rank; then one
sample on 2 ranks, up to P* = 1e-3) submitted through Snakemake's Slurm executor: every run is a Slurm job
(its job id in run.json, the job COMPLETED in scontrol), and its tables equal those of the
same campaign run on the local route (every column but the wall time); smoke's iso-oedo
series, whose shared preparation is a Slurm job of its own before its two runs. Needs root, the
Slurm and munge packages (tools/install-deps.sh) and WETGRAN_LMP."""

import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ.get("WETGRAN_SOURCE_DIR",
                        os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
CAMPAIGN = os.path.join(SOURCE, "tools", "wetgran_campaign.py")
CLUSTER = os.path.join(SOURCE, "tools", "slurm-local.sh")
LMP = os.environ.get("WETGRAN_LMP", "")
HAVE_LMP = bool(LMP) and os.path.exists(LMP)
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           WETGRAN_LMP=LMP)
ENV.pop("LAMMPS_PLUGIN_PATH", None)
SAMPLES = ("F30V1Vm3", "F30V2Vm3")


def table(out, sample, seed=1):
    with open(os.path.join(out, "runs", sample, f"seed{seed}", "states.csv"), newline="") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


def run_json(out, sample, seed=1):
    with open(os.path.join(out, "runs", sample, f"seed{seed}", "run.json")) as f:
        return json.load(f)


@unittest.skipUnless(HAVE_LMP, "needs WETGRAN_LMP (build/lmp)")
class SlurmRoute(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if os.geteuid() != 0:
            raise unittest.SkipTest("the one-node Slurm starts as root")
        cls.tmp = tempfile.mkdtemp(prefix="wetgran-slurm-")
        cls.cluster = os.path.join(cls.tmp, "cluster")
        r = subprocess.run([CLUSTER, "start", cls.cluster], capture_output=True, text=True,
                           timeout=120)
        if r.returncode:
            subprocess.run([CLUSTER, "stop", cls.cluster], timeout=60)
            raise AssertionError(f"the one-node Slurm did not start:\n{r.stdout}{r.stderr}")
        cls.env = dict(ENV, SLURM_CONF=os.path.join(cls.cluster, "slurm.conf"))

    @classmethod
    def tearDownClass(cls):
        subprocess.run([CLUSTER, "stop", cls.cluster], timeout=60)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def campaign(self, campaign, out, samples, *extra, slurm):
        route = ["--slurm", "--jobs", "2"] if slurm else ["--cores", "2"]
        r = subprocess.run([sys.executable, CAMPAIGN, "run", campaign, "--out", out, *route,
                            *extra], env=self.env, capture_output=True, text=True,
                           timeout=900)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn(f"{len(samples)} done, 0 running, 0 failed, 0 left", r.stdout)
        for sample in samples:
            self.assertIn(f"done   {sample} seed 1", r.stdout)
        return r

    def scontrol_state(self, job):
        r = subprocess.run(["scontrol", "show", "job", str(job)], env=self.env,
                           capture_output=True, text=True, timeout=60)
        m = re.search(r"JobState=(\w+)", r.stdout)
        return m.group(1) if m else r.stdout + r.stderr

    def check_equal(self, on_slurm, here, samples, ranks):
        for sample in samples:
            job = run_json(on_slurm, sample)["slurm_job"]
            self.assertTrue(job, f"{sample}: not run as a Slurm job")
            self.assertEqual(self.scontrol_state(job), "COMPLETED")
            self.assertIsNone(run_json(here, sample)["slurm_job"])
            self.assertEqual(table(on_slurm, sample), table(here, sample), sample)
            log = os.path.join(on_slurm, "runs", sample, "seed1", "stages", "001.log")
            with open(log) as f:
                self.assertRegex(f.read(), rf"Loop time of .* on {ranks} procs")

    def test_one_rank_jobs_equal_the_local_route(self):
        args = ("smoke", SAMPLES, "--series", "agitation", "--specimens", "1")
        on_slurm, here = (os.path.join(self.tmp, f"{k}-1") for k in ("slurm", "local"))
        self.campaign(args[0], on_slurm, *args[1:], slurm=True)
        self.campaign(args[0], here, *args[1:], slurm=False)
        self.check_equal(on_slurm, here, SAMPLES, 1)
        with open(os.path.join(on_slurm, "series", "agitation", "series.csv")) as a, \
                open(os.path.join(here, "series", "agitation", "series.csv")) as b:
            self.assertEqual(a.read(), b.read())

    def test_two_rank_job_equals_the_local_route(self):
        """One sample on 2 ranks (mpirun -np 2 inside the job): a short run (preparation
        phases of 100000 steps, one stage of 20000; the route is under test here, not the
        physics; the unfinished preparation loaded, --load-unfinished) loaded once."""
        path = os.path.join(self.tmp, "two.yaml")
        with open(path, "w") as f:
            f.write("name: two\nN: 32\nspecimens: 1\nranks: 2\noptions: {pmax: 0.001, "
                    "prep-max-steps: 100000, max-steps: 20000, load-unfinished: true}\n"
                    "series:\n  one: {title: one, parameter: v0, samples: [F30V1Vm3]}\n")
        on_slurm, here = (os.path.join(self.tmp, f"{k}-2") for k in ("slurm", "local"))
        self.campaign(path, on_slurm, ("F30V1Vm3",), slurm=True)
        self.campaign(path, here, ("F30V1Vm3",), slurm=False)
        self.check_equal(on_slurm, here, ("F30V1Vm3",), 2)
    def test_shared_preparation_is_a_job_of_its_own(self):
        """smoke's iso-oedo series, one specimen: the preparation that F30V1Vm3 and
        F30OV1Vm3 share is one Slurm job, the two runs jobs after it, and the tables equal
        those of the local route."""
        samples = ("F30V1Vm3", "F30OV1Vm3")
        args = ("--series", "iso-oedo", "--specimens", "1")
        on_slurm, here = (os.path.join(self.tmp, f"{k}-twins") for k in ("slurm", "local"))
        r = self.campaign("smoke", on_slurm, samples, *args, slurm=True)
        self.assertIn("prepared F30V1Vm3 seed 1 (also for F30OV1Vm3)", r.stdout)
        self.campaign("smoke", here, samples, *args, slurm=False)
        self.check_equal(on_slurm, here, samples, 1)
        with open(os.path.join(on_slurm, "runs", "F30V1Vm3", "seed1", "prepared.json")) as f:
            job = json.load(f)["slurm_job"]
        self.assertTrue(job)
        self.assertEqual(self.scontrol_state(job), "COMPLETED")
        self.assertNotIn(job, [run_json(on_slurm, x)["slurm_job"] for x in samples])
        stage0 = [os.path.join(on_slurm, "runs", x, "seed1", "stages", "000.restart")
                  for x in samples]
        with open(stage0[0], "rb") as a, open(stage0[1], "rb") as b:
            self.assertEqual(a.read(), b.read())


if __name__ == "__main__":
    unittest.main(verbosity=2)
