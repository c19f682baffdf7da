"""The command line on good input: run, --trace, --json, --plot, decide."""

from __future__ import annotations

import json

from parksim.cli import main
from tests.conftest import SCENARIOS

IVA = str(SCENARIOS / "paper_iva.toml")


def test_run_prints_a_summary(capsys):
    assert main(["run", IVA]) == 0
    out = capsys.readouterr().out
    assert "outcome    parked at r2c3" in out
    assert "cost       29.36" in out


def test_run_trace_shows_the_worst_case_values_of_every_decision(capsys):
    assert main(["run", IVA, "--trace"]) == 0
    out = capsys.readouterr().out
    assert "r3c8" in out and "-> r2c8" in out
    assert "r2c8 67.85, r3c7 74.83" in out  # the paper's k = 2
    assert "park here 22.36" in out


def test_run_json_is_the_record(capsys):
    assert main(["run", IVA, "--strategy", "secure", "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["parked_node"] == "r3c6" and record["outcome"] == "parked"
    assert record["path"] == ["entrance", "r3c8", "r3c7", "r3c6"]


def test_run_plot_writes_a_png(tmp_path, capsys):
    out = tmp_path / "lot.png"
    assert main(["run", IVA, "--plot", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000


def test_decide_answers_with_the_spec_fields(tmp_path, capsys):
    state = tmp_path / "state.json"
    state.write_text(
        json.dumps(
            {
                "scenario": IVA,
                "strategy": "guarded",
                "solver": "enumerate",
                "path": ["entrance", "r3c8"],
                "seen": {"r3c8": 0},
                "counter": 3,
                "seed": 0,
            }
        )
    )
    assert main(["decide", str(state)]) == 0
    answer = json.loads(capsys.readouterr().out)
    assert {"decision", "next", "values", "park_cost", "ms"} <= set(answer)
    assert answer["decision"] == "move" and answer["next"] == "r2c8"
    assert round(answer["values"]["r2c8"], 1) == 67.9 and round(answer["values"]["r3c7"], 1) == 74.8
    assert answer["park_cost"] is None
