"""Fixtures for the OpenStreetMap import: the committed extracts, imported once per session."""

from __future__ import annotations

import tomllib
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import pytest
import sumolib

from parksim.cli import main

EXTRACTS = Path(__file__).resolve().parents[2] / "scenarios" / "osm"
LOTS = sorted(p.stem for p in EXTRACTS.glob("*.osm"))


@dataclass(frozen=True)
class Imported:
    name: str
    osm: Path
    out: Path
    scenario: dict
    areas: list[ET.Element]

    @property
    def net_file(self) -> Path:
        return self.out / self.scenario["network"]["net"]

    @property
    def add_file(self) -> Path:
        return self.out / self.scenario["network"]["additional"][0]

    def net(self):
        return sumolib.net.readNet(str(self.net_file))


def import_lot(osm: Path, out: Path, *extra: str) -> Imported:
    assert main(["import-osm", str(osm), "--out", str(out), *extra]) == 0
    scenario = tomllib.loads((out / f"{osm.stem}.toml").read_text())
    areas = list(ET.parse(out / f"{osm.stem}.add.xml").getroot().iter("parkingArea"))
    return Imported(osm.stem, osm, out, scenario, areas)


@pytest.fixture(scope="session", params=LOTS)
def imported(request, tmp_path_factory) -> Imported:
    """Each committed extract, imported into a fresh folder."""
    osm = EXTRACTS / f"{request.param}.osm"
    return import_lot(osm, tmp_path_factory.mktemp("osm") / "lot")
