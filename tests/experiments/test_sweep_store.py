"""The sweep CSV on disk: partial lines, foreign files, scenario changes, and bad input."""

from __future__ import annotations

import pytest
from sweep_support import lines_of, rows_of

from parksim.cli import main
from parksim.experiments import plan_sweep, run_sweep
from parksim.experiments.store import ResultsError, ResultsFile


def test_resume_drops_a_trailing_partial_line(small_scenario, tmp_path):
    plan = plan_sweep(small_scenario, strategies="prudent,oracle", seeds="0..3")
    out, clean = tmp_path / "cut.csv", tmp_path / "clean.csv"
    run_sweep(plan, clean)
    text = clean.read_text()
    lines = text.splitlines(keepends=True)
    out.write_text("".join(lines[:5]) + lines[5][:17])  # killed in the middle of a write
    report = run_sweep(plan, out, resume=True)
    assert report.dropped_partial == 17 and report.skipped == 4 and report.ran == len(lines) - 5
    assert rows_of(out) == rows_of(clean)
    assert len(lines_of(out)) == len(lines)


def test_resume_refuses_a_csv_of_another_scenario(small_scenario, tmp_path):
    out = tmp_path / "sweep.csv"
    run_sweep(plan_sweep(small_scenario, strategies="prudent", seeds="2"), out)
    small_scenario.write_text(
        small_scenario.read_text().replace("row_gap = 16.0", "row_gap = 15.0")
    )
    changed = plan_sweep(small_scenario, strategies="prudent", seeds="2")
    with pytest.raises(ResultsError, match="scenario hash .* changed"):
        run_sweep(changed, out, resume=True)


def test_an_existing_csv_needs_resume_or_overwrite(small_scenario, tmp_path):
    out = tmp_path / "sweep.csv"
    plan = plan_sweep(small_scenario, strategies="prudent", seeds="2")
    run_sweep(plan, out)
    with pytest.raises(ResultsError, match="--resume"):
        run_sweep(plan, out)
    assert run_sweep(plan, out, overwrite=True).ran == len(plan.tasks())


def test_resume_refuses_a_file_that_is_not_a_sweep_csv(tmp_path):
    path = tmp_path / "other.csv"
    path.write_text("a,b\n1,2\n")
    with pytest.raises(ResultsError, match="header"):
        ResultsFile(path, "0" * 16, resume=True)


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--strategies", "guarded,nosuch"], "expected one of guarded, secure"),
        (["--strategies", "sumo-reroute"], "sumo-reroute needs --backend sumo"),
        (["--strategies", "sumo-reroute", "--backend", "graph"], "needs --backend sumo"),
        (["--seeds", "5..2"], "--seeds"),
        (["--occupancy", "0.5,1.5"], "--occupancy"),
        (["--occupancy", "most"], "--occupancy"),
        (["--workers", "0"], "--workers"),
    ],
)
def test_bad_sweep_settings_exit_2_with_one_line(small_scenario, tmp_path, capsys, extra, message):
    code = main(["sweep", str(small_scenario), *extra, "--out", str(tmp_path / "x.csv")])
    err = capsys.readouterr().err
    assert code == 2 and message in err and len(err.strip().splitlines()) == 1


def test_cli_refuses_to_overwrite_and_to_mix_scenarios(small_scenario, tmp_path, capsys):
    out = tmp_path / "x.csv"
    args = [
        "sweep",
        str(small_scenario),
        "--strategies",
        "prudent",
        "--seeds",
        "2",
        "--occupancy",
        "0.8",
        "--no-plot",
        "--out",
        str(out),
    ]
    assert main(args) == 0
    assert main(args) == 2 and "--resume" in capsys.readouterr().err
    small_scenario.write_text(small_scenario.read_text().replace("col_gap = 2.5", "col_gap = 2.6"))
    assert main([*args, "--resume"]) == 2
    assert "scenario hash" in capsys.readouterr().err


def test_missing_files_exit_2(tmp_path, capsys):
    assert main(["sweep", str(tmp_path / "none.toml"), "--out", str(tmp_path / "x.csv")]) == 2
    assert main(["plot", str(tmp_path / "none.csv")]) == 2
    assert "no such" in capsys.readouterr().err


@pytest.mark.parametrize(
    "content",
    [b"name,score\nalice,1\nbob,2", b"hello world", b"name,score\n", b"\xff\xfe,\n1,2"],
)
def test_resume_leaves_a_foreign_file_byte_for_byte(small_scenario, tmp_path, capsys, content):
    out = tmp_path / "p.csv"
    out.write_bytes(content)
    code = main(
        [
            "sweep",
            str(small_scenario),
            "--strategies",
            "prudent",
            "--seeds",
            "1",
            "--no-plot",
            "--resume",
            "--out",
            str(out),
        ]
    )
    assert code == 2 and "not a parksim sweep CSV" in capsys.readouterr().err
    assert out.read_bytes() == content


def test_resume_completes_a_file_cut_inside_its_header(small_scenario, tmp_path):
    from parksim.experiments.store import HEADER

    out = tmp_path / "cut.csv"
    out.write_text(HEADER[:20])
    plan = plan_sweep(small_scenario, strategies="prudent", seeds="2", occupancies=[0.8])
    report = run_sweep(plan, out, resume=True)
    assert report.ran == 2 and lines_of(out)[0] == HEADER.strip()


def test_a_sumo_sweep_without_sumo_fails_up_front(small_scenario, tmp_path, capsys, monkeypatch):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name == "libsumo" else real(name, *a)
    )
    out = tmp_path / "x.csv"
    code = main(["sweep", str(small_scenario), "--backend", "sumo", "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and "SUMO is not installed" in err and "libsumo" in err
    assert not out.exists()


def _seed_to_text(line: bytes) -> bytes:
    from parksim.record import COLUMNS

    fields = line.decode().rstrip("\n").split(",")
    fields[COLUMNS.index("seed")] = "two"
    return (",".join(fields) + "\n").encode()


BAD_CSVS = {
    # name: (lines -> bad lines, the line the message names)
    "repeated header": (lambda ls: ls[:2] + [ls[0]] + ls[2:], 3),
    "short row": (lambda ls: ls[:2] + [b"prudent,1,2\n"] + ls[2:], 3),
    "non-numeric seed": (lambda ls: ls[:1] + [_seed_to_text(ls[1])] + ls[2:], 2),
    "duplicate key": (lambda ls: ls + [ls[1]], 4),
    "blank line": (lambda ls: ls[:2] + [b"\n"] + ls[2:], 3),
    "not utf-8": (lambda ls: ls[:2] + [b"\xff" + ls[2]], 3),
}


@pytest.mark.parametrize("case", BAD_CSVS)
def test_bad_csvs_exit_2_naming_file_and_line(small_scenario, tmp_path, capsys, case):
    edit, line = BAD_CSVS[case]
    out = tmp_path / "bad.csv"
    args = ["sweep", str(small_scenario), "--strategies", "prudent", "--seeds", "2"]
    args += ["--occupancy", "0.8", "--no-plot", "--out", str(out)]
    assert main(args) == 0
    capsys.readouterr()
    bad = b"".join(edit(out.read_bytes().splitlines(keepends=True)))
    out.write_bytes(bad)
    for command in (["plot", str(out)], [*args, "--resume"]):
        assert main(command) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) <= 2 and f"{out}:{line}:" in err[-1], (command[0], err)
        assert out.read_bytes() == bad


def test_plot_of_an_empty_file_exits_2(tmp_path, capsys):
    out = tmp_path / "empty.csv"
    out.write_bytes(b"")
    assert main(["plot", str(out)]) == 2
    assert f"{out}:1: empty file" in capsys.readouterr().err


@pytest.mark.parametrize("where", ["under a file", "a directory", "unwritable"])
def test_bad_out_paths_exit_2_with_the_reason(small_scenario, tmp_path, capsys, where):
    (tmp_path / "file").write_text("x")
    out = {
        "under a file": tmp_path / "file" / "sweep.csv",
        "a directory": tmp_path,
        "unwritable": "/proc/parksim-sweep.csv",
    }[where]
    code = main(["sweep", str(small_scenario), "--seeds", "1", "--no-plot", "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err[-1].startswith(f"parksim: error: {out}: ")
    expected = "is a directory" if where == "a directory" else "cannot write the results there ("
    assert expected in err[-1]
    assert (tmp_path / "file").read_text() == "x"
