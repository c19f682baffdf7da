"""Fixtures for the SUMO backend tests: real SUMO through libsumo, no mocks."""

from __future__ import annotations

from pathlib import Path

import pytest

from parksim.scenario import Scenario, load_scenario, parse_scenario

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"


@pytest.fixture(scope="session")
def scenario():
    """Load a scenario of ``scenarios/`` by name."""

    def load(name: str) -> Scenario:
        return load_scenario(SCENARIOS / f"{name}.toml")

    return load


@pytest.fixture(scope="session")
def inline():
    """Build a scenario in the test (its net is generated on demand into a cache)."""

    def build(layout: dict, occupancy: dict, **sections) -> Scenario:
        data = {"name": "inline", "layout": layout, "occupancy": occupancy, **sections}
        return parse_scenario(data, "<test>")

    return build
