"""One recorder for every backend: the facts of a finished search, measured once per column.

The columns and how each is measured are declared in :mod:`parksim.record`; this module gathers
what they read (the scenario, the backend, the search log) and derives the shared quantities
once: the parked node, the costs, the oracle's cost at entry, the regret, the planner times.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from parksim.episodes.search import SearchLog
from parksim.knowledge import Knowledge
from parksim.lot import Lot
from parksim.planners import row_solver
from parksim.planners.oracle import OraclePlanner
from parksim.record import MEASURES, EpisodeResult
from parksim.scenario import Scenario


def oracle_cost(scenario: Scenario, free_nodes: set[str] | frozenset[str], counter: int) -> float:
    """The full-information cost from the entrance (the lower bound with static occupancy)."""
    oracle = OraclePlanner(scenario.context(), frozenset(free_nodes))
    cost, target, _ = oracle.plan(Knowledge.at_entrance(counter))
    return cost if target is not None else math.nan


@dataclass
class EpisodeFacts:
    """What the record's columns read about one searching vehicle's finished search."""

    scenario: Scenario
    backend: str
    seed: int
    settings_solver: str  # the solver in effect
    log: SearchLog
    sumo_version: str = ""

    @property
    def strategy(self) -> str:
        return self.log.strategy

    @cached_property
    def lot(self) -> Lot:
        return self.scenario.lot()

    @property
    def solver(self) -> str:
        return row_solver(self.strategy, self.settings_solver)

    @property
    def occupancy(self) -> float:
        n = self.lot.n_spots
        return 1.0 - self.log.free_at_entry / n if n else math.nan

    @cached_property
    def parked(self) -> str | None:
        return self.log.parked_node if self.log.outcome == "parked" else None

    @cached_property
    def cost_running(self) -> float:
        if self.parked is None:
            return math.nan
        return self.scenario.context().costs.running(self.log.path)

    @property
    def cost_terminal(self) -> float:
        if self.parked is None:
            return math.nan
        return self.scenario.context().costs.terminal[self.parked]

    @cached_property
    def cost(self) -> float:
        if self.parked is None:
            return math.nan
        return self.scenario.context().costs.total(self.cost_running, self.parked)

    @cached_property
    def oracle_cost(self) -> float:
        free = self.log.free_nodes_at_entry
        return oracle_cost(self.scenario, free, self.log.free_at_entry) if free else math.nan

    @property
    def regret(self) -> float:
        if self.parked is None or math.isnan(self.oracle_cost):
            return math.nan
        return self.cost - self.oracle_cost

    @property
    def planner_ms_mean(self) -> float:
        return float(np.mean(self.log.times)) if self.log.times else 0.0

    @property
    def planner_ms_max(self) -> float:
        return float(np.max(self.log.times)) if self.log.times else 0.0


def record(facts: EpisodeFacts) -> EpisodeResult:
    """The row of one search: every declared column, measured once."""
    return EpisodeResult(**{name: measure(facts) for name, measure in MEASURES})
