"""Summary of a sweep: per strategy and occupancy, means with 95% intervals.

Intervals: Student-t intervals for means (``mean +- t(0.975, n-1) * sd / sqrt(n)``); the share
parked uses the Wilson score interval (a t-interval on a 0/1 share collapses at 0% and 100%).
The paired difference of cost against prudent is the t-interval of the per-seed differences
(same scenario, information level, occupancy and seed; both episodes parked). The paired
difference against bayes (``cost_vs_bayes``) pairs every row with bayes told the paper's
information (level ``exact``) on the same occupancy and seed: what a strategy, with what it is
told, loses against the best car with an exact counter and adjacent sensing.

Which episodes count: error rows are left out of everything (and counted). cost, regret and
walk_m exist for parked episodes only; drive_m, search_time_s and the emissions (co2_g, fuel_g:
SUMO only) cover every episode that ran.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from parksim.experiments.store import ResultsError, read_results

BASELINE = "prudent"
METRICS = ("cost", "regret", "drive_m", "walk_m", "search_time_s", "co2_g", "fuel_g")
GROUP = ["backend", "strategy", "solver", "information", "occupancy"]
BAYES = "bayes"
EXACT_LEVEL = "exact"
LEVEL = 0.95


def t_quantile(p: float, df: int) -> float:
    """Quantile of Student's t (scipy), NaN below one degree of freedom."""
    return float(stats.t.ppf(p, df)) if df >= 1 else math.nan


def t_interval(values) -> tuple[float, float, float, int]:
    """(mean, low, high, n) of the finite values; the interval is NaN below two values."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    n = len(x)
    if n == 0:
        return math.nan, math.nan, math.nan, 0
    mean = float(x.mean())
    if n < 2:
        return mean, math.nan, math.nan, n
    half = t_quantile(0.5 + LEVEL / 2, n - 1) * float(x.std(ddof=1)) / math.sqrt(n)
    return mean, mean - half, mean + half, n


def wilson_interval(successes: int, n: int) -> tuple[float, float, float]:
    """(share, low, high): the Wilson score interval of a binomial share (scipy)."""
    if n == 0:
        return math.nan, math.nan, math.nan
    ci = stats.binomtest(int(successes), int(n)).proportion_ci(LEVEL, method="wilson")
    return successes / n, float(ci.low), float(ci.high)


def summarise(frame: pd.DataFrame) -> pd.DataFrame:
    """One row per (backend, strategy, solver, information, occupancy), in the order strategies
    (and levels) appear."""
    if "information" not in frame:  # rows from before the information levels
        frame = frame.assign(information=EXACT_LEVEL)
    order = list(dict.fromkeys(frame["strategy"]))
    levels = list(dict.fromkeys(frame["information"]))
    ran = frame[frame["outcome"] != "error"]
    parked = ran[ran["outcome"] == "parked"]
    pair = ["backend", "information", "occupancy", "seed"]
    baseline = parked[parked["strategy"] == BASELINE].set_index(pair)
    bayes = parked[(parked["strategy"] == BAYES) & (parked["information"] == EXACT_LEVEL)]
    bayes_cost = bayes.set_index(["backend", "occupancy", "seed"])["cost"]
    out = []
    groups = frame.groupby(GROUP, sort=False)
    for (backend, strategy, solver, information, occupancy), group in groups:
        ok = group[group["outcome"] != "error"]
        row = dict(
            backend=backend,
            strategy=strategy,
            solver=solver,
            information=information,
            occupancy=occupancy,
            episodes=len(group),
            errors=int((group["outcome"] == "error").sum()),
        )
        share, lo, hi = wilson_interval(int((ok["outcome"] == "parked").sum()), len(ok))
        row.update(parked_share=share, parked_lo=lo, parked_hi=hi)
        for metric in METRICS:
            source = ok[ok["outcome"] == "parked"] if metric in ("cost", "regret", "walk_m") else ok
            mean, lo, hi, n = t_interval(source[metric])
            row.update({f"{metric}_mean": mean, f"{metric}_lo": lo, f"{metric}_hi": hi})
        mine = ok[ok["outcome"] == "parked"].set_index(pair)["cost"]
        if strategy != BASELINE and not baseline.empty:
            diff = (mine - baseline["cost"]).dropna()
            mean, lo, hi, n = t_interval(diff)
        elif strategy == BASELINE:
            mean, lo, hi, n = 0.0, 0.0, 0.0, len(mine)
        else:
            mean, lo, hi, n = math.nan, math.nan, math.nan, 0
        row.update(cost_vs_prudent_mean=mean, cost_vs_prudent_lo=lo, cost_vs_prudent_hi=hi, pairs=n)
        if bayes_cost.empty:
            mean, lo, hi, n = math.nan, math.nan, math.nan, 0
        else:
            mine3 = mine.reset_index("information", drop=True)
            mean, lo, hi, n = t_interval((mine3 - bayes_cost).dropna())
        row.update(cost_vs_bayes_mean=mean, cost_vs_bayes_lo=lo, cost_vs_bayes_hi=hi)
        out.append(row)
    table = pd.DataFrame(out)
    if table.empty:
        return table
    table["_rank"] = table["strategy"].map({s: i for i, s in enumerate(order)})
    table["_level"] = table["information"].map({s: i for i, s in enumerate(levels)})
    by = ["backend", "_rank", "solver", "_level", "occupancy"]
    table = table.sort_values(by, kind="stable")
    return table.drop(columns=["_rank", "_level"]).reset_index(drop=True)


def summary_path(results: str | Path) -> Path:
    results = Path(results)
    return results.with_name(results.stem + ".summary.csv")


def write_summary(results: str | Path) -> tuple[Path, pd.DataFrame]:
    table = summarise(read_results(results))
    path = summary_path(results)
    try:
        table.to_csv(path, index=False, float_format="%.6g")
    except OSError as err:  # a folder there, no room, no permission
        raise ResultsError(f"{path}: cannot write the summary ({err.strerror or err})") from None
    return path, table


def _pm(mean: float, lo: float, hi: float, digits: int = 1) -> str:
    if not math.isfinite(mean):
        return "-"
    if not math.isfinite(lo):
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} ± {(hi - lo) / 2:.{digits}f}"


def format_table(table: pd.DataFrame) -> str:
    """The summary as text: mean ± half-width of the 95% interval."""
    if table.empty:
        return "(no episodes)"
    several = {c: table[c].nunique() > 1 for c in ("backend", "solver", "information")}
    heads = [
        "strategy",
        "occupancy",
        "n",
        "parked",
        "cost",
        "regret",
        "drive_m",
        "walk_m",
        "search_s",
        "cost - prudent",
    ]
    emissions = bool(table["co2_g_mean"].notna().any())  # SUMO rows: their CO2 too
    if emissions:
        heads.insert(-1, "co2_g")
    lines = []
    for _, r in table.iterrows():
        name = r["strategy"] + (f" [{r['solver']}]" if several["solver"] and r["solver"] else "")
        name = (f"{r['backend']}:" if several["backend"] else "") + name
        name += f" @{r['information']}" if several["information"] else ""
        parked = "-" if not math.isfinite(r["parked_share"]) else f"{100 * r['parked_share']:.0f}%"
        n = f"{r['episodes'] - r['errors']}" + (f" ({r['errors']} err)" if r["errors"] else "")
        lines.append(
            [
                name,
                f"{r['occupancy']:g}",
                n,
                parked,
                _pm(r["cost_mean"], r["cost_lo"], r["cost_hi"]),
                _pm(r["regret_mean"], r["regret_lo"], r["regret_hi"]),
                _pm(r["drive_m_mean"], r["drive_m_lo"], r["drive_m_hi"]),
                _pm(r["walk_m_mean"], r["walk_m_lo"], r["walk_m_hi"]),
                _pm(r["search_time_s_mean"], r["search_time_s_lo"], r["search_time_s_hi"]),
                *([_pm(r["co2_g_mean"], r["co2_g_lo"], r["co2_g_hi"])] if emissions else []),
                "baseline"
                if r["strategy"] == BASELINE
                else _pm(
                    r["cost_vs_prudent_mean"], r["cost_vs_prudent_lo"], r["cost_vs_prudent_hi"]
                ),
            ]
        )
    widths = [max(len(h), *(len(line[i]) for line in lines)) for i, h in enumerate(heads)]

    def fmt(cells):
        return "  ".join(
            c.ljust(w) if i < 2 else c.rjust(w)
            for i, (c, w) in enumerate(zip(cells, widths, strict=True))
        ).rstrip()

    text = [fmt(heads), fmt(["-" * w for w in widths])] + [fmt(line) for line in lines]
    text.append(
        "mean ± half-width of the 95% t-interval; parked: share of episodes (Wilson"
        " interval in the summary CSV); cost - prudent: paired by seed."
        + (
            "\nco2_g: grams of CO2 from the gate to the stop (SUMO's emission model)."
            if emissions
            else ""
        )
    )
    return "\n".join(text)
