"""The comparative figures of one series of a campaign (tools/wetgran_campaign.py, which
draws them: `wetgran_campaign.py figures DIR`), from the ensembles of its samples
(tools/wetgran_ensemble.py, reused as it is).

Written into CAMPAIGN_DIR/series/SERIES/, each figure NAME.png with NAME.csv, the numbers
drawn:

* ``compression``: e against log P* (sigma_m* for the series of isotropic against
  oedometric compression) of every sample: ensemble mean, band of one standard error,
  loading and unloading distinguished;
* ``coordination``: z_c and z_d against log P*, the same way;
* ``parameters``: the end of Regime I (P*) and the collapse slope lambda against the series
  parameter, mean and standard error over the specimens;
* ``k0``: K_0 against sigma_1* (loading) of the oedometric samples;
* ``lateral``: the distant-pair, capillary and tangential parts of the lateral stress over
  the lateral stress, -sigma_22^d/sigma_22, -sigma_22^cap/sigma_22, -sigma_22^T/sigma_22,
  against sigma_1* of the oedometric samples, loading and unloading (mean and standard
  error over the specimens; the first two as absolute values on a log axis);
* ``pnc``: P(N_c), the fraction of grains with N_c contacts (pairs with gap <= 0 in the
  pairs dump), at P* = 1e-3, 1e-1, 1 and 10 (loading; sigma_1* for the oedometric samples;
  the states a run dumped), one panel per state: mean over the specimens and its standard
  error (thesis Figs. 3.18, 3.23, 3.28, 3.39);
* ``forces``, ``forces-mean``: the probability densities of F_N/F_0, and of F_N/<F_N>
  (<F_N> of the contacts of the state; log axis), of the compressive contacts (F_N > 0),
  the tensile contacts (F_N < 0) and the distant bridges, at P* = 1e-3, 1e-2, 1e-1, 1, 10
  and the largest P* (loading, the states a run dumped), one panel per state: mean over
  the specimens of each sample; each kind's density integrates to its fraction of the
  interactions (contacts and distant bridges) of the state (thesis Figs. 3.14, 3.24, 3.29,
  3.40, 3.42, 4.12);
* ``slices`` (agitation series): the contact network of specimen 1 of each sample at the
  first state side by side (tools/wetgran_slices.py);
* ``series.csv``: one row per sample: parameter value, specimens, and mean and standard
  error of e prepared, loss of the first step, the end of Regime I by both rules and lambda
  over the fit range and the steepest decade (wetgran/regimes.py; ``parameters`` draws
  both readings), e at the largest P*.
"""

import csv
import math
import os


import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from . import ensemble as we
from . import paths
from .names import parse_name
from .regimes import LAMBDA_RANGE, REGIME_I_DROP, REGIME_I_RELATIVE_DROP

DPI = 90
BRANCH_STYLE = {"loading": "-", "unloading": "--"}
FORCE_BINS = 40          # bins of the F_N densities
# the loading states of the F_N densities besides the largest P* of each run (thesis Figs.
# 3.29, 3.40 at P* = 1e-3; 3.24, 3.42 at 1e-2; 3.14, 4.12 at several P*) and those of P(N_c)
# (Figs. 3.18, 3.23, 3.28, 3.39), a subset: the states the campaign dumps (pmin and
# campaign.DUMPED_STATES)
FORCE_STATES = (1e-3, 1e-2, 1e-1, 1.0, 10.0)
PNC_STATES = (1e-3, 1e-1, 1.0, 10.0)
# the kinds of interaction of the F_N densities: line style, label
FORCE_KINDS = {"compressive": ("-", "compressive contacts ($F_N > 0$)"),
               "tensile": ("--", "tensile contacts ($F_N < 0$)"),
               "distant": (":", "distant bridges")}
# the F_N densities: figure name -> (unit of F_N: F_0 or <F_N> of the contacts, axis label)
FORCE_SCALES = {"forces": ("f0", "$F_N/F_0$"),
                "forces-mean": ("mean", r"$F_N/\langle F_N\rangle_c$ ($_c$: of the contacts)")}
STRESS_LABEL = {"P*": "$P^*$", "sigma_1*": r"$\sigma_1^*$"}   # modes.LoadingMode.stress
LOG_PARAMETERS = ("v0", "vm", "mur")   # parameters drawn on a log axis
SERIES_COLUMNS = ("e_prepared", "first_step_loss", "P_star_regime_I_end",
                  "P_star_regime_I_end_relative", "lambda", "lambda_steepest")
# the series parameter: its label and the Sample attribute (wetgran_study) that gives it
PARAMETERS = {"phi0": ("$\\Phi_0$", "phi0"), "v0": ("$V_0/V^*$", "v0"),
              "vm": ("$V_m/d^3$", "vm_ratio"), "mur": ("$\\mu_R/d$", "mur"),
              "mode": ("compression", "mode"), "poly": ("size distribution", "poly")}
# the parameters whose values are categories (drawn at evenly spaced ticks, named)
CATEGORICAL = ("mode", "poly")


def ensemble(out, sample):
    """The ensemble tables of one sample of a campaign (DIR/runs/SAMPLE)."""
    return we.aggregate(paths.campaign_sample_folder(out, sample), figures=False)


def _f(v):
    return None if v in (None, "") else float(v)


def parameter_value(sample, parameter):
    """The value of the series parameter of a sample (a name for the categories: the
    loading mode's, mono- or polydisperse)."""
    value = getattr(parse_name(sample), PARAMETERS[parameter][1])
    if parameter == "mode":
        return value.name
    if parameter == "poly":
        return "polydisperse" if value else "monodisperse"
    return value


def member_dirs(out, sample, seeds):
    return [paths.campaign_run_folder(out, sample, k) for k in seeds]


def state_number(folder, p_star, branch="loading"):
    """The number of the recorded state at P* on a branch (the largest P* for None)."""
    rows = we.read_rows(os.path.join(folder, "states.csv"))
    rows = [r for r in rows if r["branch"] == branch]
    if not rows:
        return None
    if p_star is None:
        return int(max(rows, key=lambda r: float(r["P_star"]))["state"])
    for r in rows:
        if abs(float(r["P_star"]) / p_star - 1) < 1e-6:
            return int(r["state"])
    return None


def _dump_pair(folder, state):
    g = os.path.join(folder, "stages", f"{state:03d}.grains.dump")
    p = os.path.join(folder, "stages", f"{state:03d}.pairs.dump")
    return (g, p) if os.path.exists(g) and os.path.exists(p) else None


def state_pairs(grains_path, pairs_path):
    """One recorded state from its dumps: n_c, the contacts (pairs with gap <= 0 in the
    pairs dump) of every grain; fn, the F_N of its pairs of each kind of FORCE_KINDS;
    pairs, the number of its interactions (contacts and distant bridges); mean_fn, <F_N>
    of its contacts (nan without contacts)."""
    from . import slices as wsl
    gs, ps = wsl.read_dump(grains_path), wsl.read_dump(pairs_path)
    ids = wsl.grains_from_dump(gs, grains_path)[0]
    id1, id2, fn, gap, bridge = wsl.pairs_from_dump(ps, pairs_path)
    touch = gap <= 0
    index = {int(i): k for k, i in enumerate(ids)}
    count = np.zeros(len(ids), dtype=np.int64)
    for i in np.concatenate([id1[touch], id2[touch]]):
        count[index[int(i)]] += 1
    # F_N of the pairs dump is pair wetgran's single() p1, the total normal force F_Ne +
    # F_cap, positive when repulsive (doc/compute_wetgran_contacts.rst): a compressive
    # contact has F_N > 0, a tensile one F_N < 0 (a zero-force contact, F_N = 0, is an
    # interaction of no kind drawn). The campaign's dumps keep the interacting pairs only
    # (study.filter_pairs), a dump of every pair within the cutoff (wetgran_slices.py
    # restart) also distant ones without a bridge: a distant bridge has gap > 0, bridge 1.
    distant = ~touch & (bridge > 0.5)
    kinds = {"compressive": touch & (fn > 0), "tensile": touch & (fn < 0), "distant": distant}
    return {"n_c": count, "fn": {k: fn[sel] for k, sel in kinds.items()},
            "pairs": int(touch.sum() + distant.sum()),
            "mean_fn": float(fn[touch].mean()) if touch.any() else math.nan}


def run_states(folder, p_stars):
    """The dumped loading states of one run: F_0 (scales.csv; None without such states)
    and {P*: state_pairs} of its states at P_STARS (keyed as given) and at its largest P*
    (keyed by that P*), those the run recorded with both dumps. P* is the prescribed
    stress of states.csv: sigma_1* for the oedometric runs."""
    table = [r for r in we.read_rows(os.path.join(folder, "states.csv"))
             if r["branch"] == "loading"]
    largest = max((float(r["P_star"]) for r in table), default=None)
    found = {}
    for r in table:
        p = float(r["P_star"])
        key = next((q for q in p_stars if abs(p / q - 1) < 1e-6),
                   p if p == largest else None)
        pair = _dump_pair(folder, int(r["state"])) if key is not None else None
        if pair:
            found[key] = state_pairs(*pair)
    f0 = float(we.read_rows(os.path.join(folder, "scales.csv"))[0]["F0"]) if found else None
    return f0, found


def _mean_se(stack):
    a = np.asarray(stack, dtype=float)
    mean = a.mean(axis=0)
    se = a.std(axis=0, ddof=1) / math.sqrt(len(a)) if len(a) > 1 else np.full_like(mean,
                                                                                    np.nan)
    return mean, se


def _save(fig, outdir, name, header, rows):
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, f"{name}.png"), dpi=DPI)
    plt.close(fig)
    write_csv(os.path.join(outdir, f"{name}.csv"), header, rows)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow(["" if v is None or (isinstance(v, float) and not math.isfinite(v))
                        else f"{v:.10g}" if isinstance(v, float) else v for v in r])


def _label(sample, parameter):
    v = parameter_value(sample, parameter)
    return f"{sample} ({v})" if parameter in CATEGORICAL else \
        f"{sample} ({PARAMETERS[parameter][0]} = {v:g})"


def curves(out, series, quantities, outdir, name, ylabels, x_key):
    """Ensemble means with a band of one standard error against log10 of x_key."""
    fig, axes = plt.subplots(1, len(quantities), figsize=(4.8 * len(quantities), 3.8),
                             squeeze=False)
    rows = []
    for c, sample in enumerate(series["samples"]):
        table = we.read_rows(os.path.join(paths.campaign_sample_folder(out, sample), "ensemble.csv"))
        for ax, q in zip(axes[0], quantities):
            for branch, style in BRANCH_STYLE.items():
                # every state of the branch: one without a specimen in equilibrium (or,
                # for sigma_m*, without its x) is a gap in the curve, not a straight line
                sel = [r for r in table if r["branch"] == branch]
                x = np.array([_f(r.get(f"{x_key}_mean", r.get(x_key))) or np.nan for r in sel])
                m = np.array([_f(r[f"{q}_mean"]) if r[f"{q}_mean"] else np.nan for r in sel])
                se = np.array([_f(r[f"{q}_se"]) if r[f"{q}_se"] else 0.0 for r in sel])
                keep = np.isfinite(x) & (x > 0) if x_key == "P_star" else np.ones(len(x), bool)
                x, m, se = x[keep], m[keep], se[keep]
                if not np.isfinite(m).any():
                    continue
                ax.plot(np.log10(x), m, style, color=f"C{c}", marker=".",
                        label=_label(sample, series["parameter"]) if branch == "loading"
                        else None)
                ax.fill_between(np.log10(x), m - se, m + se, color=f"C{c}", alpha=0.25,
                                linewidth=0)
                rows += [(sample, branch, q, xi, mi, si) for xi, mi, si in zip(x, m, se)
                         if np.isfinite(xi) and np.isfinite(mi)]
    xl = r"$\log_{10}\sigma_m^*$" if x_key == "sigma_m_star" else r"$\log_{10} P^*$"
    for ax, yl in zip(axes[0], ylabels):
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
    axes[0][0].legend(frameon=False, fontsize="x-small")
    fig.suptitle(series["title"], fontsize="medium")
    _save(fig, outdir, name, ["sample", "branch", "quantity", x_key, "mean", "se"], rows)


def parameters(out, series, outdir):
    """End of Regime I and lambda against the series parameter (mean +- se)."""
    par = series["parameter"]
    rows, pts = [], {}
    for sample in series["samples"]:
        members = we.read_rows(os.path.join(paths.campaign_sample_folder(out, sample), "members.csv"))
        stats = {}
        for q in SERIES_COLUMNS:
            values = [v for v in (_f(m.get(q)) for m in members) if v is not None]
            stats[q] = we.mean_sd_se(values)[::2] + (len(values),)
        pts[sample] = stats
        rows.append((sample, parameter_value(sample, par), len(members))
                    + tuple(x for q in SERIES_COLUMNS for x in stats[q][:2]))
    fig, axes = plt.subplots(1, 2, figsize=(9.6, 3.6))
    # each panel: the rule of regimes.py and its second reading (wetgran/regimes.py)
    panels = ((axes[0], "end of Regime I, $P^*$",
               (("P_star_regime_I_end", f"e within {REGIME_I_DROP:g} of the first state"),
                ("P_star_regime_I_end_relative",
                 f"within {100 * REGIME_I_RELATIVE_DROP:g} % of the collapse"))),
              (axes[1], r"$\lambda$",
               (("lambda", f"{LAMBDA_RANGE[0]:g} <= $P^*$ <= {LAMBDA_RANGE[1]:g}"),
                ("lambda_steepest", "steepest decade"))))
    for ax, yl, quantities in panels:
        for (q, label), ls in zip(quantities, ("-", "--")):
            xs, ms, ss = [], [], []
            for k, sample in enumerate(series["samples"]):
                m, se, _ = pts[sample][q]
                if m is None:
                    continue
                xs.append(k if par in CATEGORICAL else parameter_value(sample, par))
                ms.append(m)
                ss.append(se or 0.0)
            if xs:
                ax.errorbar(xs, ms, yerr=ss, marker="o", capsize=3, linestyle=ls, label=label)
        ax.legend(frameon=False, fontsize="x-small")
        q = quantities[0][0]
        ms = [pts[x][q][0] for x in series["samples"] if pts[x][q][0] is not None]
        if par in CATEGORICAL:
            ax.set_xticks(range(len(series["samples"])))
            ax.set_xticklabels([parameter_value(x, par) for x in series["samples"]])
        elif par in LOG_PARAMETERS:
            ax.set_xscale("log")
        if q == "P_star_regime_I_end" and ms:
            ax.set_yscale("log")
        ax.set_xlabel(PARAMETERS[par][0])
        ax.set_ylabel(yl)
    fig.suptitle(series["title"], fontsize="medium")
    header = ["sample", par, "specimens"] + [f"{q}_{s}" for q in SERIES_COLUMNS
                                              for s in ("mean", "se")]
    _save(fig, outdir, "parameters", header, rows)
    return header, rows


def k0(out, series, outdir):
    samples = [x for x in series["samples"] if "k0" in parse_name(x).mode.figures]
    if not samples:
        return
    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    rows = []
    for c, sample in enumerate(samples):
        table = [r for r in we.read_rows(os.path.join(paths.campaign_sample_folder(out, sample), "ensemble.csv"))
                 if r["branch"] == "loading" and _f(r["K0_mean"]) is not None]
        x = np.array([_f(r["sigma1_star_mean"]) for r in table])
        m = np.array([_f(r["K0_mean"]) for r in table])
        se = np.array([_f(r["K0_se"]) or 0.0 for r in table])
        ax.errorbar(np.log10(x), m, yerr=se, marker=".", capsize=2, color=f"C{c}",
                    label=sample)
        rows += [(sample, xi, mi, si) for xi, mi, si in zip(x, m, se)]
    ax.set_xlabel(r"$\log_{10}\sigma_1^*$")
    ax.set_ylabel("$K_0$")
    ax.legend(frameon=False, fontsize="small")
    _save(fig, outdir, "k0", ["sample", "sigma1_star", "K0_mean", "K0_se"], rows)


# the parts of the lateral stress sigma_22 of `lateral`: (ensemble quantity, label, log
# axis of the absolute value), as the study's figure (figures.LATERAL)
LATERAL = (("yy_distant_ratio", r"$-\sigma_{22}^d/\sigma_{22}$", True),
           ("yy_cap_ratio", r"$-\sigma_{22}^{cap}/\sigma_{22}$", True),
           ("yy_tangential_ratio", r"$-\sigma_{22}^T/\sigma_{22}$", False))


def lateral(out, series, outdir):
    """-sigma_22^d/sigma_22, -sigma_22^cap/sigma_22 and -sigma_22^T/sigma_22 against
    sigma_1* of the oedometric samples, loading and unloading: ensemble means with error
    bars of one standard error (the first two as absolute values on a log axis, crosses
    where the mean drawn is negative; the tangential one on a symmetric-log axis)."""
    samples = [x for x in series["samples"] if "lateral" in parse_name(x).mode.figures]
    if not samples:
        return
    fig, axes = plt.subplots(1, len(LATERAL), figsize=(10.8, 3.6))
    rows, positive = [], [False] * len(LATERAL)
    for c, sample in enumerate(samples):
        table = we.read_rows(os.path.join(paths.campaign_sample_folder(out, sample),
                                          "ensemble.csv"))
        for k, (ax, (q, _, log)) in enumerate(zip(axes, LATERAL)):
            for branch, style in BRANCH_STYLE.items():
                sel = [r for r in table if r["branch"] == branch and
                       _f(r.get(f"{q}_mean")) is not None and
                       _f(r.get("sigma1_star_mean")) is not None]
                if not sel:
                    continue
                x = np.array([_f(r["sigma1_star_mean"]) for r in sel])
                m = 0.0 - np.array([_f(r[f"{q}_mean"]) for r in sel])    # (no -0)
                se = np.array([_f(r.get(f"{q}_se")) or 0.0 for r in sel])
                y = np.where(m != 0, np.abs(m), np.nan) if log else m
                positive[k] = positive[k] or bool((np.abs(m) > 0).any())
                ax.errorbar(x, y, yerr=se, linestyle=style, marker=".", capsize=2,
                            color=f"C{c}", label=sample if branch == "loading" else None)
                if log and (m < 0).any():
                    ax.plot(x[m < 0], y[m < 0], "kx", markersize=6)
                rows += [(sample, branch, q, xi, mi, si) for xi, mi, si in zip(x, m, se)]
    for ax, (q, label, log), pos in zip(axes, LATERAL, positive):
        ax.set_xscale("log")
        if log:
            if pos:      # (not where the part is 0 everywhere: no bridges yet)
                ax.set_yscale("log")
            ax.set_ylabel(f"|{label}|")
        else:
            ax.set_yscale("symlog", linthresh=0.01)
            ax.set_ylabel(label)
        ax.set_xlabel(r"$\sigma_1^*$")
    axes[0].legend(frameon=False, fontsize="x-small", title="dashed: unloading",
                   title_fontsize="x-small")
    fig.suptitle(series["title"], fontsize="medium")
    _save(fig, outdir, "lateral", ["sample", "branch", "quantity", "sigma1_star", "minus_mean",
                                   "se"], rows)


def _state_title(p_star, samples):
    """The panel title of a state: the prescribed stress of the samples' modes at P*."""
    names = sorted({STRESS_LABEL[parse_name(x).mode.stress] for x in samples})
    largest = "" if p_star in FORCE_STATES else " (largest)"
    return f"{' or '.join(names)} = {p_star:g}{largest}"


def _panels(count):
    """A grid of COUNT panels (at least one), at most three a row; the spare ones hidden."""
    columns = min(3, max(1, count))
    rows = max(1, math.ceil(count / columns))
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.4 * rows + 0.4),
                             squeeze=False)
    for ax in axes.flat[max(1, count):]:
        ax.set_visible(False)
    return fig, axes.flat[:max(1, count)]


def pnc(series, runs, outdir):
    """P(N_c), the fraction of the grains with N_c contacts, at the states of PNC_STATES
    that the runs dumped, one panel each: mean over the specimens with error bars of one
    standard error (thesis Figs. 3.18, 3.23, 3.28, 3.39)."""
    samples = series["samples"]
    drawn = [p for p in PNC_STATES if any(p in found for x in samples for _, found in runs[x])]
    fig, axes = _panels(len(drawn))
    width = 0.8 / len(samples)
    rows = []
    for ax, p_star in zip(axes, drawn):
        for c, sample in enumerate(samples):
            counts = [found[p_star]["n_c"] for _, found in runs[sample] if p_star in found]
            if not counts:
                continue
            top = max(int(n.max()) for n in counts)
            mean, se = _mean_se([np.bincount(n, minlength=top + 1) / len(n) for n in counts])
            k = np.arange(top + 1)
            ax.bar(k - 0.4 + (c + 0.5) * width, mean, width=width,
                   yerr=None if np.isnan(se).all() else se, capsize=1, color=f"C{c}",
                   label=_label(sample, series["parameter"]))
            rows += [(sample, p_star, int(ki), mi, si) for ki, mi, si in zip(k, mean, se)]
        ax.set_title(_state_title(p_star, samples), fontsize="medium")
    for ax in axes:
        ax.set_xlabel(r"contacts per grain $N_c$")
        ax.set_ylabel(r"$P(N_c)$")
    if rows:
        axes[0].legend(frameon=False, fontsize="x-small")
    fig.suptitle(series["title"], fontsize="medium")
    _save(fig, outdir, "pnc", ["sample", "P_star", "N_c", "P_mean", "P_se"], rows)


def kind_densities(specimens, scale):
    """The F_N densities by kind of the specimens [(F_0, state_pairs)] of one sample at one
    state, F_N over F_0 (SCALE f0) or over the <F_N> of the state's contacts (mean), on
    FORCE_BINS common bins from the smallest to the largest value: each specimen's density
    of a kind is (its pairs of the kind in the bin) / (its interactions x bin width), so
    that it integrates to the kind's fraction of the interactions. Returns the edges and
    per kind the mean and standard error of the densities over the specimens, the mean
    number of pairs of the kind and the mean fraction; None without a pair to draw."""
    scaled = []
    for f0, state in specimens:
        unit = f0 if scale == "f0" else state["mean_fn"]
        # (<F_N> <= 0 or nan: no scale, as for compute wetgran/contacts' forces mean)
        if unit > 0 and state["pairs"]:
            scaled.append(({k: v / unit for k, v in state["fn"].items()}, state["pairs"]))
    if not scaled:
        return None
    values = np.concatenate([v for fn, _ in scaled for v in fn.values()])
    if not values.size:
        return None
    lo, hi = values.min(), values.max()
    edges = np.linspace(lo, hi if hi > lo else lo + 1, FORCE_BINS + 1)
    width = edges[1] - edges[0]
    kinds = {}
    for kind in FORCE_KINDS:
        dens = [np.histogram(fn[kind], bins=edges)[0] / (pairs * width) for fn, pairs in scaled]
        mean, se = _mean_se(dens)
        kinds[kind] = (mean, se, np.mean([len(fn[kind]) for fn, _ in scaled]),
                       np.mean([len(fn[kind]) / pairs for fn, pairs in scaled]))
    return edges, kinds, len(scaled)


def forces(series, runs, outdir, name, scale):
    """Densities of F_N over the unit of SCALE (FORCE_SCALES) by kind of interaction at
    every dumped state of FORCE_STATES and the largest P*, one panel per state: samples
    as colours, kinds as line styles, the mean over the specimens; each kind's density
    integrates to its fraction of the interactions of the state (kind_densities)."""
    samples = series["samples"]
    drawn = sorted({p for x in samples for _, found in runs[x] for p in found})
    fig, axes = _panels(len(drawn))
    rows = []
    for ax, p_star in zip(axes, drawn):
        for c, sample in enumerate(samples):
            got = kind_densities([(f0, found[p_star]) for f0, found in runs[sample]
                                  if p_star in found], scale)
            if got is None:
                continue
            edges, kinds, specimens = got
            mid = 0.5 * (edges[1:] + edges[:-1])
            for kind, (mean, se, count, fraction) in kinds.items():
                ax.plot(mid, mean, drawstyle="steps-mid", color=f"C{c}",
                        linestyle=FORCE_KINDS[kind][0])
                rows += [(sample, p_star, kind, specimens, count, fraction, lo, hi, mi, si)
                         for lo, hi, mi, si in zip(edges[:-1], edges[1:], mean, se)]
        ax.set_title(_state_title(p_star, samples), fontsize="medium")
    for ax in axes:
        ax.set_xlabel(FORCE_SCALES[name][1])
        ax.set_ylabel("probability density")
        if scale == "mean" and rows:      # the exponential-like tail (Figs. 3.14(b), 3.15)
            ax.set_yscale("log")
    handles = [Line2D([], [], color=f"C{c}", label=_label(x, series["parameter"]))
               for c, x in enumerate(samples)]
    handles += [Line2D([], [], color="k", linestyle=style, label=label)
                for style, label in FORCE_KINDS.values()]
    axes[0].legend(handles=handles, frameon=False, fontsize="x-small")
    fig.suptitle(series["title"], fontsize="medium")
    _save(fig, outdir, name, ["sample", "P_star", "kind", "specimens", "pairs_mean",
                              "fraction_mean", "bin_lo", "bin_hi", "density_mean",
                              "density_se"], rows)


def distributions(out, campaign, series, outdir):
    """P(N_c) (pnc) and the F_N densities by kind (forces, forces-mean) from the dumps of
    the runs of the series' samples."""
    runs = {x: [run_states(d, FORCE_STATES) for d in member_dirs(out, x, campaign.seeds)]
            for x in series["samples"]}
    pnc(series, runs, outdir)
    for name, (scale, _) in FORCE_SCALES.items():
        forces(series, runs, outdir, name, scale)


def slices(out, campaign, series, outdir):
    """Specimen 1 of each sample at the first state, side by side."""
    from . import slices as wsl
    pmin = float(campaign.options.get("pmin", 1e-3))
    panels = []
    for sample in series["samples"]:
        d = member_dirs(out, sample, campaign.seeds[:1])[0]
        state = state_number(d, pmin)
        pair = _dump_pair(d, state) if state else None
        if not pair:
            continue
        f0 = we.read_rows(os.path.join(d, "scales.csv"))[0]["F0"]
        sub = os.path.join(outdir, "slices")
        os.makedirs(sub, exist_ok=True)
        rc = wsl.main(["dumps", pair[0], pair[1], "-o", sub, "--state", sample, "--f0", f0])
        if rc == 0:
            panels.append((sample, os.path.join(sub, f"slice_{sample}_sign.png")))
    if not panels:
        return
    fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3.6), squeeze=False)
    for ax, (sample, png) in zip(axes[0], panels):
        ax.imshow(plt.imread(png))
        ax.set_title(_label(sample, series["parameter"]), fontsize="small")
        ax.axis("off")
    _save(fig, outdir, "slices", ["sample", "figure"],
          [(s, os.path.relpath(p, outdir)) for s, p in panels])


def draw(out, campaign, name):
    """Every figure of series NAME, and its series.csv (written last: the marker)."""
    series = campaign.series[name]
    outdir = os.path.join(out, "series", name)
    os.makedirs(outdir, exist_ok=True)
    x_key = "sigma_m_star" if series["parameter"] == "mode" else "P_star"
    curves(out, series, ("e",), outdir, "compression", ("void ratio $e$",), x_key)
    curves(out, series, ("z_c", "z_d"), outdir, "coordination", ("$z_c$", "$z_d$"), x_key)
    header, rows = parameters(out, series, outdir)
    k0(out, series, outdir)
    lateral(out, series, outdir)
    distributions(out, campaign, series, outdir)
    if series["parameter"] == "v0":
        slices(out, campaign, series, outdir)
    write_csv(os.path.join(outdir, "series.csv"), header, rows)

