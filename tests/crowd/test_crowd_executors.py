"""Population sweeps on every executor give the same rows, and one sweep at a time writes
an output: the CSV's lock, as single-ego sweeps take it."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from parksim.crowd.summary import read_crowd
from parksim.crowd.sweep import CrowdEpisode, run_crowd_sweep, timeline_path
from parksim.experiments.store import ResultsBusy, lock_path
from parksim.scenario.searchers import penetration
from tests.crowd.lots import TIMING, write_scenario
from tests.experiments.sweep_support import local_cluster


@pytest.fixture
def episodes(tmp_path: Path) -> list[CrowdEpisode]:
    path = write_scenario(tmp_path)
    return [
        CrowdEpisode(path, mix, 0.8, seed, 600.0, 300.0, "graph", None, 0.5)
        for mix in penetration("guarded=0.2..1:0.4", "meek")
        for seed in range(3)
    ]


def files(out: Path) -> tuple[str, str]:
    rows = read_crowd(out).drop(columns=TIMING).to_csv(index=False)
    return rows, timeline_path(out).read_text()


def test_the_same_rows_in_process_on_a_pool_and_on_dask(episodes, tmp_path):
    pytest.importorskip("distributed")
    one, pool, dask = tmp_path / "one.csv", tmp_path / "pool.csv", tmp_path / "dask.csv"
    list(run_crowd_sweep(episodes, one, workers=1))
    list(run_crowd_sweep(episodes, pool, workers=2))
    with local_cluster(2) as cluster:
        progress = list(run_crowd_sweep(episodes, dask, scheduler=cluster.scheduler_address))
    assert progress[-1] == (len(episodes), len(episodes))
    assert files(one) == files(pool) == files(dask)
    assert len(read_crowd(one)) > 50


def test_a_second_writer_is_refused_and_the_files_stay(episodes, tmp_path):
    out = tmp_path / "busy.csv"
    list(run_crowd_sweep(episodes[:2], out))
    before = (out.read_bytes(), timeline_path(out).read_bytes())
    holder = textwrap.dedent(
        f"""
        import sys, time
        from parksim.experiments.store import acquire_lock
        lock = acquire_lock({str(out)!r})
        print("held", flush=True)
        sys.stdin.readline()
        """
    )
    proc = subprocess.Popen(
        [sys.executable, "-c", holder], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    )
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "held"
        for resume, overwrite in ((True, False), (False, True)):
            with pytest.raises(ResultsBusy, match="another sweep is writing it"):
                list(run_crowd_sweep(episodes, out, resume=resume, overwrite=overwrite))
        assert (out.read_bytes(), timeline_path(out).read_bytes()) == before
    finally:
        proc.communicate("\n", timeout=30)
    assert lock_path(out).exists()
    progress = list(run_crowd_sweep(episodes, out, resume=True))  # free again: it goes on
    assert progress[-1] == (len(episodes) - 2, len(episodes) - 2)


def test_the_lock_is_held_while_the_sweep_runs(episodes, tmp_path):
    out = tmp_path / "running.csv"
    sweep = run_crowd_sweep(episodes, out)
    next(sweep)  # one episode written: the sweep is under way
    with pytest.raises(ResultsBusy):
        list(run_crowd_sweep(episodes, out, resume=True))
    list(sweep)
    list(run_crowd_sweep(episodes, out, resume=True))  # released at the end


def test_an_overwrite_replaces_only_a_population_file(episodes, tmp_path):
    from parksim.errors import InputError

    out = tmp_path / "data.csv"
    out.write_text("my,own,data\n1,2,3\n")
    with pytest.raises(InputError, match="is not a population sweep's file"):
        list(run_crowd_sweep(episodes[:1], out, overwrite=True))
    assert out.read_text() == "my,own,data\n1,2,3\n"
