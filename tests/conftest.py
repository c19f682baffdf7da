"""Shared fixtures: the paper's scenarios."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

from parksim.scenario import Scenario, load_scenario

# CI runs the property tests on a fixed sequence of examples, so a landing is reproducible;
# local runs explore new examples each time (and keep failures in .hypothesis/).
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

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
