"""The three regimes of a compression curve e(P*) (doc/results.md), each by one rule and one
fit, for the study's messages, the ensembles and the series (standard library only). All
rules read the loading branch (the state-table rows with branch "loading"), in table order:

* lambda, the collapse slope of Regime II: the least-squares fit of e = e_ref - lambda
  ln(P*/P*_ref) over ``LAMBDA_RANGE``, 0.04 <= P* <= 2, the thesis' interval
  (``collapse_slope``);
* the steepest decade: the collapse is curved, so lambda depends on the interval; the same
  fit over each window of consecutive loading states (P* increasing) that spans one decade
  of P* (5 states of the grid P* = 10^(k/4)), the largest slope and its window
  (``lambda_steepest_decade``);
* the end of Regime I, two rules side by side: the largest loading P* before e first falls
  more than ``REGIME_I_DROP`` (absolute) below e of the first loading state
  (``regime_i_end``), and the same with the drop ``REGIME_I_RELATIVE_DROP`` times the total
  collapse, e of the first loading state minus e at the largest loading P*
  (``regime_i_end_relative``);
* the start of Regime III: the loading P* from which the local slope between consecutive
  loading states, after its largest value, first falls below ``REGIME_III_SLOPE`` lambda
  (``regime_iii_start``)."""

import math
import statistics

REGIME_I_DROP = 0.02        # end of Regime I: e has fallen by this much below its first value
# end of Regime I, relative rule: e has fallen by this fraction of the total collapse below
# its first value. 5 %: far above the creep of the plateau (e constant to 1e-3 over Regime I
# in the doc/results curves) and small against the collapse, so that the end lies at the
# onset of the drop: one grid step (a factor 10^(1/4)) after the absolute rule on the five
# seed-1 curves of doc/results (Phi_0 = 0.30 to 0.40, total collapse 0.8 to 1.65: a drop
# of 0.04 to 0.08); unlike the absolute 0.02 it does not depend on the scale of e, so that
# loose and dense samples (and the lab curves) compare
REGIME_I_RELATIVE_DROP = 0.05
REGIME_III_SLOPE = 0.25     # start of Regime III: local slope below this fraction of lambda
LAMBDA_RANGE = (0.04, 2.0)  # collapse fit range of P* (SCENES.md 4, natural log)
DECADE = 10.0               # the steepest-decade window spans this factor of P*
# relative tolerance on that factor: above the rounding of stored grid values (6 or more
# significant digits: 1e-5 on a ratio), far below a grid step (a factor 10^(1/4))
DECADE_TOLERANCE = 1e-4


def loading_states(rows):
    """The rows of the loading branch, in table order."""
    return [r for r in rows if r["branch"] == "loading"]


def fit_lambda(p_star, e, pmin, pmax, pref=None):
    """Least-squares fit of e = e_ref - lambda ln(P*/P*_ref) over pmin <= P* <= pmax.

    P*_ref defaults to pmin. Returns a dict: lambda, e_ref, pref, n (points used), rms
    (root mean square residual of e), pmin, pmax; ValueError with fewer than 2 points."""
    if not 0 < pmin < pmax:
        raise ValueError(f"the fit range needs 0 < pmin < pmax, got {pmin}, {pmax}")
    pref = pmin if pref is None else pref
    if pref <= 0:
        raise ValueError(f"P*_ref must be > 0, got {pref}")
    pts = [(math.log(float(p)), float(y)) for p, y in zip(p_star, e)
           if pmin <= float(p) <= pmax]
    n = len(pts)
    if n < 2:
        raise ValueError(f"{n} state(s) with {pmin} <= P* <= {pmax}: a fit needs 2 or more")
    mx = statistics.fsum(x for x, _ in pts) / n
    my = statistics.fsum(y for _, y in pts) / n
    sxy = statistics.fsum((x - mx) * (y - my) for x, y in pts)
    sxx = statistics.fsum((x - mx) ** 2 for x, _ in pts)
    slope = sxy / sxx
    rms = math.sqrt(statistics.fsum((y - my - slope * (x - mx)) ** 2 for x, y in pts) / n)
    return {"lambda": -slope, "e_ref": my - slope * (mx - math.log(pref)), "pref": pref, "n": n,
            "rms": rms, "pmin": pmin, "pmax": pmax}


def collapse_slope(rows, lo, hi):
    """lambda of the loading states (state-table rows) with lo <= P* <= hi; None with fewer
    than 2 states."""
    loading = loading_states(rows)
    try:
        return fit_lambda([r["P_star"] for r in loading], [r["e"] for r in loading],
                          lo, hi)["lambda"]
    except ValueError:
        return None


def lambda_steepest_decade(rows):
    """The steepest decade of the collapse: (lambda, lo, hi), the largest least-squares
    lambda (as collapse_slope's) of the windows of consecutive loading states, P* increasing
    state to state, from lo to hi = DECADE lo (within DECADE_TOLERANCE); the first such
    window on a tie. None when no window spans a decade."""
    loading = loading_states(rows)
    p = [float(r["P_star"]) for r in loading]
    e = [float(r["e"]) for r in loading]
    steepest = None
    for first in range(len(p)):
        top = DECADE * p[first]
        last = first
        while last + 1 < len(p) and p[last] < p[last + 1] <= top * (1 + DECADE_TOLERANCE):
            last += 1
        if p[last] < top * (1 - DECADE_TOLERANCE):
            continue
        lam = fit_lambda(p[first:last + 1], e[first:last + 1], p[first], p[last])["lambda"]
        if steepest is None or lam > steepest[0]:
            steepest = (lam, p[first], p[last])
    return steepest


def regime_i_end(rows, drop=REGIME_I_DROP):
    """The largest loading P* before e first falls more than drop below e of the first
    loading state; None when there is no loading state."""
    loading = loading_states(rows)
    if not loading:
        return None
    e0, end = float(loading[0]["e"]), None
    for r in loading:
        if float(r["e"]) < e0 - drop:
            break
        end = float(r["P_star"])
    return end


def regime_i_end_relative(rows, fraction=REGIME_I_RELATIVE_DROP):
    """regime_i_end with a drop of fraction x the total collapse (e of the first loading
    state minus e at the largest loading P*); None when there is no loading state or e at
    the largest loading P* is not below its first value. A member still running measures
    the collapse to the largest P* it has reached."""
    loading = loading_states(rows)
    if not loading:
        return None
    deepest = max(loading, key=lambda r: float(r["P_star"]))
    collapse = float(loading[0]["e"]) - float(deepest["e"])
    if collapse <= 0:
        return None
    return regime_i_end(rows, fraction * collapse)


def regime_iii_start(rows, lam, fraction=REGIME_III_SLOPE):
    """The loading P* from which the local slope -de/d ln P* (between consecutive loading
    states), after its largest value, first falls below fraction x lambda: the end of the
    collapse; None without lambda or when the slope never falls so low."""
    loading = loading_states(rows)
    if lam is None or len(loading) < 3:
        return None
    slopes = [-(float(b["e"]) - float(a["e"])) /
              (math.log(float(b["P_star"])) - math.log(float(a["P_star"])))
              for a, b in zip(loading, loading[1:])]
    top = max(range(len(slopes)), key=lambda k: slopes[k])
    for k in range(top, len(slopes)):
        if slopes[k] < fraction * lam:
            return float(loading[k]["P_star"])
    return None
