"""Scenario files (TOML): every key declared once, next to the settings it configures.

- :mod:`~parksim.scenario.settings`: the scenario's own settings (occupancy, episode, traffic,
  sweep); the model's (layout, costs, planner) are declared in their modules.
- :mod:`~parksim.scenario.schema`: the file's sections built from those declarations, read and
  checked key by key with one validator.
- :mod:`~parksim.scenario.domain`: checks that need several keys or the built lot.
- :mod:`~parksim.scenario.loader`: reading a file into a :class:`Scenario`.
- :mod:`~parksim.scenario.seeds`: seed lists; :mod:`~parksim.scenario.keys`: ``parksim keys``.
- :mod:`~parksim.scenario.work`: an episode's work, estimated and bounded before it starts.

Each problem raises :class:`ScenarioError` with one message ``FILE: section.key: expected X,
got Y``.
"""

from __future__ import annotations

from parksim.scenario.domain import resolve_free_spots
from parksim.scenario.keys import keys_table
from parksim.scenario.loader import load_scenario, parse_scenario
from parksim.scenario.model import Scenario
from parksim.scenario.schema import SCHEMA, ScenarioError
from parksim.scenario.seeds import parse_seeds
from parksim.scenario.settings import EpisodeSettings, OccupancySpec, SweepSpec, TrafficSettings
from parksim.scenario.work import MAX_EPISODE_WORK, check_work, episode_work

__all__ = [
    "MAX_EPISODE_WORK",
    "SCHEMA",
    "EpisodeSettings",
    "OccupancySpec",
    "Scenario",
    "ScenarioError",
    "SweepSpec",
    "TrafficSettings",
    "check_work",
    "episode_work",
    "keys_table",
    "load_scenario",
    "parse_scenario",
    "parse_seeds",
    "resolve_free_spots",
]
