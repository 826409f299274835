"""The protocol settings of the study, declared once.

Each Setting is one row: its name (the attribute of the parsed options and the key of the
study's manifest study.json), type, default (one value, or one per preset), help (what it is;
what it was measured to change is in doc/benchmarks.md and doc/results.md), and the LAMMPS
variables it sets in the study's scripts (examples/study/in.prepare, in.stage). Derived from
this table: the command-line options (add_arguments), the presets (PRESETS), the values a
run resumes with (apply_preset, manifest), the variables passed to LAMMPS (script_vars), and
the check that the scripts' own `index` defaults are the default preset's values
(script_defaults_disagree; tests/tools/test_wetgran_study.py)."""

from dataclasses import dataclass, field

PRESET_NAMES = ("thesis", "damped", "quick")
DEFAULT_PRESET = "thesis"
PRESET_HELP = {
    "thesis": "the thesis' protocol (SCENES.md 1.5): the physical stiffness from the "
              "aggregation on, only the contact damping while the contact network still "
              "changes, then the background damping as a quench, a cell of the total grain "
              "mass, criterion 4 on the total kinetic energy",
    "damped": "the aggregation at E/100 (raised in steps at stage 1), background damping from "
              "the start, a cell of 0.03 times the grain mass, the translational kinetic "
              "energy",
    "quick": "damped, with E (or K_N) times 0.01 while the largest P* so far is at most "
             "--pswitch",
}


@dataclass(frozen=True)
class Setting:
    name: str
    type: type
    default: object                  # a value, or {preset: value}
    help: str
    scripts: dict = field(default_factory=dict)    # script -> (LAMMPS variable, ...)
    choices: tuple = None
    follows: str = None              # unset: the value of this other setting
    minimum: float = None            # the smallest value allowed
    below: float = None              # values must be below this
    above: float = None              # values must be above this
    modes: tuple = None              # the loading modes it applies to (None: all)
    legacy: object = None            # its value in a manifest written before it existed
    rpr: object = None               # its default for the samples with rolling resistance

    @property
    def option(self):
        return "--" + self.name.replace("_", "-")

    def value(self, preset, rpr=False):
        """The default under PRESET, for a sample with rolling resistance when RPR."""
        if rpr and self.rpr is not None:
            return self.rpr
        d = self.default
        return d[preset] if isinstance(d, dict) else d

    def text(self, value):
        """The value as a LAMMPS variable."""
        return f"{value:g}" if self.type is float else str(value)


def _both(variable):
    return {"in.prepare": (variable,), "in.stage": (variable,)}


def _stage(variable):
    return {"in.stage": (variable,)}


def _per_preset(thesis, damped, quick):
    return {"thesis": thesis, "damped": damped, "quick": quick}


SETTINGS = (
    # the stiffness (E for Hertz, K_N for linear contacts) per stage
    Setting("soft", float, _per_preset(1.0, 1.0, 0.01),
            "stiffness factor (E or K_N) of the soft stages: those up to the first P* above "
            "--pswitch; 1 = physical"),
    Setting("pswitch", float, 32.0, "the physical stiffness from the first P* above this"),
    Setting("kappa", float, 0.0,
            "stiffness level schedule: the smallest E (K_N) factor <= 1 that keeps "
            "kappa_1 >= KAPPA at the largest P* so far, from the specimen's P_unit and <d>; "
            "0: --soft and --pswitch"),
    Setting("prep_soft", float, _per_preset(1.0, 0.01, 0.01),
            "stiffness factor of the preparation, at most that of stage 1"),
    # the time step
    Setting("dtfrac", float, 0.25, "time step / critical step", _both("dtfrac")),
    Setting("dtauto", int, 100,
            "fix wetgran/timestep every DTAUTO steps: dt = dtfrac x the critical step of the "
            "stiffest contact present; 0: dtfrac x the critical step at overlap --dtoverlap, "
            "fixed per stage", _stage("dtauto")),
    Setting("dtoverlap", float, _per_preset(1e-5, 1e-5, 1e-4),
            "overlap/d of the time step: the pair's time step check and the floor of fix "
            "wetgran/timestep", _stage("dtoverlap")),
    # damping and the way to equilibrium
    Setting("tvisc", float, 1e-3,
            "background damping time (s) of fix viscous in the aggregation's last phase and "
            "in every stage (with --quench only once the contact network no longer "
            "changes); 0: none", _both("tvisc")),
    Setting("tspin", float, None,
            "background damping time (s) of the spins (fix viscous/sphere; default: that of "
            "--tvisc); 0: none", _both("tspin"), follows="tvisc"),
    Setting("cundall", float, 0.0,
            "Cundall's local damping (fix damping/cundall) with this coefficient, in [0, 1), "
            "in place of fix viscous and viscous/sphere wherever the background damping "
            "acts; 0: viscous, --tvisc", _both("cundall"), minimum=0, below=1),
    Setting("pramp", int, 0,
            "each stage's stress ramped geometrically from the previous P* over this many "
            "steps, equilibrium not checked before its end; 0: a step", _stage("pramp"),
            minimum=0),
    Setting("quench", int, _per_preset(20000, 0, 0),
            "steps of the undamped windows of the stages: each stage runs undamped while the "
            "contact network still changes, then the background damping only quenches the "
            "vibrations; 0: damped from the start", _stage("quench"), minimum=0),
    Setting("prep_quench", int, _per_preset(300000, 0, 0),
            "--quench of the aggregation's last phase", {"in.prepare": ("quench",)},
            minimum=0),
    Setting("quench_dz", float, 0.003,
            "the undamped windows (--quench, --prep-quench) go on while the contact "
            "coordination z_c changes by more than this per window (per grain, so that the "
            "criterion does not depend on N)", _both("quench_dz"), minimum=0),
    # the cell and the equilibrium criteria
    Setting("mfac", float, _per_preset(1.0, 0.03, 0.03), "cell mass / total grain mass",
            _stage("mfac")),
    Setting("energy", str, _per_preset("total", "translational", "translational"),
            "kinetic energy of equilibrium criterion 4: total (translational + rotational) or "
            "translational", _both("energy"), choices=("total", "translational")),
    Setting("agitation_unit", str, "v_star",
            "the unit of the agitation V_0/V*: v_star, V* = sqrt(F_0 D_r/m) (thesis Eq. 3.8, "
            "MODEL.md 2.3), or v_separation, sqrt(W/m) (Eq. 3.10, smaller by 1.84 at V_m/d^3 "
            "= 1e-3: the reading of versions before 2026-12-24)", {"in.prepare": ("vunit",)},
            choices=("v_star", "v_separation"), legacy="v_separation"),
    Setting("cohesionless", int, 0,
            "1: the cohesionless reference (thesis Fig. 3.9b): no aggregation, the mixed gas "
            "at rest without capillary forces, compressed by the program with every stage "
            "dry; P* in the wet material's units (its F_0, P_unit)",
            {"in.prepare": ("cohesionless",)}, choices=(0, 1), legacy=0),
    Setting("imax", float, 1e-3, "oedometric inertial number cap", _stage("imax"), above=0,
            modes=("oedometric",)),
    Setting("iso_imax", float, 0.0,
            "the isotropic cell's inertial-number cap, as the oedometric one (cap prescribed, "
            "the stage's budget grown likewise); 0: none, the thesis' isotropic program",
            _stage("isoimax"), minimum=0, legacy=0.0, modes=("isotropic",)),
    Setting("cap", str, "prescribed",
            "the inertial number of the cap: prescribed (the thesis', 4.2: from the prescribed "
            "axial stress and the strain rate relative to the length at the start of the "
            "loading) or measured (the measured axial stress and the current length)",
            _stage("cap"), choices=("prescribed", "measured"), legacy="measured",
            modes=("oedometric",)),
    Setting("stage_strain", float, 0.2,
            "the largest axial strain (relative to the length at the start of the loading) "
            "that one stage may need: a capped stage's step limit is --max-steps plus the "
            "steps the cap needs for this strain at the stage's prescribed stress and first "
            "time step", _stage("strainmax"), above=0, modes=("oedometric",)),
    Setting("tinertial", float, 0.0,
            "creep criterion of compute wetgran/equilibrium (inertial); 0: off",
            _stage("tinertial")),
    # the rolling-resistance samples have linear contacts whose critical time step is 10
    # times the Hertz samples' smaller (1.0e-9 s against 1.0e-8 s, MODEL.md 2.5): the same
    # physical time of creep or aggregation takes 10 times the steps (F30R2V1Vm3: stages of
    # up to 4.5M steps at N = 108, one cluster after 7.1M steps at N = 500, where F30V1Vm3
    # has 0.4-0.7M; doc/results.md 9), and so do the step limits, the safety net of a
    # protocol that has none
    Setting("max_steps", int, 2000000, "step limit per stage", _stage("maxsteps"),
            rpr=20000000),
    Setting("prep_max_steps", int, 5000000, "step limit of each preparation phase",
            {"in.prepare": ("mixmax", "aggmax")}, rpr=20000000),
    Setting("check", int, 100, "steps between equilibrium checks", _both("check")),
)
BY_NAME = {s.name: s for s in SETTINGS}
PRESETS = {p: {s.name: s.value(p) for s in SETTINGS if s.follows is None}
           for p in PRESET_NAMES}


def _default_text(s):
    values = sorted({s.value(p) for p in PRESET_NAMES}, key=str)
    if s.follows:
        return f"default: that of --{s.follows.replace('_', '-')}"
    rpr = f"; {s.text(s.rpr)} with rolling resistance" if s.rpr is not None else ""
    if len(values) == 1:
        return f"default {s.text(values[0])}{rpr}"
    return "default " + ", ".join(f"{p} {s.text(s.value(p))}" for p in PRESET_NAMES) + rpr


def add_arguments(ap):
    """The options of the settings; unset (None) until apply_preset()."""
    ap.add_argument("--preset", choices=PRESET_NAMES, default=DEFAULT_PRESET,
                    help="protocol settings: " + "; ".join(
                        f"{p}{' (the default)' if p == DEFAULT_PRESET else ''}: {h}"
                        for p, h in PRESET_HELP.items())
                    + " (doc/results.md); the options below override them")
    for s in SETTINGS:
        ap.add_argument(s.option, type=s.type, choices=s.choices,
                        help=f"{s.help} ({_default_text(s)})")


def apply_preset(args, rpr=False):
    """Fills the settings not given on the command line from args.preset (for a sample with
    rolling resistance when RPR)."""
    for s in SETTINGS:
        if getattr(args, s.name) is None and s.follows is None:
            setattr(args, s.name, s.value(args.preset, rpr))
    for s in SETTINGS:
        if s.follows and getattr(args, s.name) is None:
            setattr(args, s.name, getattr(args, s.follows))


def out_of_range(args):
    """The message of the first setting outside its bounds, or None."""
    for s in SETTINGS:
        v = getattr(args, s.name)
        if s.minimum is not None and v < s.minimum:
            return f"{s.option} {s.text(v)}: must be {s.text(s.type(s.minimum))} or more"
        if s.below is not None and v >= s.below:
            return f"{s.option} {s.text(v)}: must be below {s.text(s.type(s.below))}"
        if s.above is not None and v <= s.above:
            return f"{s.option} {s.text(v)}: must be above {s.text(s.type(s.above))}"
    return None


def not_for_mode(args, mode):
    """The message for a setting given on the command line (before apply_preset) that does
    not apply to the loading mode, or None."""
    for s in SETTINGS:
        if s.modes and mode.name not in s.modes and getattr(args, s.name) is not None:
            return (f"{s.option}: an option of {' and '.join(s.modes)} samples; "
                    f"{args.sample} is {mode.name}")
    return None


def legacy_values():
    """The values that a manifest written before a setting existed stands for."""
    return {s.name: s.legacy for s in SETTINGS if s.legacy is not None}


def manifest(args):
    """The settings' entries of the study's manifest (what a resumed run must repeat)."""
    return {s.name: getattr(args, s.name) for s in SETTINGS}


def script_vars(args, script):
    """The LAMMPS variables of SCRIPT (in.prepare, in.stage) that the settings set."""
    out = {}
    for s in SETTINGS:
        for variable in s.scripts.get(script, ()):
            out[variable] = s.text(getattr(args, s.name))
    return out


def script_defaults_disagree(defaults):
    """defaults: {script: {variable: its index default}} (runner.script_variables). The
    (script, variable, script's default, the default preset's value) where the script run on
    its own would not use the default preset's value."""
    bad = []
    for s in SETTINGS:
        for script, variables in s.scripts.items():
            for variable in variables:
                theirs = defaults[script].get(variable)
                if s.follows:
                    mine = "${" + BY_NAME[s.follows].scripts[script][0] + "}"
                    same = theirs == mine
                else:
                    mine = s.text(s.value(DEFAULT_PRESET))
                    try:
                        same = theirs is not None and s.type(theirs) == s.value(DEFAULT_PRESET)
                    except ValueError:
                        same = False
                if not same:
                    bad.append((script, variable, theirs, mine))
    return bad
