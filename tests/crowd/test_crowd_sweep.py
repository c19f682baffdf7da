"""Population sweeps: the same rows on any worker count, resumable, paired summaries."""

from __future__ import annotations

import csv
from pathlib import Path

import pandas as pd
import pytest

from parksim.crowd.mixes import parse_mix, penetration
from parksim.crowd.summary import read_crowd, summarise_crowd
from parksim.crowd.sweep import CrowdEpisode, run_crowd_sweep, timeline_path
from parksim.errors import InputError
from tests.crowd.lots import TIMING, write_scenario


@pytest.fixture
def scenario(tmp_path: Path) -> str:
    return write_scenario(tmp_path)


def episodes(scenario: str) -> list[CrowdEpisode]:
    mixes = penetration("guarded=0.2..1:0.4", "meek")
    return [
        CrowdEpisode(scenario, mix, 0.8, seed, 600.0, 300.0, "graph", None)
        for mix in mixes
        for seed in range(3)
    ]


def untimed(path: Path) -> pd.DataFrame:
    return read_crowd(path).drop(columns=TIMING)


def test_the_same_rows_on_one_and_two_workers(scenario, tmp_path):
    one, two = tmp_path / "one.csv", tmp_path / "two.csv"
    list(run_crowd_sweep(episodes(scenario), one, workers=1))
    list(run_crowd_sweep(episodes(scenario), two, workers=2))
    a, b = untimed(one), untimed(two)
    assert len(a) > 100 and a.equals(b)
    assert timeline_path(one).read_bytes() == timeline_path(two).read_bytes()
    assert set(a["mix"]) == {"guarded=0.2 meek=0.8", "guarded=0.6 meek=0.4", "guarded=1"}


def test_a_resumed_sweep_drops_a_half_written_episode_and_ends_the_same(scenario, tmp_path):
    whole, cut = tmp_path / "whole.csv", tmp_path / "cut.csv"
    eps = episodes(scenario)
    list(run_crowd_sweep(eps, whole))
    list(run_crowd_sweep(eps[:4], cut))
    # a kill after an episode's rows but before its timeline: rows of a fifth, half a line
    lines = whole.read_text().splitlines(keepends=True)
    at = {c: i for i, c in enumerate(next(csv.reader(lines[:1])))}
    label, _, seed = eps[4].key
    fifth = [
        line
        for line, row in zip(lines[1:], csv.reader(lines[1:]), strict=True)
        if row[at["mix"]] == label and row[at["seed"]] == seed
    ]
    with open(cut, "a") as f:
        f.writelines(fifth[:3])
        f.write("0.8,crowdlot,gra")
    with pytest.raises(InputError, match="--resume"):
        list(run_crowd_sweep(eps, cut))
    progress = list(run_crowd_sweep(eps, cut, resume=True))
    assert progress[-1] == (len(eps) - 4, len(eps) - 4)
    assert untimed(cut).equals(untimed(whole))


def test_the_summary_pairs_strategies_inside_episodes(scenario, tmp_path):
    out = tmp_path / "s.csv"
    list(run_crowd_sweep(episodes(scenario), out))
    frame = read_crowd(out)
    table = summarise_crowd(frame, "meek")
    row = table[(table["mix"] == "guarded=0.6 meek=0.4") & (table["strategy"] == "guarded")]
    assert len(row) == 1 and row["pairs"].iloc[0] == 3
    # the paired difference is the mean of the per-episode differences
    parked = frame[
        (frame["outcome"] == "parked")
        & (frame["mix"] == "guarded=0.6 meek=0.4")
        & (frame["role"] == "searcher")
    ]
    means = parked.groupby(["seed", "strategy"])["cost"].mean().unstack()
    assert row["diff"].iloc[0] == pytest.approx((means["guarded"] - means["meek"]).mean())
    assert table[table["strategy"] == "meek"]["diff"].isna().all()
    assert "meek (background)" in set(table["strategy"])


def test_mixes_from_the_command_line():
    assert parse_mix("prudent=0.5,guarded=0.5") == (("guarded", 0.5), ("prudent", 0.5))
    assert parse_mix("guarded") == (("guarded", 1.0),)
    mixes = penetration("guarded=0..1:0.25", "meek=0.5,prudent=0.5")
    assert mixes[0] == (("meek", 0.5), ("prudent", 0.5))
    assert mixes[1] == (("guarded", 0.25), ("meek", 0.375), ("prudent", 0.375))
    assert mixes[-1] == (("guarded", 1.0),) and len(mixes) == 5
    with pytest.raises(InputError, match="unknown strategy 'bogus'"):
        parse_mix("bogus=1")
    with pytest.raises(InputError, match="NAME=A..B:STEP"):
        penetration("guarded=0-1", "meek")
    with pytest.raises(InputError, match="is the strategy whose share is swept"):
        penetration("guarded=0..1:0.5", "guarded")
