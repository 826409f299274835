#!/usr/bin/python3
"""Campaigns: the series of SCENES.md 3, several specimens per sample, run by Snakemake on
this machine or on a Slurm cluster, ending in the comparative figures of each series.

    wetgran_campaign.py check    FILE [size options]       validate, list the runs
    wetgran_campaign.py estimate FILE [size options] [--rates OUT]   core-hours before running
    wetgran_campaign.py run      FILE [size options] [--out DIR] [--cores C | --slurm --jobs J]
                                 [--dry-run]
    wetgran_campaign.py status   DIR                        done / running / failed / left
    wetgran_campaign.py figures  DIR                        ensembles and series figures

Size options (override the campaign file, e.g. to fit a machine): --N N, --specimens S,
--ranks K, --threads T, --pmax P, --series a,b (only these series), --set KEY=VALUE (an
option of every run, as under options:).

A campaign file (YAML; campaigns/*.yaml, doc/campaigns.md) names the campaign, the size of
every specimen (N grains), the specimens per sample (seeds 1..S), the protocol preset and
the MPI ranks of each run and the OpenMP threads of each rank (pair wetgran/omp), further
options of tools/wetgran_study.py for every run, the Slurm resources of a run (runtime in
minutes, mem_mb), and its series: for each, a title, the parameter that varies along it
(phi0, v0, vm, mur, mode or poly) and its samples.

The unit of work is one specimen of one sample: tools/wetgran_study.py SAMPLE --seed k in
DIR/runs/SAMPLE/seed<k> (resumable; its study.json guards the settings). Snakemake
(campaigns/Snakefile) decides what runs where, skips what is complete (DIR/runs/SAMPLE/
seed<k>/run.json), reruns what failed or was interrupted, and aggregates: the ensemble of
each sample (tools/wetgran_ensemble.py: DIR/runs/SAMPLE/ensemble.csv, members.csv) and the
figures of each series (tools/wetgran_series.py: DIR/series/NAME/). Locally `--cores C`
runs C / (K x T) runs at once (K ranks of T threads each); `--slurm` submits one Slurm job
per run (mpirun -np K inside, T CPUs per task) via Snakemake's Slurm executor. Every
finished or failed run writes one line to the terminal and to DIR/progress.log; at the end
(and with `status`) DIR/summary.md lists done, running, failed and left runs, the
core-hours spent and an estimate of the core-hours left.
"""

import argparse
import contextlib
import difflib
import getpass
import glob
import io
import json
import os
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import threading
import time

from . import ensemble as we
from . import modes
from . import needs
from .costs import RATES
from . import paths
from . import series as wetgran_series
from . import settings
from . import study as ws
from .errors import StudyError
from .names import parse_name
from .series import PARAMETERS

SNAKEFILE = os.path.join(paths.CAMPAIGNS, "Snakefile")

KEYS = ("name", "description", "N", "specimens", "preset", "ranks", "threads", "options",
        "cluster", "series")
REQUIRED = ("name", "N", "specimens", "series")
SERIES_KEYS = ("title", "parameter", "samples")
CLUSTER_KEYS = ("runtime", "mem_mb", "partition", "account")
# options of wetgran_study.py that the campaign itself sets for every run
MANAGED = ("sample", "cells", "N", "np", "seed", "seeds", "jobs", "out", "preset", "fresh",
           "specimen", "branch_from", "show", "list", "stop_after", "dumps", "no_figures")
DEFAULT_CLUSTER = {"runtime": 1440, "mem_mb": 4000}
DEFAULT_OUT = "campaign-{name}-N{N}"
PREPARED = "prepared.json"     # in a run folder: its specimen is prepared (rule prepare)
# the loading states of every run that are dumped besides the first and the last: those of
# the thesis' force densities and P(N_c) (Figs. 3.14, 3.18, 3.24, 4.12: P* = 1e-2 to 10)
DUMPED_STATES = (1e-2, 1e-1, 1.0, 10.0)


class CampaignError(Exception):
    """A campaign file or folder that cannot be used, with what is wrong in it."""


def _suggest(word, valid):
    close = difflib.get_close_matches(str(word), valid, n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _unknown(where, keys, valid):
    for k in keys:
        if k not in valid:
            raise CampaignError(f"{where}: unknown key '{k}'{_suggest(k, valid)}; valid keys: "
                                f"{', '.join(valid)}")


def _positive_int(where, value):
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise CampaignError(f"{where} must be a positive integer, got {value!r}")
    return value


def option_argv(options, where="options", mode=None):
    """wetgran_study.py arguments of the campaign's options mapping; with the loading mode of
    a sample, without the settings that do not apply to it (the oedometric cap of an
    isotropic sample: a campaign's options are those of all its runs)."""
    if not isinstance(options, dict):
        raise CampaignError(f"{where} must be a mapping of wetgran_study.py options, got "
                            f"{options!r}")
    known = {a.dest: a for a in ws.parser()._actions if a.option_strings}
    argv = []
    for key, value in options.items():
        dest = str(key).replace("-", "_")
        if dest in MANAGED:
            raise CampaignError(f"{where}: '{key}' is set by the campaign itself (N, ranks, "
                                "preset, specimens are top-level keys)")
        if dest not in known:
            raise CampaignError(f"{where}: '{key}' is not an option of wetgran_study.py"
                                f"{_suggest(dest, list(known))}")
        flag = known[dest].option_strings[-1]
        setting = settings.BY_NAME.get(dest)
        if mode is not None and setting and setting.modes and mode.name not in setting.modes:
            continue
        if dest == "var":
            if not isinstance(value, dict):
                raise CampaignError(f"{where}: var must map LAMMPS variables to values")
            for name, v in value.items():
                argv += [flag, f"{name}={v}"]
        elif isinstance(value, bool):
            if value:
                argv.append(flag)
        else:
            argv += [flag, str(value)]
    return argv


class Campaign:
    """A validated campaign: its settings, series and runs."""

    def __init__(self, spec, source="campaign"):
        if not isinstance(spec, dict):
            raise CampaignError(f"{source}: a campaign is a mapping of {', '.join(KEYS)}")
        _unknown(source, spec, KEYS)
        for k in REQUIRED:
            if k not in spec:
                raise CampaignError(f"{source}: missing key '{k}'")
        self.source = source
        self.name = str(spec["name"])
        if not self.name or any(c in self.name for c in "/ \t"):
            raise CampaignError(f"{source}: name '{self.name}' must be a word (a folder name)")
        self.description = str(spec.get("description", ""))
        self.N = _positive_int(f"{source}: N", spec["N"])
        n = round((self.N / 4) ** (1 / 3))
        if 4 * n ** 3 != self.N or n < 2:
            raise CampaignError(f"{source}: N = {self.N} must be 4 n^3 with n >= 2 (32, 108, "
                                "256, 500, 864, 1372, 2048, 2916, 4000, ...)")
        self.specimens = _positive_int(f"{source}: specimens", spec["specimens"])
        self.preset = str(spec.get("preset", settings.DEFAULT_PRESET))
        if self.preset not in settings.PRESETS:
            raise CampaignError(f"{source}: preset '{self.preset}' is not one of "
                                f"{', '.join(sorted(settings.PRESETS))}")
        self.ranks = _positive_int(f"{source}: ranks", spec.get("ranks", 1))
        # OpenMP threads per rank (pair wetgran/omp); a run takes ranks x threads cores
        self.threads = _positive_int(f"{source}: threads", spec.get("threads", 1))
        self.options = dict(spec.get("options") or {})
        option_argv(self.options, f"{source}: options")    # refuses unknown or managed keys
        cluster = dict(spec.get("cluster") or {})
        _unknown(f"{source}: cluster", cluster, CLUSTER_KEYS)
        self.cluster = {**DEFAULT_CLUSTER, **cluster}
        for k in ("runtime", "mem_mb"):
            _positive_int(f"{source}: cluster {k}", self.cluster[k])
        series = spec["series"]
        if not isinstance(series, dict) or not series:
            raise CampaignError(f"{source}: series must map series names to their title, "
                                "parameter and samples")
        self.series = {}
        for name, s in series.items():
            where = f"{source}: series '{name}'"
            if not isinstance(s, dict):
                raise CampaignError(f"{where} must be a mapping of {', '.join(SERIES_KEYS)}")
            _unknown(where, s, SERIES_KEYS)
            par = s.get("parameter")
            if par not in PARAMETERS:
                raise CampaignError(f"{where}: parameter {par!r} is not one of "
                                    f"{', '.join(PARAMETERS)}{_suggest(par, list(PARAMETERS))}")
            samples = s.get("samples")
            if not isinstance(samples, list) or not samples:
                raise CampaignError(f"{where}: samples must be a list of sample names")
            values = []
            for x in samples:
                try:
                    sample = parse_name(str(x))
                except StudyError as err:
                    raise CampaignError(f"{where}: {err}") from None
                values.append(getattr(sample, PARAMETERS[par][1]))
            if len(set(samples)) != len(samples) or len(set(values)) != len(values):
                raise CampaignError(f"{where}: two samples with the same {par} "
                                    f"({', '.join(map(str, samples))})")
            self.series[str(name)] = {"title": str(s.get("title", name)), "parameter": par,
                                      "samples": [str(x) for x in samples]}
        self.check_runs()
        self._find_sources()

    @property
    def seeds(self):
        return list(range(1, self.specimens + 1))

    @property
    def samples(self):
        """Every sample of the campaign once, in the order of the series."""
        out = []
        for s in self.series.values():
            out += [x for x in s["samples"] if x not in out]
        return out

    def runs(self):
        return [(x, k) for x in self.samples for k in self.seeds]

    def specimen_source(self, sample):
        """The sample whose prepared specimens the runs of SAMPLE take (wetgran_study.py
        --specimen), or None when they prepare their own. Samples that differ only in the
        loading mode (F30V1Vm3, F30OV1Vm3) are prepared alike (in.prepare does not know the
        mode; every run of a campaign has the same options): of such twins in the campaign
        the one first in modes.MODES (isotropic), then in the campaign's order, prepares
        seed k once, the others load that specimen (thesis 4.2: the oedometric tests on the
        same initial samples as the isotropic ones)."""
        return self._sources.get(sample)

    def shared_preparations(self):
        """{sample that prepares: [the samples that take its specimens]}."""
        out = {}
        for x in self.samples:
            if self.specimen_source(x):
                out.setdefault(self.specimen_source(x), []).append(x)
        return out

    def _find_sources(self):
        order = [m.name for m in modes.MODES]
        groups = {}
        for x in self.samples:
            groups.setdefault(parse_name(x).preparation_name, []).append(x)
        self._sources = {}
        for group in groups.values():
            first = min(group, key=lambda x: (order.index(parse_name(x).mode.name),
                                              group.index(x)))
            self._sources.update({x: first for x in group if x != first})

    def prepared_mark(self, sample, seed):
        """The file (relative to the campaign folder) that Snakemake's rule `prepare` makes
        once seed SEED of SAMPLE is prepared, for the runs that share its specimen."""
        return os.path.join(paths.campaign_run_folder("", sample, seed), PREPARED)

    def run_inputs(self, sample, seed):
        """The inputs of Snakemake's rule `specimen` of one run: the mark of its shared
        preparation (its own, or that of the sample whose specimen it takes), else none."""
        source = self.specimen_source(sample)
        if source:
            return [self.prepared_mark(source, seed)]
        if sample in self.shared_preparations():
            return [self.prepared_mark(sample, seed)]
        return []

    def pmax(self, sample):
        p = self.options.get("pmax")
        return float(p) if p is not None else parse_name(sample).pmax_default

    def study_argv(self, sample, seed, out, specimen=None):
        """The wetgran_study.py command line of one run (in the study folder OUT; SPECIMEN:
        the study folder whose prepared specimen it takes)."""
        pmin = float(self.options.get("pmin", 1e-3))
        dumps = sorted({pmin, self.pmax(sample)}
                       | {p for p in DUMPED_STATES if pmin < p < self.pmax(sample)})
        return ([sample, "--N", str(self.N), "--seed", str(seed), "--out", out,
                 "--preset", self.preset, "--np", str(self.ranks), "--no-figures",
                 "--dumps", ",".join(f"{p:g}" for p in dumps)]
                + (["--threads", str(self.threads)] if self.threads > 1 else [])
                + (["--specimen", specimen] if specimen else [])
                + option_argv(self.options, mode=parse_name(sample).mode))

    def run_argv(self, out, sample, seed):
        """The wetgran_study.py command line of one run of the campaign folder OUT."""
        source = self.specimen_source(sample)
        return self.study_argv(sample, seed, run_dir(out, sample, seed),
                               run_dir(out, source, seed) if source else None)

    def stages(self, sample):
        """The number of stages after the preparation of a sample's program."""
        return self._stages[sample]

    def check_runs(self):
        """Every sample's command as wetgran_study.py itself would accept it; keeps the
        number of stages of each sample's program (the lines its --show prints)."""
        self._stages = {}
        for sample in self.samples:
            out, err = io.StringIO(), io.StringIO()
            try:
                with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                    rc = ws.main(self.study_argv(sample, 1, os.devnull) + ["--show"])
            except SystemExit as stop:
                rc = stop.code
            if rc:
                msg = err.getvalue().strip().splitlines()
                raise CampaignError(f"{self.source}: the runs of {sample} would fail: "
                                    f"{msg[-1] if msg else f'exit {rc}'}")
            self._stages[sample] = sum(1 for line in out.getvalue().splitlines()[1:]
                                       if line.strip())

    @property
    def cores_per_run(self):
        return self.ranks * self.threads

    @property
    def layout(self):
        """The ranks (and threads) of a run, as the messages name them."""
        return f"{self.ranks} rank(s)" + (f" x {self.threads} threads" if self.threads > 1
                                          else "")

    def resolved(self):
        return {"name": self.name, "description": self.description, "N": self.N,
                "specimens": self.specimens, "preset": self.preset, "ranks": self.ranks,
                "threads": self.threads, "options": self.options, "cluster": self.cluster,
                "series": self.series}

    def cores(self, route):
        """Cores of a run as Snakemake counts them (on Slurm the ranks are MPI tasks, each
        with its threads as CPUs per task)."""
        return 1 if route == "slurm" else self.cores_per_run

    def resources(self, route):
        res = {"runtime": self.cluster["runtime"], "mem_mb": self.cluster["mem_mb"]}
        if route == "slurm":
            if self.cluster.get("partition"):
                res["slurm_partition"] = self.cluster["partition"]
            if self.cluster.get("account"):
                res["slurm_account"] = self.cluster["account"]
            # the run as K MPI tasks of the batch job, started in the job script itself:
            # wetgran_study.py runs LAMMPS once per stage (mpirun -np K when K > 1, else a
            # singleton, which a PMIx srun step does not allow twice)
            res["mpi"] = "mpirun"
            res["tasks"] = self.ranks
            if self.threads > 1:
                res["cpus_per_task"] = self.threads
        return res


def read_spec(path):
    if not os.path.exists(path):
        raise CampaignError(f"{path}: no such campaign file (shipped: "
                            f"{', '.join(shipped())})")
    with open(path) as f:
        text = f.read()
    if path.endswith(".json"):
        try:
            return json.loads(text)
        except json.JSONDecodeError as err:
            raise CampaignError(f"{path}: not valid JSON: {err}") from None
    import yaml
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise CampaignError(f"{path}: not valid YAML: {err}") from None


def shipped():
    folder = paths.CAMPAIGNS
    return sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".yaml"))


def campaign_path(name):
    """A campaign file, or the name of a shipped one (smoke, thesis-ch3, thesis-ch4)."""
    if os.path.exists(name) or os.sep in name or name.endswith((".yaml", ".json")):
        return name
    path = os.path.join(paths.CAMPAIGNS, f"{name}.yaml")
    if not os.path.exists(path):
        raise CampaignError(f"unknown campaign '{name}'{_suggest(name, shipped())}; shipped: "
                            f"{', '.join(shipped())}, or give a file")
    return path


def load(path, N=None, specimens=None, ranks=None, pmax=None, series=None, settings=(),
         threads=None):
    """The Campaign of a file with the size overrides and --set KEY=VALUE options applied."""
    path = campaign_path(path)
    spec = read_spec(path)
    if not isinstance(spec, dict):
        raise CampaignError(f"{path}: a campaign is a mapping of {', '.join(KEYS)}")
    spec = dict(spec)
    for key, value in (("N", N), ("specimens", specimens), ("ranks", ranks),
                       ("threads", threads)):
        if value is not None:
            spec[key] = value
    extra = dict(settings)
    if pmax is not None:
        extra["pmax"] = pmax
    if extra:
        spec["options"] = {**(spec.get("options") or {}), **extra}
    if series:
        chosen = [s for s in series.split(",") if s]
        have = spec.get("series") or {}
        for s in chosen:
            if s not in have:
                raise CampaignError(f"{path}: no series '{s}'{_suggest(s, list(have))}; it "
                                    f"has {', '.join(have)}")
        spec["series"] = {s: have[s] for s in chosen}
    return Campaign(spec, source=path)


# settings that every run of a campaign folder shares (a folder resumes only with them)
FIXED = ("name", "N", "preset", "ranks", "threads", "options")
# their values in a campaign.json written before they existed
FIXED_LEGACY = {"threads": 1}


def claim(campaign, out):
    """Write (or check) DIR/campaign.json; returns its path. A folder holds one campaign's
    runs: its fixed settings cannot change; series and specimens may grow or shrink."""
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "campaign.json")
    mine = campaign.resolved()
    if os.path.exists(path):
        with open(path) as f:
            theirs = json.load(f)
        theirs = {**FIXED_LEGACY, **theirs}
        diff = [f"  {k}: {theirs.get(k)!r} there, {mine[k]!r} here" for k in FIXED
                if theirs.get(k) != mine[k]]
        if diff:
            raise CampaignError(f"{out} holds a campaign with other settings:\n"
                                + "\n".join(diff) + "\n(use another --out)")
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        json.dump(mine, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)
    return path


def from_folder(out):
    path = os.path.join(out, "campaign.json")
    if not os.path.exists(path):
        raise CampaignError(f"{out}: not a campaign folder (no campaign.json)")
    return load(path)


# ----------------------------------------------------------------------------- one run

def run_dir(out, sample, seed):
    return paths.campaign_run_folder(out, sample, seed)


def _rows(path):
    return we.read_rows(path) if os.path.exists(path) else []


def _num(row, key):
    return we.number(row, key) or 0.0


def adopted_specimen(folder):
    """The study folder whose prepared specimen the study in FOLDER took (--specimen, as its
    study.json records it), or None."""
    try:
        with open(os.path.join(folder, "study.json")) as f:
            return json.load(f).get("specimen")
    except (OSError, ValueError):
        return None


def run_cost(folder, cores):
    """Steps, wall seconds and core-hours spent so far in one run's folder (a preparation
    taken from another folder, --specimen, is that folder's cost: none here); cores: of one
    run, ranks x threads."""
    adopted = adopted_specimen(folder)
    prep = [] if adopted else _rows(os.path.join(folder, "prepare.csv"))
    states = _rows(os.path.join(folder, "states.csv"))
    prep_steps = sum(_num(r, "steps") for r in prep)
    prep_wall = sum(_num(r, "wall_s") for r in prep)
    steps = sum(_num(r, "steps") for r in states)
    wall = sum(_num(r, "wall_s") for r in states)
    prepared = bool(prep) or (bool(adopted) and
                              os.path.exists(os.path.join(folder, "prepare.csv")))
    return {"prepared": prepared, "adopted": adopted, "preparation_steps": int(prep_steps),
            "preparation_wall_s": prep_wall, "stages": len(states), "stage_steps": int(steps),
            "stage_wall_s": wall, "states_eq": sum(map(we.in_equilibrium, states)),
            "core_hours": (prep_wall + wall) * cores / 3600}


def _progress(out, line):
    """One line per finished run: into the run's log and DIR/progress.log (time-stamped)."""
    stamp = time.strftime("%Y-%m-%d %H:%M:%S")
    with open(os.path.join(out, "progress.log"), "a") as f:
        f.write(f"{stamp} {line}\n")
    print(line, flush=True)


def run_one(out, sample, seed, prepare=False):
    """One specimen of one sample (the Snakefile's rule `specimen`): wetgran_study.py in
    DIR/runs/SAMPLE/seed<k>, then run.json (Snakemake's output) and finished.json (the same
    record, the run's own) on success, failed.json otherwise. PREPARE (the rule `prepare`
    of a specimen that twins share): only its stage 0, then prepared.json."""
    campaign = from_folder(out)
    if sample not in campaign.samples or seed not in campaign.seeds:
        raise CampaignError(f"{sample} seed {seed} is not a run of campaign {campaign.name}")
    folder = run_dir(out, sample, seed)
    os.makedirs(folder, exist_ok=True)
    marks = {k: os.path.join(folder, f"{k}.json")
             for k in ("run", "failed", "running", "finished", "prepared")}
    if prepare:
        return prepare_one(campaign, out, sample, seed, folder, marks)
    if os.path.exists(marks["finished"]):
        # the run finished, but Snakemake was stopped before it recorded the job as complete
        # and so reruns it: give back its record, touch nothing else
        shutil.copyfile(marks["finished"], marks["run"])
        print(f"{sample} seed {seed}: finished before ({marks['finished']})")
        return 0
    for k in ("run", "failed"):
        if os.path.exists(marks[k]):
            os.remove(marks[k])
    with open(marks["running"], "w") as f:
        json.dump({"host": socket.gethostname(), "pid": os.getpid(),
                   "slurm_job": os.environ.get("SLURM_JOB_ID"), "start": time.time()}, f)
    argv = campaign.run_argv(out, sample, seed)
    if campaign.specimen_source(sample) and adopted_specimen(folder) is None and \
            os.path.exists(os.path.join(folder, "study.json")):
        # a run begun before its campaign shared preparations: it prepared its own
        argv = campaign.study_argv(sample, seed, folder)
    start = time.time()
    rc, tail, message = _study(argv)
    cost = run_cost(folder, campaign.cores_per_run)
    cost.update(sample=sample, seed=seed, ranks=campaign.ranks, N=campaign.N,
                wall_s=time.time() - start, returncode=rc, host=socket.gethostname(),
                slurm_job=os.environ.get("SLURM_JOB_ID"))
    done = sum(os.path.exists(os.path.join(run_dir(out, x, k), "run.json"))
               for x, k in campaign.runs()) + (rc == 0)
    label = f"{sample} seed {seed}"
    if rc == 0:
        limited = cost["stages"] - cost["states_eq"]
        note = (f", {limited} state(s) NOT in equilibrium (step limit; left out of the "
                "ensemble)" if limited else "")
        _write_json(marks["finished"], cost)
        shutil.copyfile(marks["finished"], marks["run"])
        _progress(out, f"done   {label}: {cost['states_eq']}/{cost['stages']} states in "
                      f"equilibrium, {(cost['preparation_steps'] + cost['stage_steps']) / 1e6:.2f}M"
                      f" steps, {cost['wall_s']:.0f} s, {cost['core_hours']:.3f} core-h "
                      f"({done}/{len(campaign.runs())} runs done){note}")
    else:
        cost["error"] = tail[-8:]
        _write_json(marks["failed"], cost)
        # the driver's own message (wetgran_study.py: ...), else LAMMPS' ERROR line
        why = message or next((t for t in reversed(tail) if "ERROR" in t),
                              tail[-1] if tail else f"exit {rc}")
        _progress(out, f"FAILED {label} (exit {rc}): {why}; log: "
                      f"{os.path.join(out, 'logs', f'{sample}-seed{seed}.log')}")
    os.remove(marks["running"])
    return rc


def _study(argv):
    """Runs wetgran_study.py ARGV, its output passed on; (exit status, the last lines, the
    driver's own error line or None)."""
    argv = [sys.executable, "-m", "wetgran", "study"] + argv
    print(" ".join(argv), flush=True)
    child = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             env=paths.python_env())

    def stop(signum, frame):
        child.terminate()
        child.wait()
        sys.exit(128 + signum)

    signal.signal(signal.SIGTERM, stop)
    tail, message = [], None
    for line in child.stdout:
        sys.stdout.write(line)
        sys.stdout.flush()
        tail = (tail + [line.rstrip()])[-20:]
        if message is None and line.startswith(ws.PROGS):
            message = line.rstrip()    # the driver's own error (its details may follow)
    return child.wait(), tail, message


def prepare_one(campaign, out, sample, seed, folder, marks):
    """Stage 0 of a run whose specimen other runs take (Campaign.shared_preparations):
    wetgran_study.py up to its preparation (--stop-after 1), then prepared.json; the rule
    `specimen` then resumes it after stage 0, and its twins copy its stage 0."""
    label = f"{sample} seed {seed}"
    takers = campaign.shared_preparations().get(sample, [])
    if not os.path.exists(os.path.join(folder, "stages", "000.row.csv")):
        if os.path.exists(marks["failed"]):
            os.remove(marks["failed"])
        with open(marks["running"], "w") as f:
            json.dump({"host": socket.gethostname(), "pid": os.getpid(), "preparation": True,
                       "slurm_job": os.environ.get("SLURM_JOB_ID"), "start": time.time()}, f)
        start = time.time()
        rc, tail, message = _study(campaign.run_argv(out, sample, seed) + ["--stop-after", "1"])
        os.remove(marks["running"])
        if rc or not os.path.exists(os.path.join(folder, "stages", "000.row.csv")):
            cost = dict(run_cost(folder, campaign.cores_per_run), sample=sample, seed=seed,
                        preparation_only=True, wall_s=time.time() - start, returncode=rc,
                        host=socket.gethostname(), slurm_job=os.environ.get("SLURM_JOB_ID"),
                        error=tail[-8:])
            _write_json(marks["failed"], cost)
            why = message or next((t for t in reversed(tail) if "ERROR" in t),
                                  tail[-1] if tail else f"exit {rc}")
            _progress(out, f"FAILED {label} preparation (exit {rc}): {why}; log: "
                          f"{os.path.join(out, 'logs', f'{sample}-seed{seed}-prepare.log')}")
            return rc or 1
    cost = run_cost(folder, campaign.cores_per_run)
    record = {"sample": sample, "seed": seed, "for": takers,
              "preparation_steps": cost["preparation_steps"],
              "preparation_wall_s": cost["preparation_wall_s"],
              "host": socket.gethostname(), "slurm_job": os.environ.get("SLURM_JOB_ID")}
    _write_json(marks["prepared"], record)
    _progress(out, f"prepared {label} (also for {', '.join(takers)}): "
                  f"{cost['preparation_steps'] / 1e6:.2f}M steps, "
                  f"{cost['preparation_wall_s']:.0f} s")
    return 0


def _write_json(path, data):
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


# ---------------------------------------------------------------------- cost and status

def sample_class(sample):
    """The class of a sample whose runs take alike numbers of steps."""
    s = parse_name(sample)
    return f"{'RPR' if s.rpr else 'Hertz'} {s.mode.name}"


def measured_rates(out):
    """Rates measured in a campaign folder's runs, or None: grain-steps per core-second, and
    the steps per preparation and per stage, overall and per sample class."""
    campaign = from_folder(out)
    grain_core_s, grain_steps, classes = 0.0, 0.0, {}
    # every run of the folder, also of series no longer in its campaign.json
    for folder in sorted(glob.glob(paths.campaign_run_folder(out, "*", "*"))):
        sample = os.path.basename(os.path.dirname(folder))
        c = run_cost(folder, campaign.cores_per_run)
        k = classes.setdefault(sample_class(sample), {"prep": [], "steps": 0, "stages": 0})
        if c["prepared"] and not c["adopted"]:
            k["prep"].append(c["preparation_steps"])
        k["steps"] += c["stage_steps"]
        k["stages"] += c["stages"]
        grain_steps += (c["preparation_steps"] + c["stage_steps"]) * campaign.N
        grain_core_s += c["core_hours"] * 3600
    prep = [p for k in classes.values() for p in k["prep"]]
    stages = sum(k["stages"] for k in classes.values())
    if not prep or not stages or grain_core_s <= 0:
        return None
    return {"grain_steps_per_core_s": grain_steps / grain_core_s,
            "preparation_steps": statistics.fmean(prep),
            "stage_steps": sum(k["steps"] for k in classes.values()) / stages,
            "two_rank_efficiency": 1.0,
            # a class whose runs all took their specimens from another mode's runs (the
            # preparation does not know the mode): the preparations of all classes
            "classes": {name: {"preparation_steps": statistics.fmean(k["prep"] or prep),
                               "stage_steps": k["steps"] / k["stages"]}
                        for name, k in classes.items() if k["stages"]},
            "N": campaign.N,
            "source": f"measured in {out} ({len(prep)} preparations, {stages} stages, "
                      f"N = {campaign.N}, {campaign.layout})"}


def run_hours(campaign, rates, sample, stages_done=0, prepared=False):
    """Core-hours of (the rest of) one run at the rates (of its sample class if measured);
    a run that takes its specimen from a twin (Campaign.specimen_source) prepares nothing."""
    source = campaign.specimen_source(sample)
    if source:
        prepared = True
    r = sample_rates(rates, sample)
    steps = (0 if prepared else r["preparation_steps"]) + r["stage_steps"] * max(
        campaign.stages(sample) - stages_done, 0)
    return core_hours(campaign, rates, sample, steps)


def sample_rates(rates, sample):
    """The rates of SAMPLE: those of its class where the rates give one, key by key."""
    return dict(rates, **rates.get("classes", {}).get(sample_class(sample), {}))


def core_hours(campaign, rates, sample, steps):
    """Core-hours of STEPS steps of a run of SAMPLE at the rates."""
    eff = 1.0 if campaign.cores_per_run == 1 else rates["two_rank_efficiency"]
    grain_rate = sample_rates(rates, sample)["grain_steps_per_core_s"]
    return steps * campaign.N / (grain_rate * eff) / 3600


def preparation_hours(campaign, rates, sample):
    """Core-hours of one preparation of SAMPLE at the rates."""
    return core_hours(campaign, rates, sample,
                      sample_rates(rates, sample)["preparation_steps"])


def estimate(campaign, rates=None):
    """Core-hours of a whole campaign, and the text that states how they were estimated."""
    rates = rates or dict(RATES, source="the measured F30V1Vm3 rates of RATES, with the "
                                        "RPR class of F30R2V1Vm3 and F30R2V6Vm3 "
                                        "(python/wetgran/costs.py)")
    per_sample = {x: run_hours(campaign, rates, x) for x in campaign.samples}
    total = sum(per_sample.values()) * campaign.specimens
    shared = campaign.shared_preparations()
    takers = [(x, source) for source, xs in shared.items() for x in xs]
    saved = sum(preparation_hours(campaign, rates, x) for x, _ in takers) * campaign.specimens
    lines = [f"campaign {campaign.name}: {len(campaign.series)} series, "
             f"{len(campaign.samples)} samples x {campaign.specimens} specimens = "
             f"{len(campaign.runs())} runs of N = {campaign.N} on {campaign.layout}, "
             f"preset {campaign.preset}",
             f"estimated cost: {total:.1f} core-hours ({total / campaign.cores_per_run:.1f} "
             f"hours of {campaign.cores_per_run}-core runs one after another); a run: "
             f"{min(per_sample.values()):.2f} - {max(per_sample.values()):.2f} core-hours",
             f"rates: {rates['source']}: {rates['grain_steps_per_core_s']:.3g} grain-steps "
             f"per core-second, {rates['preparation_steps']:.3g} steps per preparation, "
             f"{rates['stage_steps']:.3g} per stage"
             + (f", 2-rank efficiency {rates['two_rank_efficiency']:g}"
                if campaign.cores_per_run > 1 else "")
             + "".join(f"; {name}: {k['preparation_steps']:.3g} per preparation, "
                       f"{k['stage_steps']:.3g} per stage"
                       + (f", {k['grain_steps_per_core_s']:.3g} grain-steps per core-second"
                          if "grain_steps_per_core_s" in k else "")
                       for name, k in sorted(rates.get("classes", {}).items())),
             (f"shared preparations: {len(takers) * campaign.specimens} ("
              + ", ".join(f"{x} loads the specimens of {source}" for x, source in takers)
              + f"; {campaign.specimens} seeds), not counted twice: {saved:.3g} core-hours "
              "saved" if takers else "shared preparations: none (no two samples differ "
              "only in the loading mode)"),
             "assumptions: the steps per preparation and per stage do not depend on N (nor "
             "on the sample within a class, when the rates give classes); the cost per grain-step does not depend on N (it falls slightly "
             "with N: doc/benchmarks.md); stages per program from each sample's P*_max"]
    if rates.get("N", campaign.N) != campaign.N:
        lines.append(f"note: rates measured at N = {rates['N']}, not {campaign.N}: the cost "
                     "per grain-step falls with N (fixed costs per step), so small-N rates "
                     "overestimate large campaigns")
    return total, lines


def status(out):
    """Counts of done / running / failed / left runs, the core-hours so far and left."""
    campaign = from_folder(out)
    rates = measured_rates(out) or dict(RATES, source="RATES")
    state = {"done": [], "running": [], "failed": [], "left": []}
    spent = left = 0.0
    limited = []
    for sample, seed in campaign.runs():
        folder = run_dir(out, sample, seed)
        cost = run_cost(folder, campaign.cores_per_run)
        spent += cost["core_hours"]
        if os.path.exists(os.path.join(folder, "run.json")):
            state["done"].append((sample, seed))
            if cost["states_eq"] < cost["stages"]:
                limited.append(f"{sample} seed {seed}: {cost['stages'] - cost['states_eq']} "
                               "state(s) not in equilibrium")
            continue
        left += run_hours(campaign, rates, sample, cost["stages"], cost["prepared"])
        if _running(folder):
            state["running"].append((sample, seed))
        elif os.path.exists(os.path.join(folder, "failed.json")):
            state["failed"].append((sample, seed))
        else:
            state["left"].append((sample, seed))
    return campaign, state, spent, left, limited, rates


def _running(folder):
    path = os.path.join(folder, "running.json")
    if not os.path.exists(path):
        return False
    try:
        with open(path) as f:
            mark = json.load(f)
    except (OSError, ValueError):
        return False
    if mark.get("host") == socket.gethostname() and not mark.get("slurm_job"):
        try:
            os.kill(int(mark["pid"]), 0)
        except (OSError, ValueError, KeyError):
            return False
    return True


def report(out):
    """DIR/summary.md and its text."""
    campaign, state, spent, left, limited, rates = status(out)
    n = len(campaign.runs())
    lines = [f"# Campaign {campaign.name} ({out})", "",
             f"{campaign.description}; N = {campaign.N}, {campaign.specimens} specimens per "
             f"sample, preset {campaign.preset}, {campaign.layout} per run.", "",
             f"- runs: {n}: {len(state['done'])} done, {len(state['running'])} running, "
             f"{len(state['failed'])} failed, {len(state['left'])} left",
             f"- core-hours so far: {spent:.3f}; estimated left: {left:.3f} "
             f"(rates {rates['source']})"]
    for key in ("failed", "running"):
        if state[key]:
            lines.append(f"- {key}: " + ", ".join(f"{x} seed {k}" for x, k in state[key]))
    if state["failed"]:
        lines.append("  (logs in logs/SAMPLE-seedK.log; the same command reruns them)")
    if limited:
        lines.append("- states not in equilibrium (left out of the ensembles): "
                     + "; ".join(limited))
    lines += ["", "| series | parameter | samples | figures |", "|---|---|---|---|"]
    for name, s in campaign.series.items():
        drawn = os.path.exists(os.path.join(out, "series", name, "series.csv"))
        waiting = [x for x in s["samples"] if not all(
            os.path.exists(os.path.join(run_dir(out, x, k), "run.json"))
            for k in campaign.seeds)]
        cell = (f"series/{name}/" if drawn and not waiting else
                "waiting for " + ", ".join(waiting) if waiting else "not drawn yet")
        lines.append(f"| {name} | {s['parameter']} | {', '.join(s['samples'])} | {cell} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(text)
    return text, state


# ------------------------------------------------------------------------- the workflow

def snakemake_argv(out, cores=None, slurm=False, jobs=None, dry_run=False):
    argv = ["snakemake", "--snakefile", SNAKEFILE, "--directory", os.path.abspath(out),
            "--config", f"campaign={os.path.abspath(os.path.join(out, 'campaign.json'))}",
            f"route={'slurm' if slurm else 'local'}", "--keep-going", "--rerun-incomplete",
            "--rerun-triggers", "mtime", "--latency-wait", "30"]
    if slurm:
        argv += ["--slurm", "--jobs", str(jobs or 100), "--max-status-checks-per-second", "1"]
    else:
        argv += ["--cores", str(cores or os.cpu_count() or 1)]
    if dry_run:
        argv += ["--dry-run"]
    return argv


def _owner_alive(out):
    path = os.path.join(out, "driver.pid")
    try:
        with open(path) as f:
            host, pid = f.read().split()
    except (OSError, ValueError):
        return False
    if host != socket.gethostname():
        return True
    try:
        os.kill(int(pid), 0)
    except (OSError, ValueError):
        return False
    return True


def _interrupt_with_parent():
    """In Snakemake's process: a SIGINT when the driver dies, however it dies (Snakemake
    then stops its jobs, locally or with scancel, as on Ctrl-C)."""
    import ctypes
    PR_SET_PDEATHSIG = 1
    ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGINT)
    # a driver started in the background of a shell ignores SIGINT; Snakemake must not
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _echo_progress(out, done, period=1.0):
    """Print the lines that runs append to DIR/progress.log (the runs' own output goes to
    their logs), until done is set."""
    path = os.path.join(out, "progress.log")
    pos = os.path.getsize(path) if os.path.exists(path) else 0
    while True:
        finished = done.wait(period)
        if os.path.exists(path):
            with open(path) as f:
                f.seek(pos)
                text = f.read()
                pos = f.tell()
            for line in text.splitlines():
                print(line.split(" ", 2)[-1], flush=True)
        if finished:
            return


def run(campaign, out, cores=None, slurm=False, jobs=None, dry_run=False):
    """Run (or dry-run) the campaign through Snakemake; returns its exit status."""
    claim(campaign, out)
    if _owner_alive(out):
        raise CampaignError(f"{out}: another wetgran_campaign.py is running this campaign")
    os.makedirs(os.path.join(out, "logs"), exist_ok=True)
    argv = snakemake_argv(out, cores, slurm, jobs, dry_run)
    if dry_run:
        return subprocess.call(argv)
    with open(os.path.join(out, "driver.pid"), "w") as f:
        f.write(f"{socket.gethostname()} {os.getpid()}\n")
    try:
        # a lock left by a killed Snakemake of this folder (no driver is alive: checked)
        subprocess.run(argv + ["--unlock"], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=False)
        total, lines = estimate(campaign, measured_rates(out))
        print(f"campaign {campaign.name} in {out}: {len(campaign.runs())} runs "
              f"({'Slurm' if slurm else f'{cores or os.cpu_count()} cores here'}); "
              + lines[1].split(";")[0], flush=True)
        log = os.path.join(out, "logs", "snakemake.log")
        done = threading.Event()
        echo = threading.Thread(target=_echo_progress, args=(out, done), daemon=True)
        echo.start()
        with open(log, "a") as f:
            # Snakemake's Slurm executor reads $USER (absent in some batch environments)
            env = dict(paths.python_env(), USER=os.environ.get("USER") or getpass.getuser())
            child = subprocess.Popen(argv, stdout=f, stderr=subprocess.STDOUT, env=env,
                                     preexec_fn=_interrupt_with_parent)

            def forward(signum, frame):
                child.send_signal(signal.SIGINT)

            signal.signal(signal.SIGTERM, forward)
            try:
                rc = child.wait()
            except KeyboardInterrupt:
                # Ctrl-C reached Snakemake too (one process group); else pass it on
                try:
                    rc = child.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    child.send_signal(signal.SIGINT)
                    rc = child.wait()
        done.set()
        echo.join()
        text, state = report(out)
        print(text.split("\n| series")[0].rstrip())
        if rc and not state["failed"]:
            print(f"Snakemake exited with {rc}: see {log}", file=sys.stderr)
        return 1 if rc or state["failed"] else 0
    finally:
        with contextlib.suppress(OSError):
            os.remove(os.path.join(out, "driver.pid"))


def figures(out):
    """Ensembles of every complete sample and the figures of every complete series."""
    campaign = from_folder(out)
    complete = [x for x in campaign.samples if all(
        os.path.exists(os.path.join(run_dir(out, x, k), "run.json")) for k in campaign.seeds)]
    for x in complete:
        wetgran_series.ensemble(out, x)
    for name in campaign.series:
        if all(x in complete for x in campaign.series[name]["samples"]):
            wetgran_series.draw(out, campaign, name)
    return report(out)[0]


# ------------------------------------------------------------------------------- CLI

def _setting(text):
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got '{text}'")
    return key, value


def main(argv=None, prog="wetgran_campaign.py"):
    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n", 2)[2])
    sub = ap.add_subparsers(dest="command", required=True)

    def sized(p):
        p.add_argument("campaign", help="campaign file or shipped name (smoke, thesis-ch3, "
                                        "thesis-ch4)")
        p.add_argument("--N", type=int, help="grains per specimen (overrides the file)")
        p.add_argument("--specimens", type=int, help="specimens (seeds 1..S) per sample")
        p.add_argument("--ranks", type=int, help="MPI ranks per run")
        p.add_argument("--threads", type=int, help="OpenMP threads per rank")
        p.add_argument("--pmax", type=float, help="largest P* of every run")
        p.add_argument("--series", help="only these series (comma-separated names)")
        p.add_argument("--set", dest="settings", action="append", default=[],
                       type=_setting, metavar="KEY=VALUE",
                       help="a wetgran_study.py option of every run (as under options:, "
                            "e.g. max-steps=200000; repeatable)")
        return p

    sized(sub.add_parser("check", help="validate a campaign file and list its runs"))
    p = sized(sub.add_parser("estimate", help="the core-hours of a campaign"))
    p.add_argument("--rates", metavar="DIR", help="use the rates measured in this campaign "
                                                  "folder (default: RATES)")
    p = sized(sub.add_parser("run", help="run the campaign through Snakemake"))
    p.add_argument("--out", help="campaign folder (default campaign-NAME-N<N>)")
    p.add_argument("--cores", type=int, help="cores used here (default: all)")
    p.add_argument("--slurm", action="store_true", help="one Slurm job per run")
    p.add_argument("--jobs", type=int, help="Slurm jobs at once (100)")
    p.add_argument("--dry-run", action="store_true", help="what Snakemake would run")
    sub.add_parser("status", help="progress of a campaign folder").add_argument("out")
    sub.add_parser("figures", help="ensembles and series figures").add_argument("out")
    p = sub.add_parser("run-one", help="one run (the Snakefile's rule)")
    p.add_argument("out")
    p.add_argument("sample")
    p.add_argument("seed", type=int)
    p.add_argument("--prepare", action="store_true",
                   help="only its preparation, which other runs share (the rule prepare)")
    args = ap.parse_args(argv)
    try:
        # the campaign files are YAML; the ensembles' and series' figures need numpy and
        # matplotlib (run-one: the study checks its own)
        needs.check(("yaml",) if args.command in ("check", "estimate", "run-one") else
                    ("yaml", "numpy", "matplotlib"), f"'{args.command}'", CampaignError)
        if args.command == "run-one":
            return run_one(args.out, args.sample, args.seed, args.prepare)
        if args.command in ("status", "figures"):
            if args.command == "figures":
                print(figures(args.out), end="")
            else:
                print(report(args.out)[0], end="")
            return 0
        campaign = load(args.campaign, args.N, args.specimens, args.ranks, args.pmax,
                        args.series, args.settings, args.threads)
        if args.command == "check":
            print(f"{campaign.source}: campaign {campaign.name}, {len(campaign.series)} series,"
                  f" {len(campaign.samples)} samples, {len(campaign.runs())} runs")
            for source, takers in campaign.shared_preparations().items():
                print(f"  {source}: prepares the specimens of {', '.join(takers)} too "
                      "(the same preparation, another loading mode)")
            for sample, seed in campaign.runs():
                print(f"  {sample} seed {seed}: wetgran_study.py "
                      + " ".join(campaign.run_argv(
                          DEFAULT_OUT.format(name=campaign.name, N=campaign.N), sample, seed)))
            return 0
        if args.command == "estimate":
            _, lines = estimate(campaign, measured_rates(args.rates) if args.rates else None)
            print("\n".join(lines))
            return 0
        out = args.out or DEFAULT_OUT.format(name=campaign.name, N=campaign.N)
        if args.slurm and args.cores:
            raise CampaignError("--cores is for the local route; with --slurm give --jobs")
        return run(campaign, out, args.cores, args.slurm, args.jobs, args.dry_run)
    except CampaignError as err:
        print(f"{prog}: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
