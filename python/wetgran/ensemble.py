#!/usr/bin/python3
"""Ensembles of specimens of one sample: per-state means with standard errors, and the
comparison of two ensembles (the unit in which every protocol effect is stated).

    wetgran_ensemble.py aggregate DIR [--fit lo,hi] [--no-figures]
    wetgran_ensemble.py compare A B [--out DIR] [--label-a A --label-b B]
    wetgran_ensemble.py compare A B --at sigma_m_star   (at equal measured mean stress)

An ensemble folder (made by ``wetgran_study.py SAMPLE --seeds 1-8``) holds one study folder
per specimen, ``seed<k>/`` with its ``states.csv``. Members run the same program, so their
k-th recorded states are the same prescribed state (state number, branch, P*); a member that
is not finished contributes the states it has.

**aggregate** writes into DIR:

* ``ensemble.csv``: one row per recorded state: ``state, branch, P_star, n, n_eq``
  (members that recorded it, and of them those in equilibrium), then for every quantity Q
  of ``QUANTITIES`` ``Q_mean, Q_sd, Q_se`` over the members **in equilibrium** at that
  state (a state that is not an equilibrium is not a result); sd is the sample standard
  deviation (n - 1), se = sd / sqrt(n_eq); empty cells where n_eq < 2 (sd, se) or 0 (mean);
* ``members.csv``: per member: seed, states, states in equilibrium, steps (stages and
  preparation), wall time, whether the prepared specimen met the preparation's criteria
  (``preparation_met``: one cluster in equilibrium; 0 for a specimen loaded with
  --load-unfinished, also named in summary.md) and its ``prepared_clusters``, e and z_c of
  the prepared specimen, e at the first state and
  the loss of the first pressure step (prepared - first), the collapse slope ``lambda`` (fit
  of e against ln P* on the loading branch over --fit, default the thesis' 0.04 <= P* <= 2),
  ``lambda_steepest`` with its window ``P_star_steepest_lo``, ``P_star_steepest_hi`` (the
  same fit over the one decade of consecutive loading states where it is largest: 5 states
  of the grid), the end of Regime I by two rules: ``P_star_regime_I_end`` (the largest
  loading P* before e first falls more than ``REGIME_I_DROP`` below its value at the first
  state) and ``P_star_regime_I_end_relative`` (the same with a drop of
  ``REGIME_I_RELATIVE_DROP`` times the total collapse, e at the first state minus e at the
  largest loading P*), and ``P_star_regime_III_start``, the start of Regime III (the
  loading P* from which the local slope -de/d ln P*, after its largest value, first falls
  below ``REGIME_III_SLOPE`` lambda); the rules are those of wetgran/regimes.py;
* ``summary.md``: the same as ensemble means with standard errors (with the windows of the
  steepest decades and how many members have each), lambda_steepest - lambda (mean and
  standard error over the members that have both), and the table of e, z_c, z_d per state;
* ``figures/ensemble-compression.png`` (e against log P*: mean, band of one standard error
  and one standard deviation, loading and unloading distinguished),
  ``figures/ensemble-coordination.png`` (z_c, z_d, z_+, z_-) and, where the members have
  the z(h) columns, ``figures/ensemble-zh.png`` (z(h) against h/<d> at the loading states of
  whole decades of P*, thesis Fig. 3.19; the numbers are ensemble.csv's z_h* columns).

**compare** pairs the members of A and B by seed (the same specimen when B was loaded with
``--specimen A``, else the same seeds) and writes, per state present in both with both
members in equilibrium: the mean over the pairs of Q_B - Q_A and its standard error
sd/sqrt(n_pairs) (``compare.csv``), and ``compare.md``: per range of the cycle (Regime I:
loading P* <= 0.01; collapse: loading 0.01 < P* <= 3.2; rest) the largest |mean difference|
of e, z_c and z_d with its standard error, the number of states whose difference exceeds
one and two standard errors, and the ratio of the steps; ``compare-e.png``: both
ensembles' mean e against log P* with bands of one standard error. The pairing is a variance
reduction only: for independent specimens it gives the standard error of the difference of
the means. A or B may instead be a stored ``ensemble.csv`` (an earlier aggregation whose
member folders are not at hand, e.g. one of ``doc/results/``): the comparison is then not
paired, per state the difference of the means and sqrt(se_A^2 + se_B^2), each side over its
own specimens in equilibrium.

**compare --at sigma_m_star** (or ``sigma1_star``) compares A and B at equal *measured*
stress instead of state by state: the isotropic against the oedometric loading of the same
specimens at equal mean stress sigma_m* = (sigma_1 + sigma_2 + sigma_3)/3 / P_unit (thesis
Fig. 4.11), whose programs reach different sigma_m* at the same state. Per branch (loading,
unloading), each member's e, z_c and z_d against log10 of its measured stress (its states in
equilibrium) are interpolated linearly at A's prescribed P* of that branch, where both
members' curves reach it; paired by seed as above (or, with a stored table, the ensembles'
mean curves and sqrt(se_A^2 + se_B^2) with se interpolated alike). Writes
``compare-at-<column>.csv``, ``.md`` (per branch the largest |difference| and the counts
beyond one and two standard errors, and the range of the stress each ensemble spans on the
branch) and ``.png`` (e, z_c, z_d against log stress).
"""

import argparse
import csv
import math
import os
import statistics
import sys

from . import paths
from .state import ZH, preparation_missed
from .regimes import (LAMBDA_RANGE, REGIME_I_DROP, REGIME_I_RELATIVE_DROP, REGIME_III_SLOPE,
                      collapse_slope, lambda_steepest_decade, regime_i_end,
                      regime_i_end_relative, regime_iii_start)


# quantities of the state table aggregated per state
QUANTITIES = ("e", "Phi", "z", "z_c", "z_d", "z_plus", "z_minus", "z_zero", "K0",
              "sigma1_star", "sigma_m_star", "bridged_fraction", "S_w", "mean_FN", "steps",
              # the lateral stress sigma_22 of the oedometric states: its parts (kPa) and the
              # ratios of the distant-pair, capillary and tangential parts to it
              "yy_contacts_kPa", "yy_distant_kPa", "yy_cap_kPa", "yy_elastic_kPa",
              "yy_tangential_kPa", "yy_distant_ratio", "yy_cap_ratio", "yy_tangential_ratio",
              # z(h) at h/d = 0, 0.025, 0.05, 0.075, 0.1 (z_h0 ... z_h01; absent from tables
              # written before these columns: empty cells)
              *(f"z_h{label}" for label, _ in ZH))
# the quantities of the comparison tables and of summary.md
MAIN = ("e", "z_c", "z_d")
KEYS = ("state", "branch", "P_star")


class EnsembleError(Exception):
    """An ensemble folder or table that cannot be aggregated or compared."""


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def members(folder):
    """{seed: [state rows]} of the members of an ensemble folder that have a states.csv."""
    if not os.path.isdir(folder):
        raise EnsembleError(f"{folder}: no such ensemble folder")
    out = {}
    for name in sorted(os.listdir(folder)):
        seed = paths.member_seed(name)
        table = os.path.join(folder, name, "states.csv")
        if seed is not None and os.path.exists(table):
            out[seed] = read_rows(table)
    if not out:
        raise EnsembleError(f"{folder}: no member with a states.csv (seed<k>/states.csv)")
    return out


def number(row, column):
    """float of a cell, None when the column is absent or the cell empty/not finite."""
    cell = row.get(column, "")
    if cell in ("", None):
        return None
    try:
        v = float(cell)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def in_equilibrium(row):
    return row.get("equilibrium", "1") in ("1", "1.0")


def state_key(row):
    return (int(float(row["state"])), row["branch"], float(row["P_star"]))


def mean_sd_se(values):
    """(mean, sd, se) with the sample standard deviation; None where undefined."""
    n = len(values)
    if n == 0:
        return None, None, None
    mean = statistics.fsum(values) / n
    if n < 2:
        return mean, None, None
    sd = statistics.stdev(values)
    return mean, sd, sd / math.sqrt(n)


def aligned(runs):
    """The state keys in program order (the longest member's), checking that members agree:
    the k-th row of every member must be the same prescribed state."""
    longest = max(runs.values(), key=len)
    keys = [state_key(r) for r in longest]
    for seed, rows in runs.items():
        for k, row in enumerate(rows):
            if state_key(row) != keys[k]:
                raise EnsembleError(f"member seed{seed}: row {k + 1} is state {state_key(row)}, "
                                    f"other members have {keys[k]} (not the same program)")
    return keys, longest


def aggregate_states(runs, quantities=QUANTITIES):
    """Rows (dicts) of ensemble.csv from {seed: [state rows]}."""
    keys, _ = aligned(runs)
    out = []
    for k, key in enumerate(keys):
        rows = [r[k] for r in runs.values() if len(r) > k]
        eq = [r for r in rows if in_equilibrium(r)]
        row = {"state": key[0], "branch": key[1], "P_star": key[2], "n": len(rows),
               "n_eq": len(eq)}
        for q in quantities:
            values = [v for v in (number(r, q) for r in eq) if v is not None]
            row[f"{q}_mean"], row[f"{q}_sd"], row[f"{q}_se"] = mean_sd_se(values)
        out.append(row)
    return out


def member_summary(folder, seed, rows, fit=LAMBDA_RANGE):
    prep = os.path.join(paths.member_folder(folder, seed), "prepare.csv")
    e_prep = prep_steps = zc_prep = clusters = met = None
    if os.path.exists(prep):
        pr = read_rows(prep)
        if pr:
            e_prep, zc_prep = number(pr[0], "e"), number(pr[0], "z_c")
            prep_steps = number(pr[0], "steps")
            clusters = number(pr[0], "clusters")
            met = 0 if preparation_missed(pr[0]) else 1
    steps = statistics.fsum(number(r, "steps") or 0.0 for r in rows)
    wall = statistics.fsum(number(r, "wall_s") or 0.0 for r in rows)
    e_first = number(rows[0], "e") if rows else None
    lam = collapse_slope(rows, *fit)
    lam_steepest, steepest_lo, steepest_hi = lambda_steepest_decade(rows) or (None,) * 3
    return {"seed": seed, "states": len(rows), "states_eq": sum(map(in_equilibrium, rows)),
            "steps": int(steps), "preparation_steps": prep_steps, "wall_s": wall,
            "preparation_met": met, "prepared_clusters": clusters,
            "e_prepared": e_prep, "z_c_prepared": zc_prep, "e_first": e_first,
            "first_step_loss": e_prep - e_first if None not in (e_prep, e_first) else None,
            "lambda": lam, "lambda_steepest": lam_steepest, "P_star_steepest_lo": steepest_lo,
            "P_star_steepest_hi": steepest_hi, "P_star_regime_I_end": regime_i_end(rows),
            "P_star_regime_I_end_relative": regime_i_end_relative(rows),
            "P_star_regime_III_start": regime_iii_start(rows, lam)}


def _cell(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v)
    return str(v)


def write_table(path, rows):
    if not rows:
        return
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(list(rows[0]))
        for r in rows:
            w.writerow([_cell(v) for v in r.values()])
    os.replace(tmp, path)


def _pm(mean, se, digits=4):
    if mean is None:
        return "-"
    if abs(mean) >= 100:       # steps, seconds: no decimals
        digits = 0
    if se is None:
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} ± {se:.{digits}f}"


def aggregate(folder, fit=LAMBDA_RANGE, figures=True):
    """ensemble.csv, members.csv, summary.md (and figures) of an ensemble folder; returns
    the aggregated rows."""
    runs = members(folder)
    rows = aggregate_states(runs)
    write_table(os.path.join(folder, "ensemble.csv"), rows)
    per = [member_summary(folder, seed, r, fit) for seed, r in runs.items()]
    write_table(os.path.join(folder, "members.csv"), per)
    lines = [f"# Ensemble {os.path.basename(os.path.abspath(folder))}", "",
             f"{len(runs)} specimens (seeds {', '.join(map(str, sorted(runs)))}); means over "
             "the specimens in equilibrium at each state ± one standard error "
             "(sd/sqrt(n_eq)).", ""]
    unfinished = [p["seed"] for p in per if p["preparation_met"] == 0]
    if unfinished:
        lines += [f"**Specimens that missed the preparation's criteria** (several clusters or "
                  f"no equilibrium, loaded with --load-unfinished): seeds "
                  f"{', '.join(map(str, unfinished))} (members.csv: preparation_met, "
                  "prepared_clusters).", ""]

    def column(key):
        return [p[key] for p in per if p[key] is not None]

    excess = [p["lambda_steepest"] - p["lambda"] for p in per
              if None not in (p["lambda_steepest"], p["lambda"])]
    decades = [(p["P_star_steepest_lo"], p["P_star_steepest_hi"]) for p in per
               if p["lambda_steepest"] is not None]
    windows = ", ".join(f"{lo:.4g} <= P* <= {hi:.4g} in {decades.count((lo, hi))}"
                        for lo, hi in sorted(set(decades))) or "none"
    for label, values in (("e of the prepared specimen", column("e_prepared")),
                          ("z_c of the prepared specimen", column("z_c_prepared")),
                          ("e at the first state", column("e_first")),
                          ("loss of e at the first state (prepared - first)",
                           column("first_step_loss")),
                          (f"lambda ({fit[0]:g} <= P* <= {fit[1]:g}, loading, natural log)",
                           column("lambda")),
                          (f"lambda over the steepest decade of the loading (windows: "
                           f"{windows})", column("lambda_steepest")),
                          ("lambda over the steepest decade - lambda", excess),
                          (f"end of Regime I (P*, e within {REGIME_I_DROP:g} of the first "
                           "state)", column("P_star_regime_I_end")),
                          (f"end of Regime I (P*, e within {100 * REGIME_I_RELATIVE_DROP:g} % "
                           "of the total collapse below the first state)",
                           column("P_star_regime_I_end_relative")),
                          (f"start of Regime III (P*, local slope below {REGIME_III_SLOPE:g} "
                           "lambda after the collapse)", column("P_star_regime_III_start")),
                          ("steps of the preparation", column("preparation_steps")),
                          ("steps of the stages", column("steps")),
                          ("wall time of the stages per specimen (s)", column("wall_s"))):
        m, _, se = mean_sd_se(values)
        lines.append(f"- {label}: {_pm(m, se)} ({len(values)} specimens)")
    lines += ["", "| state | branch | P* | n_eq/n | e | z_c | z_d | z_+ | z_- |",
              "|--:|---|--:|--:|--:|--:|--:|--:|--:|"]
    for r in rows:
        cells = [_pm(r[f"{q}_mean"], r[f"{q}_se"], 3 if q != "e" else 4)
                 for q in ("e", "z_c", "z_d", "z_plus", "z_minus")]
        lines.append(f"| {r['state']} | {r['branch']} | {r['P_star']:.4g} | "
                     f"{r['n_eq']}/{r['n']} | " + " | ".join(cells) + " |")
    with open(os.path.join(folder, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    if figures:
        plot_ensemble(rows, os.path.join(folder, "figures"), title=os.path.basename(
            os.path.abspath(folder)))
    return rows


def compare_states(runs_a, runs_b, quantities=MAIN + ("steps",)):
    """Per state present in both ensembles: mean and standard error over the common seeds
    (both members in equilibrium) of Q_B - Q_A."""
    seeds = sorted(set(runs_a) & set(runs_b))
    if not seeds:
        raise EnsembleError(f"no common seeds: A has {sorted(runs_a)}, B has {sorted(runs_b)}")
    keys_a, _ = aligned(runs_a)
    keys_b, _ = aligned(runs_b)
    out = []
    for k, key in enumerate(keys_a[:len(keys_b)]):
        if keys_b[k] != key:
            raise EnsembleError(f"state {k + 1}: A has {key}, B has {keys_b[k]} "
                                "(not the same program)")
        pairs = [(runs_a[s][k], runs_b[s][k]) for s in seeds
                 if len(runs_a[s]) > k and len(runs_b[s]) > k
                 and in_equilibrium(runs_a[s][k]) and in_equilibrium(runs_b[s][k])]
        row = {"state": key[0], "branch": key[1], "P_star": key[2], "n_pairs": len(pairs)}
        for q in quantities:
            diffs = [number(b, q) - number(a, q) for a, b in pairs
                     if number(a, q) is not None and number(b, q) is not None]
            m, _, se = mean_sd_se(diffs)
            row[f"d_{q}_mean"], row[f"d_{q}_se"] = m, se
        out.append(row)
    return out, seeds


def stored_table(path, quantities=QUANTITIES):
    """The rows of a stored ensemble.csv (an earlier aggregation, e.g. one of doc/results/),
    with numbers for numbers: the form aggregate_states() returns."""
    if not os.path.isfile(path):
        raise EnsembleError(f"{path}: no such ensemble folder or ensemble table")
    rows = read_rows(path)
    need = set(KEYS) | {"n", "n_eq"} | {f"{q}_{s}" for q in MAIN for s in ("mean", "se")}
    missing = sorted(need - set(rows[0] if rows else ()))
    if missing:
        raise EnsembleError(f"{path}: not an ensemble table (no column {', '.join(missing)})")
    out = []
    for r in rows:
        row = {"state": int(float(r["state"])), "branch": r["branch"],
               "P_star": float(r["P_star"]), "n": int(r["n"]), "n_eq": int(r["n_eq"])}
        for q in quantities:
            for stat in ("mean", "sd", "se"):
                row[f"{q}_{stat}"] = number(r, f"{q}_{stat}")
        out.append(row)
    return out


def compare_means(rows_a, rows_b, quantities=MAIN + ("steps",)):
    """Per state present in both ensemble tables: the difference of the means B - A and its
    standard error sqrt(se_A^2 + se_B^2) (independent specimens; None where a side has fewer
    than two specimens in equilibrium)."""
    out = []
    for k, (a, b) in enumerate(zip(rows_a, rows_b)):
        key_a, key_b = (a["state"], a["branch"], a["P_star"]), (b["state"], b["branch"],
                                                                  b["P_star"])
        if key_a[:2] != key_b[:2] or not math.isclose(key_a[2], key_b[2], rel_tol=1e-9):
            raise EnsembleError(f"state {k + 1}: A has {key_a}, B has {key_b} "
                                "(not the same program)")
        row = {"state": key_a[0], "branch": key_a[1], "P_star": key_a[2],
               "n_a": a["n_eq"], "n_b": b["n_eq"]}
        for q in quantities:
            ma, mb = a.get(f"{q}_mean"), b.get(f"{q}_mean")
            sa, sb = a.get(f"{q}_se"), b.get(f"{q}_se")
            row[f"d_{q}_mean"] = mb - ma if ma is not None and mb is not None else None
            row[f"d_{q}_se"] = (math.hypot(sa, sb) if row[f"d_{q}_mean"] is not None
                                and sa is not None and sb is not None else None)
        out.append(row)
    return out


def cycle_range(row):
    """Regime I (loading P* <= 0.01), collapse (loading 0.01 < P* <= 3.2), rest."""
    p, loading = float(row["P_star"]), row["branch"] == "loading"
    if loading and p <= 0.0101:
        return "I"
    if loading and p <= 3.2:
        return "collapse"
    return "rest"


def compare_folder(b, out=None):
    """Where compare() writes: out, else B (a folder) or the folder of B (a table)."""
    return out or (b if os.path.isdir(b) else os.path.dirname(b) or ".")


def compare(folder_a, folder_b, out=None, label_a="A", label_b="B", figures=True):
    """compare.csv, compare.md and compare-e.png of B against A; returns (rows, summary
    dict per range)."""
    paired = os.path.isdir(folder_a) and os.path.isdir(folder_b)
    if paired:
        runs_a, runs_b = members(folder_a), members(folder_b)
        rows, seeds = compare_states(runs_a, runs_b)
        table_a = aggregate_states({s: runs_a[s] for s in seeds})
        table_b = aggregate_states({s: runs_b[s] for s in seeds})
    else:
        table_a, table_b = (aggregate_states(members(f)) if os.path.isdir(f) else stored_table(f)
                            for f in (folder_a, folder_b))
        rows = compare_means(table_a, table_b)
    out = compare_folder(folder_b, out)
    os.makedirs(out, exist_ok=True)
    write_table(os.path.join(out, "compare.csv"), rows)
    summary = {}
    for r in rows:
        s = summary.setdefault(cycle_range(r), {"states": 0})
        s["states"] += 1
        for q in MAIN:
            m, se = r[f"d_{q}_mean"], r[f"d_{q}_se"]
            if m is None:
                continue
            best = s.get(q)
            if best is None or abs(m) > abs(best[0]):
                s[q] = (m, se)
            if se:
                s[f"{q}_1se"] = s.get(f"{q}_1se", 0) + (abs(m) > se)
                s[f"{q}_2se"] = s.get(f"{q}_2se", 0) + (abs(m) > 2 * se)
    if paired:
        steps_a = statistics.fsum(statistics.fsum(number(r, "steps") or 0 for r in runs_a[s])
                                  for s in seeds)
        steps_b = statistics.fsum(statistics.fsum(number(r, "steps") or 0 for r in runs_b[s])
                                  for s in seeds)
        how = (f"Paired by seed ({len(seeds)} specimens: {', '.join(map(str, seeds))}); per "
               "state the mean over the pairs of B - A ± its standard error")
        what = "sum over the common specimens"
    else:
        both = [(a, b) for a, b in zip(table_a, table_b)
                if a.get("steps_mean") is not None and b.get("steps_mean") is not None]
        steps_a = statistics.fsum(a["steps_mean"] for a, _ in both)
        steps_b = statistics.fsum(b["steps_mean"] for _, b in both)
        how = ("Not paired (a stored ensemble table): per state the difference of the means "
               "B - A ± sqrt(se_A^2 + se_B^2), A of "
               f"{max((a['n_eq'] for a in table_a), default=0)} and B of "
               f"{max((b['n_eq'] for b in table_b), default=0)} specimens")
        what = "mean steps per state, summed over the states"
    ratio = steps_b / steps_a if steps_a else None
    lines = [f"# {label_b} against {label_a}", "",
             f"A = {folder_a}", f"B = {folder_b}", "",
             how + "; per range the largest |mean difference| and the count of states beyond "
             "one and two standard errors.",
             "", "| range | states | " + " | ".join(
                 f"{q}: largest mean diff | >1 se | >2 se" for q in MAIN) + " |",
             "|---|--:|" + "--:|--:|--:|" * len(MAIN)]
    for key in ("I", "collapse", "rest"):
        if key not in summary:
            continue
        s = summary[key]
        cells = []
        for q in MAIN:
            m, se = s.get(q, (None, None))
            cells += [_pm(m, se), str(s.get(f"{q}_1se", 0)), str(s.get(f"{q}_2se", 0))]
        lines.append(f"| {key} | {s['states']} | " + " | ".join(cells) + " |")
    if ratio is not None:
        lines += ["", f"steps B / A ({what}): {ratio:.3f}"]
    with open(os.path.join(out, "compare.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    if figures:
        plot_compare({label_a: table_a, label_b: table_b}, os.path.join(out, "compare-e.png"))
    return rows, summary


# the measured stresses compare --at interpolates at (state columns of dimensionless stress)
AT = ("sigma_m_star", "sigma1_star")


def branch_curve(points):
    """[(log10 x, y)] sorted by x, the points with x > 0 and y defined."""
    return sorted((math.log10(x), y) for x, y in points
                  if x is not None and y is not None and x > 0)


def interpolate(curve, lx):
    """y at log10 x = LX on a curve of branch_curve(), linear between its two neighbours;
    None outside the curve's range."""
    if len(curve) < 1 or lx < curve[0][0] or lx > curve[-1][0]:
        return None
    for (x0, y0), (x1, y1) in zip(curve, curve[1:]):
        if x0 <= lx <= x1:
            return y0 if x1 == x0 else y0 + (y1 - y0) * (lx - x0) / (x1 - x0)
    return curve[0][1]        # a curve of one point, at that point


def member_curves(rows, at, quantities):
    """{(branch, q): curve} of one member: Q against log10 AT over its states in equilibrium."""
    out = {}
    for branch in ("loading", "unloading"):
        eq = [r for r in rows if r["branch"] == branch and in_equilibrium(r)]
        for q in quantities:
            out[branch, q] = branch_curve((number(r, at), number(r, q)) for r in eq)
    return out


def table_curves(table, at, quantities):
    """{(branch, q): curve} and {(branch, q): se curve} of a stored or aggregated table."""
    curves, errors = {}, {}
    for branch in ("loading", "unloading"):
        rows = [r for r in table if r["branch"] == branch]
        for q in quantities:
            curves[branch, q] = branch_curve((r.get(f"{at}_mean"), r.get(f"{q}_mean"))
                                             for r in rows)
            errors[branch, q] = branch_curve((r.get(f"{at}_mean"), r.get(f"{q}_se"))
                                             for r in rows)
    return curves, errors


def compare_at_stress(a, b, at="sigma_m_star", quantities=MAIN):
    """Rows of compare --at: per branch and per prescribed P* of A on that branch, B - A at
    equal measured AT (see the module's doc). A and B: ensemble folders (paired by seed) or
    tables (lists of ensemble rows, not paired)."""
    if at not in AT:
        raise EnsembleError(f"--at {at}: not one of {', '.join(AT)}")
    paired = isinstance(a, dict) and isinstance(b, dict)
    if paired:
        seeds = sorted(set(a) & set(b))
        if not seeds:
            raise EnsembleError(f"no common seeds: A has {sorted(a)}, B has {sorted(b)}")
        ca = {s: member_curves(a[s], at, quantities) for s in seeds}
        cb = {s: member_curves(b[s], at, quantities) for s in seeds}
        grid_rows = max(a.values(), key=len)
    else:
        table_a = a if not isinstance(a, dict) else aggregate_states(a)
        table_b = b if not isinstance(b, dict) else aggregate_states(b)
        (ma, sa), (mb, sb) = (table_curves(t, at, quantities) for t in (table_a, table_b))
        grid_rows = table_a
    out = []
    for branch in ("loading", "unloading"):
        grid = sorted({float(r["P_star"]) for r in grid_rows if r["branch"] == branch})
        if branch == "unloading":
            grid.reverse()
        for p in grid:
            lx = math.log10(p)
            row = {"branch": branch, at: p}
            for q in quantities:
                if paired:
                    pairs = [(interpolate(ca[s][branch, q], lx), interpolate(cb[s][branch, q], lx))
                             for s in seeds]
                    pairs = [(x, y) for x, y in pairs if x is not None and y is not None]
                    m_a = mean_sd_se([x for x, _ in pairs])[0]
                    m_b = mean_sd_se([y for _, y in pairs])[0]
                    d, _, se = mean_sd_se([y - x for x, y in pairs])
                    n = len(pairs)
                else:
                    m_a, m_b = interpolate(ma[branch, q], lx), interpolate(mb[branch, q], lx)
                    e_a, e_b = interpolate(sa[branch, q], lx), interpolate(sb[branch, q], lx)
                    d = m_b - m_a if None not in (m_a, m_b) else None
                    se = math.hypot(e_a, e_b) if d is not None and None not in (e_a, e_b) \
                        else None
                    n = None
                row.update({f"a_{q}_mean": m_a, f"b_{q}_mean": m_b, f"d_{q}_mean": d,
                            f"d_{q}_se": se})
                if paired:
                    row[f"n_pairs_{q}"] = n
            if any(row[f"d_{q}_mean"] is not None for q in quantities):
                out.append(row)
    return out


def stress_span(source, at, branch):
    """(lowest, highest) AT of a branch: over the members' states in equilibrium (a dict of
    members) or the means of a table."""
    if isinstance(source, dict):
        xs = [number(r, at) for rows in source.values() for r in rows
              if r["branch"] == branch and in_equilibrium(r)]
    else:
        xs = [r.get(f"{at}_mean") for r in source if r["branch"] == branch]
    xs = [x for x in xs if x is not None and x > 0]
    return (min(xs), max(xs)) if xs else (None, None)


def compare_at(folder_a, folder_b, at="sigma_m_star", out=None, label_a="A", label_b="B",
               figures=True):
    """compare-at-AT.csv, .md and .png of B against A at equal measured stress AT; returns
    the rows."""
    paired = os.path.isdir(folder_a) and os.path.isdir(folder_b)
    src_a, src_b = ((members(f) if paired else
                     aggregate_states(members(f)) if os.path.isdir(f) else stored_table(f))
                    for f in (folder_a, folder_b))
    rows = compare_at_stress(src_a, src_b, at)
    out = compare_folder(folder_b, out)
    os.makedirs(out, exist_ok=True)
    base = os.path.join(out, f"compare-at-{at}")
    write_table(base + ".csv", rows)
    how = (f"Paired by seed ({len(set(src_a) & set(src_b))} specimens): per point the mean "
           "over the pairs of B - A ± its standard error" if paired else
           "Not paired (a stored ensemble table): the mean curves' difference B - A ± "
           "sqrt(se_A^2 + se_B^2)")
    lines = [f"# {label_b} against {label_a} at equal {at}", "", f"A = {folder_a}",
             f"B = {folder_b}", "",
             how + f", both interpolated in log10 {at} at A's prescribed P* of each branch; "
             "per branch the largest |mean difference| and the count of points beyond one "
             "and two standard errors.", "",
             f"| branch | {at} of A | {at} of B | points | " + " | ".join(
                 f"{q}: largest mean diff (at {at}) | >1 se | >2 se" for q in MAIN) + " |",
             "|---|--:|--:|--:|" + "--:|--:|--:|" * len(MAIN)]
    for branch in ("loading", "unloading"):
        mine = [r for r in rows if r["branch"] == branch]
        if not mine:
            continue
        spans = []
        for src in (src_a, src_b):
            lo, hi = stress_span(src, at, branch)
            spans.append(f"{lo:.3g} - {hi:.3g}" if lo is not None else "-")
        cells = []
        for q in MAIN:
            have = [r for r in mine if r[f"d_{q}_mean"] is not None]
            if not have:
                cells += ["-", "0", "0"]
                continue
            big = max(have, key=lambda r: abs(r[f"d_{q}_mean"]))
            cells += [f"{_pm(big[f'd_{q}_mean'], big[f'd_{q}_se'])} ({big[at]:.3g})",
                      str(sum(1 for r in have if r[f"d_{q}_se"]
                              and abs(r[f"d_{q}_mean"]) > r[f"d_{q}_se"])),
                      str(sum(1 for r in have if r[f"d_{q}_se"]
                              and abs(r[f"d_{q}_mean"]) > 2 * r[f"d_{q}_se"]))]
        lines.append(f"| {branch} | {spans[0]} | {spans[1]} | {len(mine)} | "
                     + " | ".join(cells) + " |")
    with open(base + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")
    if figures:
        tables = {label: (aggregate_states(src) if isinstance(src, dict) else src)
                  for label, src in ((label_a, src_a), (label_b, src_b))}
        plot_at(tables, at, base + ".png")
    return rows


def plot_at(tables, at, path):
    """e, z_c and z_d against log10 AT of several ensemble tables: means with a band of one
    standard error (dashed: unloading)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    label_x = {"sigma_m_star": r"$\sigma_m^*$", "sigma1_star": r"$\sigma_1^*$"}[at]
    for label, rows in tables.items():
        for ax, qs in ((axes[0], ("e",)), (axes[1], ("z_c", "z_d"))):
            for q in qs:
                color = None
                for branch, ls in (("loading", "-"), ("unloading", "--")):
                    pts = sorted((r[f"{at}_mean"], r[f"{q}_mean"], r[f"{q}_se"] or 0.0)
                                 for r in rows if r["branch"] == branch
                                 and r.get(f"{at}_mean") and r[f"{q}_mean"] is not None)
                    if not pts:
                        continue
                    x, m, se = (list(c) for c in zip(*pts))
                    name = label if len(qs) == 1 else f"{q} {label}"
                    line, = ax.semilogx(x, m, ls, color=color, marker="o", ms=2,
                                        label=name if branch == "loading" else None)
                    color = line.get_color()
                    ax.fill_between(x, [u - v for u, v in zip(m, se)],
                                    [u + v for u, v in zip(m, se)], color=color, alpha=0.3,
                                    lw=0)
            ax.set_xlabel(label_x + " (measured)")
            ax.legend(fontsize=8)
    axes[0].set_ylabel("e")
    axes[1].set_ylabel("coordination")
    axes[0].set_title("means ± 1 se (dashed: unloading)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_compare(ensembles, path):
    """e against log P* of several ensembles: means with a band of one standard error."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for label, rows in ensembles.items():
        color = None
        for branch, ls in (("loading", "-"), ("unloading", "--")):
            pts = [(r["P_star"], r["e_mean"], r["e_se"] or 0.0) for r in rows
                   if r["branch"] == branch and r["e_mean"] is not None]
            if not pts:
                continue
            p, m, se = (list(c) for c in zip(*pts))
            line, = ax.semilogx(p, m, ls, color=color, marker="o", ms=2,
                                label=label if branch == "loading" else None)
            color = line.get_color()
            ax.fill_between(p, [a - b for a, b in zip(m, se)], [a + b for a, b in zip(m, se)],
                            color=color, alpha=0.3, lw=0)
    ax.set_xlabel("P*")
    ax.set_ylabel("e")
    counts = ", ".join(f"{max((r['n_eq'] for r in rows), default=0)}"
                       for rows in ensembles.values())
    ax.set_title(f"means of {counts} specimens, ±1 se (dashed: unloading)", fontsize=9)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_ensemble(rows, outdir, title=""):
    """e against log P* and the coordination numbers: mean, band of one standard error
    (dark) and one standard deviation (light), loading and unloading distinguished; z(h)
    against h/<d> where the members have its columns."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(outdir, exist_ok=True)
    made = []

    def series(branch, q):
        pts = [(r["P_star"], r[f"{q}_mean"], r[f"{q}_sd"] or 0.0, r[f"{q}_se"] or 0.0)
               for r in rows if r["branch"] == branch and r[f"{q}_mean"] is not None]
        return [list(c) for c in zip(*pts)] if pts else None

    def save(fig, ax, xlabel, ylabel, heading, name, **legend):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(f"{title}: {heading}", fontsize=9)
        ax.legend(**legend)
        fig.tight_layout()
        path = os.path.join(outdir, name)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        made.append(path)

    styles = {"loading": ("-", "o"), "unloading": ("--", "s")}
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for branch, (ls, mk) in styles.items():
        s = series(branch, "e")
        if not s:
            continue
        p, m, sd, se = s
        line, = ax.semilogx(p, m, ls, marker=mk, ms=3, label=f"{branch} (mean)")
        c = line.get_color()
        ax.fill_between(p, [a - b for a, b in zip(m, sd)], [a + b for a, b in zip(m, sd)],
                        color=c, alpha=0.12, lw=0)
        ax.fill_between(p, [a - b for a, b in zip(m, se)], [a + b for a, b in zip(m, se)],
                        color=c, alpha=0.35, lw=0)
    n = max((r["n_eq"] for r in rows), default=0)
    save(fig, ax, "P*", "e", f"mean of {n} specimens, ±1 se (dark), ±1 sd (light)",
         "ensemble-compression.png")

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for q, label in (("z_c", "z_c"), ("z_d", "z_d"), ("z_plus", "z_+"), ("z_minus", "z_-")):
        color = None
        for branch, (ls, mk) in styles.items():
            s = series(branch, q)
            if not s:
                continue
            p, m, _, se = s
            line, = ax.semilogx(p, m, ls, marker=mk, ms=2, color=color,
                                label=label if branch == "loading" else None)
            color = line.get_color()
            ax.fill_between(p, [a - b for a, b in zip(m, se)], [a + b for a, b in zip(m, se)],
                            color=color, alpha=0.3, lw=0)
    save(fig, ax, "P*", "coordination", "mean ± 1 se (dashed: unloading)",
         "ensemble-coordination.png", fontsize=8)

    zh = zh_curves(rows)
    if zh:
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for p, h, m, se in zh:
            ax.errorbar(h, m, yerr=se, marker="o", ms=3, capsize=2, label=f"P* = {p:g}")
        save(fig, ax, "h/<d>", "z(h)", "z(h) on the loading branch, mean ± 1 se",
             "ensemble-zh.png", fontsize=8)
    return made


def zh_curves(rows):
    """z(h) against h/<d> (thesis Fig. 3.19) at the loading states of whole decades of P*
    that have the z(h) columns: [(P*, [h/d], [mean], [se])] (se 0 below two specimens)."""
    out = []
    for r in rows:
        decade = math.log10(r["P_star"])
        if r["branch"] != "loading" or abs(decade - round(decade)) > 1e-6:
            continue
        pts = [(h, r[f"z_h{label}_mean"], r[f"z_h{label}_se"] or 0.0) for label, h in ZH
               if r.get(f"z_h{label}_mean") is not None]
        if len(pts) == len(ZH):
            out.append((r["P_star"], *(list(c) for c in zip(*pts))))
    return out


def _fit(text):
    lo, _, hi = text.partition(",")
    return float(lo), float(hi)


def main(argv=None, prog="wetgran_ensemble.py"):
    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n", 2)[2])
    sub = ap.add_subparsers(dest="command", required=True)
    a = sub.add_parser("aggregate", help="ensemble.csv, members.csv, summary.md, figures")
    a.add_argument("folder")
    a.add_argument("--fit", type=_fit, default=LAMBDA_RANGE, help="lambda range lo,hi")
    a.add_argument("--no-figures", action="store_true")
    c = sub.add_parser("compare", help="B against A, paired by seed (folders) or not (a "
                                       "stored ensemble.csv)")
    c.add_argument("a", help="ensemble folder, or a stored ensemble.csv")
    c.add_argument("b", help="ensemble folder, or a stored ensemble.csv")
    c.add_argument("--out", help="folder of compare.csv/md (default B, or B's folder)")
    c.add_argument("--label-a", default="A")
    c.add_argument("--label-b", default="B")
    c.add_argument("--at", choices=AT, help="compare at equal measured stress instead of "
                                           "state by state (e.g. isotropic against "
                                           "oedometric at equal sigma_m*)")
    args = ap.parse_args(argv)
    try:
        if args.command == "aggregate":
            aggregate(args.folder, args.fit, not args.no_figures)
            print(open(os.path.join(args.folder, "summary.md")).read())
        elif args.at:
            compare_at(args.a, args.b, args.at, args.out, args.label_a, args.label_b)
            print(open(os.path.join(compare_folder(args.b, args.out),
                                    f"compare-at-{args.at}.md")).read())
        else:
            compare(args.a, args.b, args.out, args.label_a, args.label_b)
            print(open(os.path.join(compare_folder(args.b, args.out), "compare.md")).read())
    except EnsembleError as err:
        print(f"{prog}: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
