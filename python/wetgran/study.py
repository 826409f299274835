#!/usr/bin/python3
"""Run a named sample of the WETGRAN study (SCENES.md 3), one LAMMPS run per stage, resumably.

Preparation, loading program, table and figures of one sample:

    wetgran_study.py SAMPLE [--cells n | --N N] [--np K] [--pmax P] [--out DIR] [--lmp PATH]
                     [--preset thesis|damped|quick] [--loops P[:Q],...] [--dry-at P] ...
    wetgran_study.py SAMPLE --seeds 1-8 [--jobs J] [options]   an ensemble of specimens
    wetgran_study.py --list                 the sample names of SCENES.md 3
    wetgran_study.py SAMPLE --show          the sample and its program, without running

Sample names (SCENES.md 3; examples/study/README.md):

    F<ff>[O][R<r>]V<v>Vm<m>      monodisperse, Phi_0 = ff/100 (two digits, 10 ... 48)
    Po[O][R<r>]V<v>Vm<m>         polydisperse (p(d) ~ d^-3, d_max = 2 d_min), Phi_0 = 0.24

    O        oedometric (x under stress sigma_1, y and z fixed, I <= 1e-3); else isotropic
    R<r>     linear contacts with rolling and pivoting resistance (K_N/d = 400 GPa,
             K_T = K_N, K_R = K_P = 0.025 K_N d^2), mu_R/d = mu_P/d =
             R1 0.004, R2 0.02, R3 0.1, R4 0.5; P*_max 1e3 by default; else Hertz, no RPR
    V<v>     agitation V_0/V*: V1 0.2041, V2 0.4082, V3 1.2247, V4 4.0825, V5 12.2474,
             V6 40.8248
    Vm<m>    meniscus volume V_m/d^3 (polydisperse: of a pair of d_min grains):
             Vm1 1e-2, Vm2 5e-3, Vm3 1e-3, Vm4 5e-4, Vm5 2.5e-4, Vm6 1.25e-4, Vm7 6.25e-5,
             Vm8 3.13e-5, Vm9 1.56e-5, Vm10 7.8e-6
    e.g. F30V1Vm3 (the reference), F45V1Vm3, F30V6Vm3, F30V1Vm7, PoV3Vm3, F30R2V1Vm3,
         F30R4V2Vm3, F30OV1Vm3.

Program (SCENES.md 2): stage 0 prepares the specimen (examples/study/in.prepare); then one
stage (examples/study/in.stage) per prescribed P* (sigma_1* for O samples) from --pmin
(1e-3) up to --pmax by factors 10^(1/4), and back down to --pmin. --loops P:Q adds an
unload-reload loop from P down to Q (default P/100) and back to P on the way up;
--dry-at P removes the capillary forces at P on the way up and then unloads (dry) to
--pmin. Protocol (--preset, doc/results.md): "thesis" (the default) is the thesis' protocol
(SCENES.md 1.5): the physical stiffness from the aggregation on, only the contact damping
while the contact network still changes (undamped windows of --prep-quench steps in the
aggregation, --quench in the stages), a cell of
the total grain mass (--mfac 1), criterion 4 on the total kinetic energy per grain
(--energy total); background damping (--tvisc) only quenches, once the network no longer
rearranges, the elastic vibrations that the contact damping cannot reach (without it no
state reaches the kinetic criterion: doc/results.md). "damped" prepares at E/100
(--prep-soft 0.01; the first stage raises the stiffness in steps, in.stage), adds the
background damping from the start (--quench 0) and uses a light cell (--mfac 0.03) and the
translational kinetic energy; "quick" is damped with E (or K_N) times 0.01 while the
largest P* so far is at most --pswitch (32). Polydisperse samples use the Soulie capillary
law (the thesis, 3.2.2.3; --var law=maugis for the other).
How a stage reaches equilibrium (levers measured against the default as paired ensembles,
doc/benchmarks.md): --cundall G puts Cundall's local damping (fix damping/cundall) in place
of the viscous background damping, --pramp N ramps each stage's stress from the previous
P* over N steps.
The time step is 0.25 (--dtfrac) of the critical step of the stiffest contact present, reset
every 100 steps (--dtauto, fix wetgran/timestep); --dtauto 0 fixes it per stage at the
critical step of the overlap --dtoverlap (the one overlap of the time step: the pair's
check and the fix's floor).

Each stage runs LAMMPS once (mpirun -np K when --np K > 1), from the restart file of the
previous stage, and is completed when its restart file, dumps and table row have been
renamed into place (row last). Killed at any point, the same command resumes after the
last completed stage; the table then equals that of an uninterrupted run (all columns but
wall_s). DIR/study.json records the settings; a different command on the same DIR is an
error (use another --out, or --fresh to start over).

--specimen DIR2 takes stage 0, the prepared specimen, from the study folder DIR2 (same
sample, size and seed): the same specimen loaded with other settings (--tvisc, --dtfrac,
--mfac, ...), which separates their effect from the chaotic scatter between specimens. DIR2
may also hold a sample that differs only in the loading mode (F30V1Vm3 for F30OV1Vm3): one
prepared specimen loaded isotropically and oedometrically (thesis 4.2); then every
variable of its preparation (in.prepare's, from DIR2/study.json, and the ranks) must be
those of this study, or it is refused naming the variables that differ.

The preparation ends when all grains form one cluster and the equilibrium criterion holds
(SCENES.md 1.3), or at its step limit (--prep-max-steps). A specimen that missed either
criterion is not the thesis' specimen: the study stops before loading it, unless
--load-unfinished is given; then its states are loaded and marked (states.csv column
preparation_met = 0; the ensembles' members.csv likewise).

--branch-from DIR2 takes from the study folder DIR2 (same sample, size, seed and settings)
the stages this study's program shares with DIR2's: its beginning up to the first stage
where the two programs part, e.g. the primary curve up to the start of a loop (--loops) or
of a drying (--dry-at). Those stages are not run again: their rows, logs and dumps are
copied, and the next stage starts from DIR2's restart of the last shared stage (DIR2 run
with --keep-restarts -1 keeps one for every stage; otherwise the branch starts from the
last shared stage that still has one and runs the rest). The table equals that of the same
command run without --branch-from (all columns but wall_s).

Outputs in DIR (default study-SAMPLE-N<N>):
  states.csv        one row per equilibrium state (columns: examples/study/README.md)
  prepare.csv, scales.csv   the prepared specimen and its scales (F_0, P_unit, V*, ...)
  stages/NNN.*      per stage: restart, LAMMPS log, row, grains dump, pairs dump
  figures/          compression.png (e vs log P*), coordination.png, k0.png (O samples),
                    lambda_fit.png (--fit), through tools/wetgran_plots.py
"""

import argparse
import csv
import glob
import io
import json
import os
import re
import shutil
import signal
import sys
import tempfile
import threading
import time

from . import costs
from . import needs
from . import paths
from . import regimes
from . import runner as wl
from . import settings
from .errors import StudyError
from .names import GRAMMAR, parse_name, series
from .program import build_program, kappa_unit, stiffness
from .state import preparation_missed
from .paths import STUDY

# the files of one stage's LAMMPS run, named by the driver (in.prepare and in.stage
# variables): its restart, table row, dumps of the grains and pairs, progress lines
OUTPUTS = ("restart", "row", "grains", "pairs", "progress")
# steps after which a stage's progress lines are printed (a stage that creeps)
PROGRESS_AFTER = 100000
# matplotlib is not thread-safe: the members of an ensemble (--jobs > 1, one thread each)
# draw their figures one at a time
FIGURE_LOCK = threading.Lock()

# ------------------------------------------------------------------------ running LAMMPS

_KNOWN = {}


def script_known(script):
    """The variables a -var may set in examples/study/SCRIPT (wetgran_lammps)."""
    if script not in _KNOWN:
        _KNOWN[script] = set(wl.script_variables(os.path.join(STUDY, script),
                                                 {"dir": STUDY}).known)
    return _KNOWN[script]


def _fmt_time(seconds):
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


def _die_with_parent():
    """In the child before exec: SIGTERM when the parent (the driver) exits."""
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)   # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _replace(src, dst):
    os.replace(src, dst)


def _write_atomic(path, text):
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


RECORDED = "recorded {theirs}, now {mine}"     # a folder's settings against this command's
THERE = "{theirs} there, {mine} here"            # another folder's against this study's


def differences(theirs, mine, form=RECORDED, skip=(), show=repr, name=str):
    """The lines of a message naming every key whose value differs between two settings
    dicts (keys in SKIP left out), '  KEY: ' and FORM; empty when none differs."""
    keys = [k for k in sorted(set(mine) | set(theirs))
            if k not in skip and mine.get(k) != theirs.get(k)]
    return "\n".join(f"  {name(k)}: " + form.format(theirs=show(theirs.get(k)),
                                                     mine=show(mine.get(k))) for k in keys)


# the run settings of a manifest written before they existed: their value then
RUN_LEGACY = {"threads": 1}


def check_settings(manifest, mine, what):
    """Records the settings in the manifest file, or checks them against the recorded ones:
    StudyError listing every difference (a folder resumes only with the same command)."""
    if not os.path.exists(manifest):
        _write_atomic(manifest, json.dumps(mine, indent=1) + "\n")
        return
    with open(manifest) as f:
        theirs = {**settings.legacy_values(),
                  **{k: v for k, v in RUN_LEGACY.items() if k in mine}, **json.load(f)}
    lines = differences(theirs, mine)
    if lines:
        raise StudyError(f"{os.path.dirname(manifest)} holds {what} with other settings:\n"
                         f"{lines}\ngive the same options to resume, another --out, or --fresh")


def filter_pairs(src, dst):
    """Copies a dump local of the pairs, keeping the interacting ones (gap <= 0 or a
    bridge): the distant pairs without a bridge are the bulk of the pair list."""
    with open(src) as f:
        lines = f.read().splitlines()
    out, i = [], 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("ITEM: NUMBER OF"):
            count_at = len(out)
            out += [line, lines[i + 1]]
            i += 2
            continue
        if line.startswith("ITEM: BONDS") or line.startswith("ITEM: ENTRIES"):
            cols = line.split()[2:]
            gap, bridge = cols.index("c_gap"), cols.index("c_bridge")
            n = int(out[count_at + 1])
            rows = lines[i + 1:i + 1 + n]
            keep = [r for r in rows if float(r.split()[gap]) <= 0 or float(r.split()[bridge]) > 0]
            out[count_at + 1] = str(len(keep))
            out.append(line)
            out += keep
            i += 1 + n
            continue
        out.append(line)
        i += 1
    tmp = f"{dst}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        f.write("\n".join(out) + "\n")
    os.replace(tmp, dst)


class Study:
    def __init__(self, args, sample):
        self.args, self.sample = args, sample
        self.out = os.path.abspath(args.out)
        self.stages_dir = os.path.join(self.out, "stages")
        self.program = build_program(args.pmin, args.pmax, args.loops, args.dry_at)
        if args.cohesionless:
            # the cohesionless reference: every stage without capillary forces
            for s in self.program:
                s["dry"] = 1
        self._efac = None
        self.child = wl.Child()
        self.tag = ""        # prefix of the progress lines (the seed, in an ensemble)
        self.check_vars()

    @property
    def efac(self):
        """E factors: [preparation (at most that of stage 1), stage 1, stage 2, ...]; with
        --kappa from the specimen's scales (specimen_scales())."""
        if self._efac is None:
            a = self.args
            unit = (kappa_unit(self.specimen_scales(), bool(self.sample.rpr), a.var, a.kappa)
                    if a.kappa > 0 else 0.0)
            factors = stiffness(self.program, a.soft, a.pswitch, a.kappa, unit)
            # the preparation at most at prep_soft (a stiffer stage 1 raises it in steps)
            self._efac = [min(factors[0], a.prep_soft)] + factors
        return self._efac

    def specimen_scales(self):
        """The scales of the specimen (F_0, P_unit, <d>, ...): its scales.csv, that of
        --specimen, or, before the preparation, those of its grains on the lattice
        (in.prepare only=scales: the same grains and pair coefficients)."""
        for folder in (self.out, self.args.specimen, self.args.branch_from):
            if folder and os.path.exists(os.path.join(folder, "scales.csv")):
                with open(os.path.join(folder, "scales.csv")) as f:
                    return next(csv.DictReader(f))
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "scales.csv")
            variables = dict(self.lammps_vars("in.prepare"), only="scales", scales=path)
            self.lammps("in.prepare", variables, "none", "the specimen's scales", cwd=tmp)
            with open(path) as f:
                return next(csv.DictReader(f))

    def say(self, *items, **kw):
        kw.setdefault("flush", True)
        print(self.tag + " ".join(str(x) for x in items), **kw)

    # settings that determine the results: a rerun must give the same ones
    def settings(self):
        a = self.args
        return {"sample": self.sample.name, "cells": a.cells, "N": 4 * a.cells ** 3,
                "np": a.np, "threads": a.threads, "pmin": a.pmin, "pmax": a.pmax, "loops": [list(x) for x in a.loops],
                "dry_at": a.dry_at, **settings.manifest(a), "seed": a.seed, "dumps": a.dumps,
                "vars": dict(sorted(a.var.items())),
                "specimen": os.path.abspath(a.specimen) if a.specimen else None,
                "branch_from": os.path.abspath(a.branch_from) if a.branch_from else None}

    def path(self, n, kind):
        return os.path.join(self.stages_dir, f"{n:03d}.{kind}")

    def lock(self):
        """One driver per folder: an exclusive lock on DIR/.lock, held while running (the
        kernel releases it when the driver dies)."""
        import fcntl
        os.makedirs(self.stages_dir, exist_ok=True)
        self._lock = open(os.path.join(self.out, ".lock"), "w")
        try:
            fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            raise StudyError(f"another wetgran_study.py is running on {self.out}") from None

    def check_manifest(self):
        self.lock()
        check_settings(os.path.join(self.out, "study.json"), self.settings(), "a study")
        for stale in glob.glob(os.path.join(self.stages_dir, "*.tmp*")) + \
                glob.glob(os.path.join(self.out, "*.tmp*")):
            os.remove(stale)

    def completed(self, n):
        return os.path.exists(self.path(n, "row.csv"))

    def lammps_vars(self, script=None):
        """The variables of every run of SCRIPT: the folder, size, seed, the sample's and the
        --var values that SCRIPT uses (none when SCRIPT is None)."""
        a = self.args
        v = {"dir": STUDY, "cells": str(a.cells), "seed": str(a.seed)}
        v.update(self.sample.lammps_vars())
        if script:
            v.update({k: x for k, x in a.var.items() if k in script_known(script)})
        return v

    def check_vars(self):
        """StudyError for a --var that neither in.prepare nor in.stage uses (a misspelt name
        would otherwise leave the script's default), or one the driver sets from its own
        options."""
        placeholders = dict.fromkeys(OUTPUTS, "-")
        driven = set(self.prepare_vars(placeholders, "-", [1.0])) | set(
            self.stage_vars(1, placeholders, {"F0": "0", "P_unit": "0"}, [1.0, 1.0])) | {
            "dir", "cells", "seed", "only"}
        given = set(self.args.var)
        known = script_known("in.prepare") | script_known("in.stage")
        unknown = sorted(given - known)
        if unknown:
            raise StudyError(f"--var {', '.join(unknown)}: no such variable in "
                             f"examples/study (in.prepare, in.stage and the files they "
                             f"include); --var may set: {' '.join(sorted(known - driven))}")
        if given & driven:
            raise StudyError(f"--var {', '.join(sorted(given & driven))}: set by the driver "
                             "from its options (wetgran_study.py --help)")

    def lammps(self, script, variables, log, label, cwd=None):
        """Runs examples/study/SCRIPT once (in the stages folder, or cwd; mpirun -np K when
        --np K > 1); the text of its log."""
        a = self.args
        cmd = wl.command(a.lmp, os.path.join(STUDY, script), variables, log=log,
                         screen="none", np=a.np, mpirun=a.mpirun,
                         mpi_args=wl.mpi_binding(a.np, a.threads, a.oversubscribe),
                         args=wl.thread_args(a.threads))
        # LAMMPS (or mpirun) stays in the driver's process group (Ctrl-C stops both) and gets
        # SIGTERM when the driver dies, also by SIGKILL (Linux prctl PR_SET_PDEATHSIG)
        try:
            return self.child.run(cmd, cwd=cwd or self.stages_dir, log=log, label=label,
                                  preexec_fn=_die_with_parent).log
        except wl.LammpsError as err:
            raise StudyError(str(err)) from None

    def lammps_followed(self, script, variables, log, label, progress, line):
        """lammps(), calling line(text) for each line the run appends to the file progress
        (removed after the run); the text of its log."""
        with wl.Follow(progress, line):
            text = self.lammps(script, variables, log, label)
        if os.path.exists(progress):
            os.remove(progress)
        return text

    def kill_child(self):
        self.child.kill()

    # -------------------------------------------------------------------------- stages

    def prepare_vars(self, names, scales, efac):
        """The variables of in.prepare that the driver sets from its options: names of the outputs (restart, row, grains, pairs),
        scales the path of the scales table, efac the E factors."""
        return {**settings.script_vars(self.args, "in.prepare"), "efac": f"{efac[0]:g}",
                "restart": names["restart"], "row": names["row"], "scales": scales,
                "progress": names["progress"], "dumps": "1" if self.dump_state(None) else "0",
                "grains": names["grains"], "pairs": names["pairs"]}

    def stage_vars(self, n, names, sc, efac):
        """The variables of in.stage for stage n that the driver sets from its options: names of the outputs, sc the specimen's
        scales, efac the E factors."""
        s = self.program[n - 1]
        return {
            **settings.script_vars(self.args, "in.stage"),
            "in": self.path(n - 1, "restart"), "out": names["restart"],
            "pstar": f"{s['P_star']:.10g}", "mode": self.sample.mode.script,
            "pstar_prev": f"{self.program[n - 2]['P_star'] if n > 1 else 0:.10g}",
            "efac": f"{efac[n]:g}", "efac_prev": f"{efac[n - 1]:g}",
            "dry": str(s["dry"]), "F0": sc["F0"], "punit": sc["P_unit"],
            "row": names["row"], "progress": names["progress"], "header": "1", "state": str(n),
            "branch": s["branch"], "dumps": "1" if self.dump_state(s) else "0",
            "grains": names["grains"], "pairs": names["pairs"]}

    def prepare(self):
        n = 0
        tag = f"tmp{os.getpid()}"
        names = {k: self.path(n, f"{k}.{tag}") for k in OUTPUTS}
        scales_tmp = os.path.join(self.out, f"scales.csv.{tag}")
        log = self.path(n, "log")
        variables = dict(self.lammps_vars("in.prepare"),
                         **self.prepare_vars(names, scales_tmp, self.efac))
        start = time.time()
        self.lammps_followed("in.prepare", variables, log, "preparation", names["progress"],
                             PrepareProgress(self, start).line)
        wall = time.time() - start
        # scales.csv first: stage 0 counts as completed once its row exists (commit)
        _replace(scales_tmp, os.path.join(self.out, "scales.csv"))
        self.commit(n, names, wall, {"loop": 0})
        self.copy_prepare_row()
        return wall

    # in.prepare's variables that name its outputs or say which to write: they do not change
    # the prepared specimen
    PREPARE_OUTPUTS = OUTPUTS + ("dir", "scales", "dumps", "only")

    def preparation(self):
        """What determines the prepared specimen: every variable the driver passes to
        in.prepare (the sample's, the size and seed, the settings that reach in.prepare, the
        E factor of the preparation, the --var values in.prepare uses) but those of its
        outputs, and the number of ranks and threads (the aggregation is chaotic: 1 and 2
        ranks part, and so do 1 and 2 threads, which sum the forces in another order)."""
        placeholders = dict.fromkeys(OUTPUTS, "-")
        v = dict(self.lammps_vars("in.prepare"), **self.prepare_vars(placeholders, "-",
                                                                      self.efac))
        out = {k: x for k, x in v.items() if k not in self.PREPARE_OUTPUTS}
        out["np (MPI ranks)"] = str(self.args.np)
        if self.args.threads > 1:
            out["threads (OpenMP per rank)"] = str(self.args.threads)
        return out

    @staticmethod
    def preparation_source(name):
        """The option behind in.prepare's variable NAME, for the messages."""
        by_variable = {v: s.option for s in settings.SETTINGS
                       for v in s.scripts.get("in.prepare", ())}
        if name in by_variable:
            return f" ({by_variable[name]})"
        if name == "efac":
            return " (the preparation's stiffness factor: --prep-soft, --soft, --kappa)"
        if name in ("phi0", "poly", "vm", "v0", "rpr", "mur"):
            return " (the sample)"
        if name in ("cells", "seed"):
            return f" (--{name})"
        return " (--var)" if name in script_known("in.prepare") else ""

    @classmethod
    def from_manifest(cls, folder, recorded):
        """The Study of a study folder as its study.json RECORDED describes it (its options as
        its driver had them), to derive its variables: StudyError when the record lacks an
        entry (a folder of an older version)."""
        # what the preparation's variables derive from: the program (the E factor of the
        # preparation is at most that of stage 1), the stiffness schedule, the settings
        # that reach in.prepare
        keys = ["sample", "cells", "np", "pmin", "pmax", "loops", "dry_at", "seed", "dumps",
                "vars", "soft", "pswitch", "kappa", "prep_soft"] + [
            s.name for s in settings.SETTINGS if "in.prepare" in s.scripts]
        missing = [k for k in keys if k not in recorded]
        if missing:
            raise StudyError(f"{folder}: its study.json does not record "
                             f"{', '.join(missing)} (a folder of an older version): cannot "
                             "tell how its specimen was prepared")
        # a setting newer than the folder that in.prepare does not see: any value will do
        a = argparse.Namespace(preset=settings.DEFAULT_PRESET,
                               **dict.fromkeys(s.name for s in settings.SETTINGS))
        settings.apply_preset(a, bool(parse_name(recorded["sample"]).rpr))
        for k in keys:
            setattr(a, k, recorded[k])
        a.loops = [tuple(x) for x in recorded["loops"]]
        a.var = dict(recorded["vars"])
        a.out, a.specimen = folder, recorded.get("specimen")
        a.branch_from = recorded.get("branch_from")
        a.lmp, a.mpirun, a.oversubscribe = paths.default_lmp(), "mpirun", False
        a.threads = recorded.get("threads", RUN_LEGACY["threads"])
        return cls(a, parse_name(recorded["sample"]))

    def adopt_specimen(self):
        """Stage 0 copied from --specimen (check_specimen() first)."""
        start = time.time()
        self.copy_stages(self.check_specimen(), 0)
        return time.time() - start

    def copy_stages(self, src, last):
        """Stages 0..LAST of the study folder SRC copied here, with its scales.csv: rows,
        logs and dumps, the restarts of stages 0 and LAST (each stage's row last: a stage
        counts as completed once its row exists)."""
        os.makedirs(self.stages_dir, exist_ok=True)
        copies = [(os.path.join(src, "scales.csv"), os.path.join(self.out, "scales.csv"))]
        for n in range(last + 1):
            kinds = ["grains.dump", "pairs.dump", "log"] + (
                ["restart"] if n in (0, last) else []) + ["row.csv"]
            copies += [(os.path.join(src, "stages", f"{n:03d}.{k}"), self.path(n, k))
                       for k in kinds]
        for source, target in copies:
            if os.path.exists(source):
                tmp = f"{target}.tmp{os.getpid()}"
                shutil.copyfile(source, tmp)
                os.replace(tmp, target)
        self.copy_prepare_row()

    def check_specimen(self, quiet=False):
        """The study folder --specimen, checked: the same prepared specimen, loaded
        with other stage settings (damping, time step, cell mass, ...) when it is a folder of
        the same sample, or loaded in another mode (isotropic, oedometric) when it is one of
        a sample that differs only in its loading mode (F30V1Vm3 and F30OV1Vm3); there every
        variable of the preparation must be the same (preparation())."""
        src = os.path.abspath(self.args.specimen)
        manifest = os.path.join(src, "study.json")
        if not os.path.exists(manifest):
            raise StudyError(f"--specimen {src}: not a study folder (no study.json)")
        with open(manifest) as f:
            theirs = json.load(f)
        mine = self.settings()
        other = theirs.get("sample")
        twin = False
        if other != mine["sample"]:
            try:
                twin = self.sample.mode_twin(parse_name(str(other)))
            except StudyError:
                twin = False
            if not twin:
                raise StudyError(f"--specimen {src}: sample is {other!r}, this study has "
                                 f"{mine['sample']!r} (the specimen of the same sample, or of "
                                 "one that differs only in the loading mode)")
        for key in ("cells", "seed"):
            if theirs.get(key) != mine[key]:
                raise StudyError(f"--specimen {src}: {key} is {theirs.get(key)!r}, "
                                 f"this study has {mine[key]!r}")
        stage0 = lambda kind: os.path.join(src, "stages", f"000.{kind}")    # noqa: E731
        if not (os.path.exists(stage0("row.csv")) and os.path.exists(stage0("restart"))):
            raise StudyError(f"--specimen {src}: its preparation (stages/000) is not complete")
        if twin:
            # the other mode's specimen: prepared exactly as this study would prepare it, by
            # the folder that prepared it (DIR2 may itself have taken it from another)
            origin, recorded = src, theirs
            for _ in range(32):
                if not recorded.get("specimen"):
                    break
                origin = recorded["specimen"]
                try:
                    with open(os.path.join(origin, "study.json")) as f:
                        recorded = json.load(f)
                except (OSError, ValueError):
                    raise StudyError(f"--specimen {src}: its specimen comes from {origin}, "
                                     "which is no longer a study folder: cannot tell how it "
                                     "was prepared") from None
            theirs_prep = self.from_manifest(origin, recorded).preparation()
            mine_prep = self.preparation()
            lines = differences(
                theirs_prep, mine_prep, THERE,
                show=lambda v: "unset (the script's default)" if v is None else repr(v),
                name=lambda k: k + self.preparation_source(k))
            if lines:
                where = f" (in {origin})" if origin != src else ""
                raise StudyError(f"--specimen {src}: the specimen of {other} was prepared"
                                 f"{where} otherwise than {mine['sample']} would be; "
                                 f"in.prepare's variables differ:\n{lines}")
            if not quiet:
                self.say(f"prepared specimen: that of {other} in {src} (the same "
                         f"preparation, loaded {self.sample.mode.name})")
        return src

    # the settings of a study that its program derives from, or that do not change the
    # stages it runs: the stages a branch shares with its source are compared one by one
    BRANCH_FREE = ("pmax", "loops", "dry_at", "dumps", "specimen", "branch_from")

    def check_branch(self, quiet=False):
        """The study folder --branch-from and the last of its stages to take: (folder, j) with
        stages 0..j shared with this study's program and j the last of them with a restart
        in the folder; StudyError when the folder's settings differ from this study's."""
        src = os.path.abspath(self.args.branch_from)
        manifest = os.path.join(src, "study.json")
        if not os.path.exists(manifest):
            raise StudyError(f"--branch-from {src}: not a study folder (no study.json)")
        with open(manifest) as f:
            theirs = {**settings.legacy_values(), **json.load(f)}
        mine = self.settings()
        lines = differences(theirs, mine, THERE, skip=self.BRANCH_FREE)
        if lines:
            raise StudyError(f"--branch-from {src}: a study with other settings (only the "
                             f"program, --pmax, --loops, --dry-at, may differ):\n{lines}")
        other = self.from_manifest(src, theirs)
        shared = 0        # stages 1..shared: the same stage, E factor included, and run
        for n, (s, t) in enumerate(zip(self.program, other.program), start=1):
            if s != t or self.efac[n] != other.efac[n] or not other.completed(n):
                break
            shared = n
        if not (other.completed(0) and os.path.exists(other.path(0, "restart"))):
            raise StudyError(f"--branch-from {src}: its preparation (stages/000) is not "
                             "complete")
        last = max(n for n in range(shared + 1)
                   if n == 0 or os.path.exists(other.path(n, "restart")))
        if not quiet:
            where = "the prepared specimen" if last == 0 else (
                f"stages 0-{last}, up to P* = {self.program[last - 1]['P_star']:g} "
                f"({self.program[last - 1]['segment']})")
            lost = (f"; the programs part after stage {shared}, whose restart {src} no "
                    "longer keeps (--keep-restarts -1 keeps all): stages "
                    f"{last + 1}-{shared} run again" if last < shared else "")
            self.say(f"branch: {where} taken from {src}{lost}")
        return src, last

    def adopt_branch(self):
        """Stages 0..j of --branch-from copied (check_branch() first)."""
        src, last = self.check_branch()
        start = time.time()
        self.copy_stages(src, last)
        steps = sum(self.row_value(n, "steps") for n in range(1, last + 1))
        wall = sum(self.row_value(n, "wall_s") for n in range(1, last + 1))
        self.say(f"branch: {last} stage(s) not run again ({int(steps)} steps, "
                 f"{_fmt_time(wall)} of their LAMMPS runs); copied in "
                 f"{time.time() - start:.1f} s")
        if last:
            self.write_table()
        return last

    def preparation_missed(self):
        """The criteria the prepared specimen (stage 0's row) missed, as text: several
        clusters, no equilibrium at the step limit; empty when it met both."""
        with open(self.path(0, "row.csv")) as f:
            row = next(csv.DictReader(f))
        return preparation_missed(row)

    def copy_prepare_row(self):
        src, dst = self.path(0, "row.csv"), os.path.join(self.out, "prepare.csv")
        if os.path.exists(src) and not os.path.exists(dst):
            tmp = f"{dst}.tmp{os.getpid()}"
            shutil.copyfile(src, tmp)
            os.replace(tmp, dst)

    def dump_state(self, stage):
        d = self.args.dumps
        if d == "all":
            return True
        if d == "none":
            return False
        if stage is None:
            return "0" in d.split(",")
        return any(abs(float(p) / stage["P_star"] - 1) < 1e-6 for p in d.split(",")
                   if p not in ("0",))

    def scales(self):
        with open(os.path.join(self.out, "scales.csv")) as f:
            return next(csv.DictReader(f))

    def stage(self, n):
        s = self.program[n - 1]
        tag = f"tmp{os.getpid()}"
        names = {k: self.path(n, f"{k}.{tag}") for k in OUTPUTS}
        log = self.path(n, "log")
        variables = dict(self.lammps_vars("in.stage"),
                         **self.stage_vars(n, names, self.scales(), self.efac))
        start = time.time()

        def progress(line):
            # a long stage reports every `report` steps of the run (in.stage): its creep
            # stays visible; the lines of its first steps say nothing yet
            m = re.match(r"STAGE progress: (\d+) of", line)
            if m and int(m.group(1)) >= PROGRESS_AFTER:
                self.say(f"  stage {n} {_fmt_time(time.time() - start)}: {line}")

        text = self.lammps_followed("in.stage", variables, log, f"stage {n}",
                                    names["progress"], progress)
        wall = time.time() - start
        warnings = [l for l in text.splitlines() if l.startswith("WARNING: stage step limit")]
        self.commit(n, names, wall, {"loop": s["loop"]})
        return wall, warnings

    def commit(self, n, names, wall, extra):
        """Moves the outputs of stage n into place, the row last: the stage counts as
        completed once its row file exists."""
        with open(names["row"]) as f:
            rows = list(csv.reader(f))
        if len(rows) != 2:
            raise StudyError(f"stage {n}: the row file {names['row']} has {len(rows)} lines")
        header, row = rows
        header += list(extra) + ["wall_s"]
        row += [str(v) for v in extra.values()] + [f"{wall:.2f}"]
        if os.path.exists(names["grains"]):
            _replace(names["grains"], self.path(n, "grains.dump"))
        if os.path.exists(names["pairs"]):
            filter_pairs(names["pairs"], self.path(n, "pairs.dump"))
            os.remove(names["pairs"])
        _replace(names["restart"], self.path(n, "restart"))
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerows([header, row])
        _write_atomic(self.path(n, "row.csv"), buf.getvalue())
        os.remove(names["row"])
        # restart files older than the previous stage are no longer needed, but for the
        # prepared specimen (stage 0, for --specimen)
        if self.args.keep_restarts >= 0:
            # the last one is always kept: the next stage starts from it
            for old in range(1, n - max(1, self.args.keep_restarts) + 1):
                p = self.path(old, "restart")
                if os.path.exists(p):
                    os.remove(p)

    def write_table(self):
        """states.csv from the rows of the completed stages (written whole, then renamed)."""
        rows, header = [], None
        for n in range(1, len(self.program) + 1):
            if not self.completed(n):
                break
            with open(self.path(n, "row.csv")) as f:
                h, r = list(csv.reader(f))
            header = header or h
            if h != header:
                raise StudyError(f"stage {n}: its row has other columns than stage 1")
            rows.append(r)
        if not rows:
            return None
        # the driver's mark of every state (not in the row files: the stages' rows are
        # LAMMPS' own): whether the prepared specimen met the preparation's criteria
        met = "0" if self.preparation_missed() else "1"
        header = header + ["preparation_met"]
        rows = [r + [met] for r in rows]
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerows([header] + rows)
        path = os.path.join(self.out, "states.csv")
        _write_atomic(path, buf.getvalue())
        return path

    def figures(self, table):
        from . import analysis as wa
        from . import figures as wetgran_plots
        outdir = os.path.join(self.out, "figures")
        states = wa.read_states(table)
        made = [wetgran_plots.compression(states, outdir), wetgran_plots.coordination(states, outdir)]
        made += [getattr(wetgran_plots, name)(states, outdir) for name in self.sample.mode.figures]
        fit = None
        if self.args.fit:
            lo, hi = self.args.fit
            m = states.branch_mask("loading")
            p = states["P_star"][m]
            if ((p >= lo) & (p <= hi)).sum() >= 2:
                fit = wetgran_plots.fit_lambda(states, outdir, lo, hi)
                made.append(os.path.join(outdir, "lambda_fit.png"))
                self.say(f"lambda = {fit['lambda']:.4g} over {lo:g} <= P* <= {hi:g} (loading, "
                         f"{fit['n']} states, e_ref = {fit['e_ref']:.4g} at P* = {fit['pref']:g})")
        with open(table, newline="") as f:
            rows = list(csv.DictReader(f))
        steepest = regimes.lambda_steepest_decade(rows)
        if steepest:
            lam, lo, hi = steepest
            versus = f", {lam - fit['lambda']:+.4g} against the fit range" if fit else ""
            self.say(f"lambda = {lam:.4g} over the steepest decade {lo:g} <= P* <= {hi:g} "
                     f"(loading{versus})")
        end = regimes.regime_i_end(rows)
        if end is not None:
            relative = regimes.regime_i_end_relative(rows)
            shown = "-" if relative is None else f"{relative:g}"
            self.say(f"end of Regime I: P* = {end:g} (e within {regimes.REGIME_I_DROP:g} of the "
                     f"first state), {shown} (within "
                     f"{100 * regimes.REGIME_I_RELATIVE_DROP:g} % of the total collapse)")
        return made

    def run(self):
        a = self.args
        if a.specimen and not self.completed(0):
            # before the manifest is written: a refused specimen leaves no folder behind
            self.check_specimen(quiet=True)
        if a.branch_from and not self.completed(0):
            self.check_branch(quiet=True)
        self.check_manifest()
        total = len(self.program)
        self.say(self.sample.describe())
        self.say(f"N = {4 * a.cells ** 3} grains, {total} stages after the preparation, "
                 f"{a.np} rank(s), output {self.out}")
        if a.branch_from and not self.completed(0):
            self.adopt_branch()
        done_now, t0 = 0, time.time()
        walls = []
        last = max([n for n in range(0, total + 1) if self.completed(n)], default=None)
        if last is not None:
            self.say(f"resuming: stages 0-{last} are completed" if last < total else
                     "all stages are completed")
        for n in range(0, total + 1):
            if self.completed(n):
                walls.append(self.row_value(n, "wall_s"))
                continue
            if a.stop_after is not None and done_now >= a.stop_after:
                self.say(f"stopped after {done_now} stage(s) (--stop-after); rerun to resume")
                break
            if n == 1:
                missed = self.preparation_missed()
                if missed and not a.load_unfinished:
                    raise StudyError(
                        f"the prepared specimen missed the preparation's criteria ({missed}; "
                        "SCENES.md 1.3: one cluster in equilibrium): not loaded. Prepare it "
                        "again with a larger --prep-max-steps (and --fresh), or give "
                        "--load-unfinished to load it as it is (its states are marked: "
                        "preparation_met = 0)")
                if missed:
                    self.say(f"WARNING: loading a specimen that missed the preparation's "
                             f"criteria ({missed}), --load-unfinished; its states are marked")
            if n == 0:
                wall = self.adopt_specimen() if a.specimen else self.prepare()
                warnings = []
            else:
                wall, warnings = self.stage(n)
            walls.append(wall)
            done_now += 1
            self.progress(n, total, wall, walls, t0)
            for w in warnings:
                self.say(f"  {w}")
            if n > 0:
                self.write_table()
        self.copy_prepare_row()
        table = self.write_table()
        if table and not a.no_figures:
            with FIGURE_LOCK:
                pngs = self.figures(table)
            for png in pngs:
                self.say(f"figure {png}")
        if table:
            self.say(f"table {table}")
        return 0

    def row_value(self, n, column):
        with open(self.path(n, "row.csv")) as f:
            row = next(csv.DictReader(f))
        return float(row[column])

    def progress(self, n, total, wall, walls, t0):
        with open(self.path(n, "row.csv")) as f:
            row = next(csv.DictReader(f))
        # the stages after this one take about the mean of the stages so far (the
        # preparation, walls[0], is no guide to a stage)
        stage_walls = walls[1:]
        remaining = (sum(stage_walls) / len(stage_walls) * (total - n) if stage_walls
                     else None)
        if n == 0:
            what = "prepare          "
        else:
            s = self.program[n - 1]
            what = f"{s['segment']:<11s} P*={s['P_star']:<9.4g}"
        eq = "" if row["equilibrium"] == "1" else "  (no equilibrium: step limit)"
        left = "~" + _fmt_time(remaining) if remaining is not None else "?"
        self.say(f"stage {n:3d}/{total} {what} e={float(row['e']):.4f} "
                 f"z_c={float(row['z_c']):.3f} steps={int(float(row['steps']))} "
                 f"{_fmt_time(wall)} elapsed {_fmt_time(time.time() - t0)} remaining {left}{eq}")


class PrepareProgress:
    """The preparation's progress lines (in.prepare's PREPARE and settle.lmp's SETTLE lines,
    as LAMMPS appends them to the progress file), printed as they come with the elapsed time,
    the steps so far and an estimate of the time left: the typical preparation's steps
    (costs.RATES) less those done, at the step rate so far."""

    def __init__(self, study, start):
        self.study, self.start = study, start
        self.phase_steps = {}       # mixing, 3a: their steps; 3b: the steps of its windows

    def steps(self):
        return sum(self.phase_steps.values())

    def line(self, text):
        if not text.startswith(("PREPARE ", "SETTLE ", "WARNING: ")):
            return
        m = re.search(r"(\d+) steps", text)
        if m:
            phase = ("3b" if text.startswith("SETTLE") or "3b" in text else
                     "3a" if "3a" in text else "mixing" if "mixing" in text else None)
            if phase:
                self.phase_steps[phase] = int(m.group(1))
        elapsed = time.time() - self.start
        left = ""
        if self.steps() > 0 and not text.startswith("PREPARE done"):
            rate = self.steps() / elapsed
            typical = costs.RATES["preparation_steps"]
            left = (f", ~{_fmt_time((typical - self.steps()) / rate)} left by a typical "
                    "preparation" if self.steps() < typical else ", longer than a typical one")
        self.study.say(f"  prepare {_fmt_time(elapsed)}: {text}  [{self.steps()} steps{left}]")


# ----------------------------------------------------------------------------- ensembles

def parse_seeds(text):
    """Seeds of --seeds: '1-8', '1,3,5' or '1-4,9'; StudyError on a bad list."""
    seeds = []
    for item in filter(None, (t.strip() for t in text.split(","))):
        lo, sep, hi = item.partition("-")
        try:
            first, last = int(lo), int(hi) if sep else int(lo)
        except ValueError:
            raise StudyError(f"--seeds {text}: '{item}' is not a seed or a range a-b") from None
        if first < 1 or last < first:
            raise StudyError(f"--seeds {text}: '{item}' (seeds are positive, ranges a-b "
                             "with a <= b)")
        seeds += range(first, last + 1)
    if len(seeds) != len(set(seeds)) or not seeds:
        raise StudyError(f"--seeds {text}: an empty list or a seed given twice")
    return seeds


class Ensemble:
    """K specimens (seeds) of one sample: one study folder DIR/seed<k> each, --jobs of them
    at a time (one LAMMPS run of --np ranks each), each resumable; then the per-state means
    and standard errors (tools/wetgran_ensemble.py aggregate)."""

    def __init__(self, args, sample, seeds):
        self.args, self.sample, self.seeds = args, sample, seeds
        self.out = os.path.abspath(args.out)
        self.studies = []
        self.stopping = False

    def member_args(self, seed):
        m = argparse.Namespace(**vars(self.args))
        m.seed, m.seeds = seed, None
        m.out = paths.member_folder(self.out, seed)
        if self.args.specimen:
            m.specimen = paths.member_folder(os.path.abspath(self.args.specimen), seed)
        if self.args.branch_from:
            m.branch_from = paths.member_folder(os.path.abspath(self.args.branch_from), seed)
        return m

    def check_manifest(self):
        """ensemble.json: the settings shared by the members (all but the seed and the
        folder); a different command on the same DIR is an error. More seeds may be added."""
        os.makedirs(self.out, exist_ok=True)
        mine = Study(self.member_args(self.seeds[0]), self.sample).settings()
        for key in ("seed", "specimen", "branch_from"):
            mine.pop(key)
        check_settings(os.path.join(self.out, "ensemble.json"), mine, "an ensemble")

    def run_member(self, seed):
        if self.stopping:
            return seed, "not started"
        study = Study(self.member_args(seed), self.sample)
        study.tag = f"[seed {seed}] "
        self.studies.append(study)
        try:
            study.run()
        except StudyError as err:
            if self.stopping:
                return seed, "interrupted"
            first = str(err).splitlines()[0]
            study.say(f"FAILED: {err}")
            return seed, first
        return seed, None

    def kill_child(self):
        """Stops every member's LAMMPS run (the same interface as Study.kill_child)."""
        self.stopping = True
        for study in self.studies:
            study.kill_child()

    def run(self):
        import concurrent.futures
        from . import ensemble as we
        a = self.args
        self.check_manifest()
        print(f"{self.sample.describe()}\nensemble of {len(self.seeds)} specimens (seeds "
              f"{', '.join(map(str, self.seeds))}), N = {4 * a.cells ** 3}, {a.jobs} at a time "
              f"on {a.np} rank(s) each, output {self.out}", flush=True)
        t0 = time.time()
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            results = list(pool.map(self.run_member, self.seeds))
        failed = [(s, why) for s, why in results if why]
        for seed, why in failed:
            print(f"[seed {seed}] did not complete: {why}", file=sys.stderr, flush=True)
        members = [Study(self.member_args(s), self.sample) for s in self.seeds]
        if not any(m.completed(1) for m in members):
            print("ensemble: no member has a recorded state yet; nothing to aggregate",
                  flush=True)
            return 1 if failed else 0
        try:
            we.aggregate(self.out, a.fit or regimes.LAMBDA_RANGE, figures=not a.no_figures)
        except we.EnsembleError as err:
            raise StudyError(str(err)) from None
        complete = sum(m.completed(len(m.program)) for m in members)
        print(f"ensemble {complete}/{len(self.seeds)} specimens complete, "
              f"{_fmt_time(time.time() - t0)}; table {os.path.join(self.out, 'ensemble.csv')}, "
              f"summary {os.path.join(self.out, 'summary.md')}", flush=True)
        return 1 if failed else 0


# --------------------------------------------------------------------------------- main

def _loops(text):
    loops = []
    for item in filter(None, (t.strip() for t in text.split(","))):
        p, _, q = item.partition(":")
        p = float(p)
        loops.append((p, float(q) if q else p / 100))
    return loops


def _var(text):
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got '{text}'")
    return key, value


def _fit(text):
    if text in ("", "none"):
        return None
    lo, _, hi = text.partition(",")
    return float(lo), float(hi)


PROGS = ("wetgran study", "wetgran_study.py")    # its names: installed, in a checkout


def parser(prog=PROGS[1]):
    ap = argparse.ArgumentParser(
        prog=prog, description=__doc__.split("\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n", 2)[2])
    ap.add_argument("sample", nargs="?", help="sample name, e.g. F30V1Vm3 (see below)")
    size = ap.add_mutually_exclusive_group()
    size.add_argument("--cells", type=int, help="FCC cells per edge, N = 4 n^3 (default 3)")
    size.add_argument("--N", type=int, help="number of grains, 4 n^3 (32, 108, 256, 500, ...)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks (1; mpirun -np K when K > 1)")
    ap.add_argument("--threads", type=int, default=1,
                    help="OpenMP threads per rank (1): pair wetgran/omp, -sf omp -pk omp T")
    ap.add_argument("--pmin", type=float, default=1e-3, help="first and last P* (1e-3)")
    ap.add_argument("--pmax", type=float, help="largest P* (1e4; 1e3 for R samples)")
    ap.add_argument("--loops", type=_loops, default=[],
                    help="unload-reload loops P[:Q],...: from P* = P down to Q (P/100) and back")
    ap.add_argument("--dry-at", type=float, help="remove the capillary forces at this P* "
                    "(on the way up), then unload to --pmin")
    ap.add_argument("--out", help="output folder (default study-SAMPLE-N<N>)")
    ap.add_argument("--lmp", default=paths.default_lmp(), help="LAMMPS with WETGRAN")
    ap.add_argument("--mpirun", default="mpirun", help="MPI launcher (mpirun)")
    ap.add_argument("--oversubscribe", action="store_true",
                    help="pass --oversubscribe to mpirun (Open MPI, more ranks than cores)")
    settings.add_arguments(ap)
    ap.add_argument("--seed", type=int, default=1, help="specimen seed: diameters, velocities (1)")
    ap.add_argument("--seeds", help="an ensemble: one specimen per seed ('1-8', '1,3,5'), each "
                                    "in DIR/seed<k>, aggregated in DIR/ensemble.csv")
    ap.add_argument("--jobs", type=int,
                    help="ensemble members run at once (cores / (--np x --threads))")
    ap.add_argument("--var", type=_var, action="append", default=[], metavar="NAME=VALUE",
                    help="any other LAMMPS variable of examples/study (e.g. mu=0.5)")
    ap.add_argument("--dumps", default="all",
                    help="states with dumps: all (default), none, or P* values (0 = prepared)")
    ap.add_argument("--fit", type=_fit, default=regimes.LAMBDA_RANGE,
                    help="lambda fit range 'lo,hi' on the loading branch "
                         f"({','.join(map(str, regimes.LAMBDA_RANGE))}; none)")
    ap.add_argument("--keep-restarts", type=int, default=2,
                    help="restart files kept (the last 2; -1: all)")
    ap.add_argument("--stop-after", type=int, help="stop after this many completed stages")
    ap.add_argument("--fresh", action="store_true", help="delete DIR's study first")
    ap.add_argument("--specimen", metavar="DIR",
                    help="take the prepared specimen (stage 0) from the study folder DIR of the "
                         "same sample, size and seed, e.g. to load it with other settings, or "
                         "of the sample that differs only in the loading mode (F30V1Vm3 for "
                         "F30OV1Vm3), prepared with the same in.prepare variables")
    ap.add_argument("--branch-from", metavar="DIR",
                    help="take the stages this study's program shares with the study folder "
                         "DIR (same sample, size, seed and settings) from DIR instead of "
                         "running them: a loop or a drying branching off a stored primary "
                         "curve (DIR run with --keep-restarts -1)")
    ap.add_argument("--load-unfinished", action="store_true",
                    help="load a prepared specimen that missed the preparation's criteria "
                         "(several clusters, or no equilibrium at --prep-max-steps); its "
                         "states are marked (preparation_met = 0). Without it the study "
                         "stops before loading such a specimen")
    ap.add_argument("--no-figures", action="store_true", help="no figures at the end")
    ap.add_argument("--show", action="store_true", help="print the sample and its program")
    ap.add_argument("--list", action="store_true", help="the sample names of SCENES.md 3")
    return ap


def main(argv=None, prog="wetgran_study.py"):
    args = parser(prog).parse_args(argv)
    try:
        if args.list:
            print("\n".join(series()))
            return 0
        if not args.sample:
            raise StudyError(f"a sample name is needed\n{GRAMMAR}")
        sample = parse_name(args.sample)
        if args.N is not None:
            n = round((args.N / 4) ** (1 / 3))
            if 4 * n ** 3 != args.N:
                raise StudyError(f"--N {args.N}: N must be 4 n^3 (e.g. {4 * max(n, 1) ** 3}, "
                                 f"{4 * (max(n, 1) + 1) ** 3})")
            args.cells = n
        args.cells = args.cells or 3
        if args.cells < 2:
            raise StudyError("--cells must be 2 or more")
        args.pmax = args.pmax or sample.pmax_default
        problem = settings.not_for_mode(args, sample.mode)
        if problem:
            raise StudyError(problem)
        settings.apply_preset(args, bool(sample.rpr))
        problem = settings.out_of_range(args)
        if problem:
            raise StudyError(problem)
        if args.cohesionless and args.dry_at is not None:
            raise StudyError("--dry-at with --cohesionless 1: the cohesionless reference has "
                             "no capillary force to remove")
        if args.specimen and args.branch_from:
            raise StudyError("--specimen and --branch-from: give one (a branch takes its "
                             "source's prepared specimen too)")
        args.var = dict(args.var)
        args.lmp = os.path.abspath(args.lmp)
        seeds = parse_seeds(args.seeds) if args.seeds else None
        kind = "ensemble" if seeds else "study"
        args.out = args.out or f"{kind}-{sample.name}-N{4 * args.cells ** 3}"
        if args.threads < 1:
            raise StudyError(f"--threads must be 1 or more, got {args.threads}")
        if args.threads > 1 and not wl.has_style(args.lmp, "pair", "wetgran/omp"):
            raise StudyError(f"--threads {args.threads}: {args.lmp} has no pair wetgran/omp "
                             "(a LAMMPS without the OPENMP package); use --threads 1")
        if args.jobs is None:
            args.jobs = max(1, (os.cpu_count() or 1) // (args.np * args.threads))
        if args.jobs < 1:
            raise StudyError(f"--jobs must be 1 or more, got {args.jobs}")
        study = Study(args, sample)
        if args.show:
            print(sample.describe())
            for n, (s, f) in enumerate(zip(study.program, study.efac[1:]), start=1):
                dry = " dry" if s["dry"] else ""
                print(f"{n:3d} {s['segment']:<11s} {s['branch']:<9s} P* = {s['P_star']:.6g}"
                      f"  E factor {f:g}{dry}")
            return 0
        if not args.no_figures:
            needs.check(("numpy", "matplotlib"), "drawing the figures at the end", StudyError,
                        ", or give --no-figures")
        if not os.path.exists(args.lmp):
            raise StudyError(f"no LAMMPS at {args.lmp} (give --lmp or WETGRAN_LMP)")
        manifest = "ensemble.json" if seeds else "study.json"
        if args.fresh and os.path.isdir(args.out):
            if os.listdir(args.out) and not os.path.exists(os.path.join(args.out, manifest)):
                raise StudyError(f"--fresh: {args.out} is not a{'n' if seeds else ''} {kind} "
                                 f"folder (no {manifest}); not deleting it")
            shutil.rmtree(args.out)
        if seeds:
            study = Ensemble(args, sample, seeds)

        def on_signal(signum, frame):
            study.kill_child()
            sys.exit(128 + signum)

        signal.signal(signal.SIGTERM, on_signal)
        try:
            return study.run()
        except KeyboardInterrupt:
            study.kill_child()
            print("interrupted; rerun the same command to resume", file=sys.stderr)
            return 130
    except StudyError as err:
        print(f"{prog}: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
