"""Helpers for the sweep tests (importable by worker processes too)."""

from __future__ import annotations

from pathlib import Path

from parksim.experiments.store import DETERMINISTIC_COLUMNS, read_results

SMALL_SCENARIO = """\
name = "small"
description = "4 aisles x 9 nodes (56 spots), Euclidean edges: sweeps that run in seconds"

[layout]
rows = 4
columns = 9
row_gap = 16.0
col_gap = 2.5
door = "r1c1"

[costs]
edge_cost = "euclidean"

[occupancy]
mode = "random"
free_fraction = 0.2

[sweep]
strategies = ["guarded", "secure", "prudent", "meek", "optimistic", "pick-a-row", "random",
              "oracle"]
seeds = "0..5"
occupancy = [0.5, 0.8, 0.95]
backend = "graph"
workers = 1
"""


def rows_of(path: Path) -> set[tuple]:
    """A sweep CSV as a set of rows, without the wall-clock timing columns."""
    frame = read_results(path)[list(DETERMINISTIC_COLUMNS)]
    return set(frame.astype(str).itertuples(index=False, name=None))


def lines_of(path: Path) -> list[str]:
    return Path(path).read_text(encoding="utf-8").splitlines()


def sorted_rows_of(path: Path) -> list[tuple]:
    """A sweep CSV as a sorted list of rows (duplicates count), without the timing columns."""
    frame = read_results(path)[list(DETERMINISTIC_COLUMNS)]
    return sorted(frame.astype(str).itertuples(index=False, name=None))


def local_cluster(n_workers: int = 2, silence_logs: int = 40):
    """A Dask LocalCluster over loopback: worker processes with one thread each."""
    import distributed

    return distributed.LocalCluster(
        n_workers=n_workers,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
        silence_logs=silence_logs,
    )
