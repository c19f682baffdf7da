"""Shared fixtures: the paper's scenarios."""

from __future__ import annotations

from pathlib import Path

import pytest

from parksim.scenario import Scenario, load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"


@pytest.fixture(scope="session")
def paper_iva() -> Scenario:
    return load_scenario(SCENARIOS / "paper_iva.toml")


@pytest.fixture(scope="session")
def paper_ivb() -> Scenario:
    return load_scenario(SCENARIOS / "paper_ivb.toml")


@pytest.fixture(scope="session")
def paper_ivc() -> Scenario:
    return load_scenario(SCENARIOS / "paper_ivc.toml")
