"""The loading program of a study (SCENES.md 2): the stages on the grid P* = 10^(k/4), their
branches and segments (loops, drying), and the stiffness factor of each stage."""

import math
import os

from . import runner as wl
from .errors import StudyError
from .paths import STUDY

STEP = 0.25                  # log10 of the pressure factor between stages
GRID_DIGITS = 6              # significant digits of a grid value as the messages print it
# a value within this relative distance of a grid point names it: the rounding of a grid
# value to GRID_DIGITS digits (0.316228 for 10^(-1/2)) stays below 5e-6
GRID_TOLERANCE = 0.5 * 10.0 ** (1 - GRID_DIGITS)


def grid_exponent(p, what):
    """k with P* = 10^(k/4) (the stage grid): that of the grid point nearest P*, when P* is
    that point rounded to GRID_DIGITS significant digits or closer; else StudyError."""
    if p <= 0:
        raise StudyError(f"{what} must be > 0, got {p:g}")
    k = round(math.log10(p) / STEP)
    if abs(p / 10 ** (k * STEP) - 1) > GRID_TOLERANCE:
        raise StudyError(f"{what} = {p:.{GRID_DIGITS + 2}g} is not on the stage grid P* = "
                         f"10^(k/4) (nearest: {10 ** (k * STEP):.{GRID_DIGITS}g})")
    return k


def p_of(k):
    return float(f"{10 ** (k * STEP):.10g}")


def build_program(pmin, pmax, loops=(), dry_at=None):
    """The stages after the preparation: dicts with k (P* = 10^(k/4)), P_star, branch
    (loading/unloading), segment (load, unload, loop-unload, reload, dry, dry-unload), dry."""
    kmin, kmax = grid_exponent(pmin, "--pmin"), grid_exponent(pmax, "--pmax")
    if kmax < kmin:
        raise StudyError(f"--pmax {pmax:g} is below --pmin {pmin:g}")
    loop_at = {}
    for p, q in loops:
        kp, kq = grid_exponent(p, "a loop start"), grid_exponent(q, "a loop end")
        if not kmin <= kq < kp <= kmax:
            raise StudyError(f"loop {p:g}:{q:g} must satisfy pmin <= end < start <= pmax")
        if kp in loop_at:
            raise StudyError(f"two loops from P* = {p:g}")
        loop_at[kp] = kq
    kdry = None
    if dry_at is not None:
        kdry = grid_exponent(dry_at, "--dry-at")
        if not kmin <= kdry <= kmax:
            raise StudyError(f"--dry-at {dry_at:g} must lie within [pmin, pmax]")
        if any(kp >= kdry for kp in loop_at):
            raise StudyError("loops must start below --dry-at (the program unloads after it)")
    stages = []

    def add(k, branch, segment, dry=0):
        stages.append({"k": k, "P_star": p_of(k), "branch": branch, "segment": segment,
                       "dry": dry, "loop": nloop if segment in ("loop-unload", "reload") else 0})

    nloop = 0

    for k in range(kmin, kmax + 1):
        add(k, "loading", "load")
        if k in loop_at:
            nloop += 1
            for j in range(k - 1, loop_at[k] - 1, -1):
                add(j, "unloading", "loop-unload")
            for j in range(loop_at[k] + 1, k + 1):
                add(j, "loading", "reload")
        if k == kdry:
            add(k, "unloading", "dry", dry=1)
            for j in range(k - 1, kmin - 1, -1):
                add(j, "unloading", "dry-unload", dry=1)
            return stages
    for k in range(kmax - 1, kmin - 1, -1):
        add(k, "unloading", "unload")
    return stages


def stiffness(stages, soft, pswitch, kappa=0.0, kappa_unit=0.0):
    """E factor per stage. kappa > 0: the stiffness level schedule, the smallest factor that
    keeps kappa_1 = (E~/max(P, P_unit))^(2/3) (Hertz; linear: K_N/(<d> max(P, P_unit)))
    at least kappa at the largest P* so far, at most 1: factor = kappa_unit max(P*, 1),
    kappa_unit = kappa^(3/2) P_unit / E~ (linear: kappa P_unit <d>/ K_N), see
    kappa_unit(). Else soft while the largest P* so far is <= pswitch, then 1. Never
    softer than before (the contacts of a state loaded with a stiffer law would creep)."""
    peak, factors = 0.0, []
    for s in stages:
        peak = max(peak, s["P_star"])
        if kappa > 0:
            factors.append(min(1.0, kappa_unit * max(peak, 1.0)))
        else:
            factors.append(soft if peak <= pswitch * (1 + 1e-9) else 1.0)
    return factors



def material_value(name, overrides):
    """A variable of examples/study/material.lmp: the --var value, else its default."""
    if name in overrides:
        return float(overrides[name])
    values = wl.script_variables(os.path.join(STUDY, "material.lmp")).values
    if name not in values:
        raise StudyError(f"material.lmp has no variable {name}")
    return float(values[name])


def kappa_unit(scales, linear, overrides, kappa):
    """The E (linear: K_N) factor at which kappa_1 = kappa for P* <= 1, from the specimen's
    scales (scales.csv: P_unit = F_0/<d^2>, <d> = d_mean) and the material: Hertz
    kappa^(3/2) P_unit/E~, E~ = E/(1 - nu^2); linear kappa P_unit <d>/K_N, K_N = knd d
    (kappa_1 = K_N/(<d> max(P, P_unit)))."""
    v = lambda name: material_value(name, overrides)    # noqa: E731
    punit, mean_d = float(scales["P_unit"]), float(scales["d_mean"])
    if linear:
        return kappa * punit * mean_d / (v("knd") * v("d"))
    return kappa ** 1.5 * punit / (v("E") / (1.0 - v("nu") ** 2))
