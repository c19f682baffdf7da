"""The per-decision log (``--decisions``): a row per decision, matching the episode it logs."""

from __future__ import annotations

import csv
import importlib.util
import json
from pathlib import Path

import pytest

import parksim
from parksim.cli import main
from parksim.decisions import COLUMNS
from tests.conftest import SCENARIOS

PAPER_IVA = SCENARIOS / "paper_iva.toml"


def _rows(path: Path) -> list[dict]:
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def _check_follows_the_path(rows: list[dict], record) -> None:
    """Each move is to the next node of the path; the last decision parks where it parked."""
    moves = [r for r in rows if r["choice"] not in ("park", "lap")]
    assert [r["node"] for r in moves] == record.path[: len(moves)]
    assert [r["choice"] for r in moves] == record.path[1 : len(moves) + 1]
    assert rows[-1]["choice"] == "park" and rows[-1]["node"] == record.parked_node
    assert [int(r["decision"]) for r in rows] == list(range(1, len(rows) + 1))
    for r in rows:
        values = json.loads(r["values"])
        if r["choice"] not in ("park", "lap"):
            assert r["choice"] in values  # the value of the direction it took is logged
        assert int(r["counter"]) >= 0 and int(r["sensed_free"]) >= 0


@pytest.mark.parametrize("seed", [0, 4])
def test_graph_log_has_a_row_per_cycle_along_the_path(tmp_path: Path, seed: int):
    out = tmp_path / "d.csv"
    record = parksim.run(PAPER_IVA, strategy="guarded", seed=seed, decisions=out)
    rows = _rows(out)
    assert len(rows) == record.cycles + record.replans
    _check_follows_the_path(rows, record)
    assert {r["seed"] for r in rows} == {str(seed)} and {r["strategy"] for r in rows} == {"guarded"}
    times = [float(r["time_s"]) for r in rows]
    assert times == sorted(times) and times[0] == 0.0


def test_sumo_log_follows_the_drive(tmp_path: Path):
    out = tmp_path / "d.csv"
    record = parksim.run(PAPER_IVA, strategy="guarded", seed=1, backend="sumo", decisions=out)
    assert record.outcome == "parked"
    rows = _rows(out)
    assert len(rows) == record.cycles + record.replans
    _check_follows_the_path(rows, record)


def test_sumo_reroute_log_names_the_area_sumo_heads_for(tmp_path: Path):
    out = tmp_path / "d.csv"
    record = parksim.run(PAPER_IVA, strategy="sumo-reroute", seed=1, backend="sumo", decisions=out)
    rows = _rows(out)
    assert len(rows) == record.cycles
    assert [r["node"] for r in rows] == record.path[: len(rows)]
    assert all(r["choice"].startswith("area ") and len(r["choice"]) > 5 for r in rows)


def test_cli_refuses_to_overwrite_without_consent(tmp_path: Path, capsys):
    out = tmp_path / "d.csv"
    out.write_text("keep me\n")
    assert main(["run", str(PAPER_IVA), "--decisions", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--overwrite" in err[0]
    assert out.read_text() == "keep me\n"
    assert main(["run", str(PAPER_IVA), "--decisions", str(out), "--overwrite"]) == 0
    assert _rows(out)[-1]["choice"] == "park"


@pytest.mark.parametrize("strategy, backend", [("guarded", "graph"), ("sumo-reroute", "sumo")])
def test_parquet_holds_the_rows_of_the_csv(tmp_path: Path, strategy: str, backend: str):
    pytest.importorskip("pyarrow")  # the test extra installs it
    import pandas as pd

    csv_out, parquet_out = tmp_path / "d.csv", tmp_path / "d.parquet"
    for out in (csv_out, parquet_out):
        parksim.run(PAPER_IVA, strategy=strategy, seed=2, backend=backend, decisions=out)
    from_parquet = pd.read_parquet(parquet_out)
    from_csv = pd.read_csv(csv_out, dtype={"node": str, "choice": str, "vehicle": str})
    assert list(from_parquet.columns) == list(from_csv.columns) == list(COLUMNS)
    assert len(from_parquet) > 1
    pd.testing.assert_frame_equal(from_parquet, from_csv, check_dtype=False)
    assert str(from_parquet["approximate"].dtype) == "bool"
    assert str(from_parquet["seed"].dtype) == "int64"


def test_parquet_without_pyarrow_is_one_line_and_exit_2(tmp_path: Path, capsys, monkeypatch):
    out = tmp_path / "d.parquet"
    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name == "pyarrow" else real(name, *a)
    )
    assert main(["run", str(PAPER_IVA), "--decisions", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "pyarrow" in err[0] and not out.exists()


def test_the_columns_are_the_rows_fields():
    from parksim.decisions import _COLUMN_TYPES

    assert tuple(_COLUMN_TYPES) == COLUMNS


def test_the_pinned_pyarrow_matches_libsumos_arrow():
    """libsumo prints a warning on import beside any other pyarrow (into a --json's stdout)."""
    import subprocess
    import sys

    pytest.importorskip("pyarrow")
    pytest.importorskip("libsumo")
    done = subprocess.run(
        [sys.executable, "-c", "import libsumo"], capture_output=True, text=True, check=True
    )
    assert done.stdout == "" and "pyarrow" not in done.stderr


def test_the_log_is_readable_as_any_output_file(tmp_path: Path):
    import os
    import stat

    mask = os.umask(0o022)
    try:
        out = tmp_path / "d.csv"
        parksim.run(PAPER_IVA, strategy="meek", seed=0, decisions=out)
    finally:
        os.umask(mask)
    assert stat.S_IMODE(out.stat().st_mode) == 0o644  # not mkstemp's private 0o600
