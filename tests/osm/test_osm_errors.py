"""``parksim import-osm`` on input it cannot use: one line, exit 2, nothing written or lost."""

from __future__ import annotations

import os
import re

import pytest

from parksim.cli import main
from tests.osm.conftest import EXTRACTS

pytestmark = pytest.mark.sumo

LOT = EXTRACTS / "helsinki_27558514.osm"


def _refused(capsys, *argv: str) -> str:
    assert main(["import-osm", *argv]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("parksim: error: "), err
    return err


def _edited(tmp_path, edit) -> str:
    target = tmp_path / "lot.osm"
    target.write_text(edit(LOT.read_text()))
    return str(target)


def _without_public_roads(text: str) -> str:
    """Keep only the aisles among the ways with a highway tag."""

    def keep(way: re.Match) -> str:
        block = way.group(0)
        if 'k="highway"' in block and 'v="parking_aisle"' not in block:
            return ""
        return block

    return re.sub(r"<way .*?</way>", keep, text, flags=re.S)


BAD_EXTRACTS = {
    "not XML": (lambda t: "hello, not xml", "not OSM XML"),
    "XML but not OSM": (lambda t: "<routes/>", "root element <routes>"),
    "no parking lot": (lambda t: t.replace('k="amenity" v="parking"', 'k="amenity" v="cafe"'),
                       "no amenity=parking"),
    "no parking aisle": (lambda t: t.replace('v="parking_aisle"', 'v="driveway"'),
                         "no parking aisle"),
    "no public road": (_without_public_roads, "no road connection"),
}  # fmt: skip


@pytest.mark.parametrize("case", BAD_EXTRACTS, ids=list(BAD_EXTRACTS))
def test_an_unusable_extract_is_refused_and_writes_nothing(case, tmp_path, capsys):
    edit, words = BAD_EXTRACTS[case]
    osm = _edited(tmp_path, edit)
    err = _refused(capsys, osm, "--out", str(tmp_path / "out"))
    assert words in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lot.osm"]


def test_files_already_in_dir_are_kept_unless_overwrite_is_given(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    mine = out / f"{LOT.stem}.toml"
    mine.write_text("mine")
    err = _refused(capsys, str(LOT), "--out", str(out))
    assert "--overwrite" in err and mine.read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    assert sorted(p.name for p in out.iterdir()) == [mine.name]
    assert main(["import-osm", str(LOT), "--out", str(out), "--overwrite"]) == 0
    assert mine.read_text().startswith("# Imported from OpenStreetMap")
    assert len(list(out.iterdir())) == 3


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["{missing}", "--out", "{tmp}/out"], "no such file"),
        (["{lot}", "--out", "{tmp}/a_file"], "not a folder"),
        (["{lot}", "--out", "{tmp}/no/such/parent/out"], "no such folder"),
        (["{lot}", "--out", "{tmp}/out", "--door", "1;2"], "--door: expected X,Y"),
        (["{lot}", "--out", "{tmp}/out", "--door", "1e6,0"], "outside the network"),
        (["{lot}", "--out", "{tmp}/out", "--stall-width", "0"], "metres from 0.5 to 50"),
        (["{lot}", "--out", "{tmp}/out", "--stall-depth", "nan"], "metres from 0.5 to 50"),
        (["{lot}", "--out", "{tmp}/out", "--stall-width", "1e-9"], "metres from 0.5 to 50"),
        (["{lot}", "--out", "{tmp}/out", "--stall-depth", "1e9"], "metres from 0.5 to 50"),
    ],
    ids=[
        "missing file",
        "out is a file",
        "no parent",
        "bad door",
        "far door",
        "zero width",
        "nan depth",
        "stalls without number",
        "a stall deeper than any lot",
    ],
)
def test_bad_arguments_are_refused_in_one_line(argv, words, tmp_path, capsys):
    (tmp_path / "a_file").write_text("keep")
    values = {"missing": str(tmp_path / "none.osm"), "lot": str(LOT), "tmp": str(tmp_path)}
    err = _refused(capsys, *(a.format(**values) for a in argv))
    assert words in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]
    assert (tmp_path / "a_file").read_text() == "keep"


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes anywhere")
def test_an_unwritable_parent_is_refused(tmp_path, capsys):
    parent = tmp_path / "locked"
    parent.mkdir(mode=0o500)
    err = _refused(capsys, str(LOT), "--out", str(parent / "out"))
    assert "cannot write" in err
