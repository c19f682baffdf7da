"""Shared fixtures: a small lot whose sweeps take a second or two."""

from __future__ import annotations

from pathlib import Path

import pytest
from sweep_support import SMALL_SCENARIO


@pytest.fixture
def small_scenario(tmp_path: Path) -> Path:
    path = tmp_path / "small.toml"
    path.write_text(SMALL_SCENARIO, encoding="utf-8")
    return path
