"""Summary statistics: the intervals, the pairing, and what counts."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from parksim.experiments.summary import summarise, t_interval, t_quantile, wilson_interval


@pytest.mark.parametrize(
    ("df", "table"), [(1, 12.706205), (3, 3.182446), (10, 2.228139), (30, 2.042272)]
)
def test_t_quantile_is_the_tables(df, table):
    assert t_quantile(0.975, df) == pytest.approx(table, abs=1e-6)
    assert math.isnan(t_quantile(0.975, 0))


def test_t_interval_of_known_values():
    mean, lo, hi, n = t_interval([1.0, 2.0, 3.0, 4.0, float("nan")])
    half = 3.182446 * math.sqrt(5 / 3) / 2  # t(0.975, 3) * sd / sqrt(4)
    assert (mean, n) == (2.5, 4)
    assert lo == pytest.approx(2.5 - half) and hi == pytest.approx(2.5 + half)
    assert math.isnan(t_interval([7.0])[1]) and t_interval([])[3] == 0


def test_wilson_interval_of_known_values():
    share, lo, hi = wilson_interval(8, 10)
    assert share == 0.8 and lo == pytest.approx(0.4902, abs=1e-4)
    assert hi == pytest.approx(0.9433, abs=1e-4)
    assert wilson_interval(10, 10)[2] == pytest.approx(1.0)
    assert wilson_interval(0, 10)[1] == pytest.approx(0.0, abs=1e-12)


def _row(strategy, seed, cost, outcome="parked", occupancy=0.8):
    return dict(
        backend="graph",
        strategy=strategy,
        solver="",
        occupancy=occupancy,
        seed=seed,
        outcome=outcome,
        cost=cost if outcome == "parked" else np.nan,
        regret=cost - 10 if outcome == "parked" else np.nan,
        drive_m=1.0,
        walk_m=2.0 if outcome == "parked" else np.nan,
        search_time_s=3.0,
        co2_g=np.nan,  # the graph backend has no emission model
        fuel_g=np.nan,
    )


def test_paired_difference_against_prudent_by_seed():
    rows = [_row("prudent", s, c) for s, c in enumerate([10.0, 20.0, 30.0, 40.0])]
    rows += [_row("guarded", s, c) for s, c in enumerate([11.0, 23.0, 30.0, 41.0])]
    rows += [_row("guarded", 9, 5.0, occupancy=0.9)]  # no prudent partner: not paired
    rows += [
        _row("meek", 0, 0.0, outcome="error"),
        _row("meek", 1, 15.0),
        _row("meek", 2, 0.0, outcome="no_spot"),
    ]
    table = summarise(pd.DataFrame(rows)).set_index(["strategy", "occupancy"])
    guarded = table.loc[("guarded", 0.8)]
    mean, lo, hi, n = t_interval([1.0, 3.0, 0.0, 1.0])
    assert guarded["cost_vs_prudent_mean"] == pytest.approx(mean)
    assert guarded["cost_vs_prudent_lo"] == pytest.approx(lo) and guarded["pairs"] == 4
    assert table.loc[("guarded", 0.9)]["pairs"] == 0
    meek = table.loc[("meek", 0.8)]
    assert meek["episodes"] == 3 and meek["errors"] == 1
    assert meek["parked_share"] == 0.5  # of the episodes that ran
    assert meek["cost_mean"] == 15.0 and meek["drive_m_mean"] == 1.0
    assert meek["cost_vs_prudent_mean"] == pytest.approx(-5.0)
    assert table.loc[("prudent", 0.8)]["cost_vs_prudent_mean"] == 0.0
    assert list(table.index.get_level_values(0)) == ["prudent", "guarded", "guarded", "meek"]
