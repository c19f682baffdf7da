"""One recorder for every backend: the facts of a finished search, measured once per column.

The columns and how each is measured are declared in :mod:`parksim.record`; this module gathers
what they read (the scenario, the backend, the search log) and derives the shared quantities
once: the parked node, the costs, the oracle's cost at entry, the regret, the planner times.
"""

from __future__ import annotations

import math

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


class EpisodeFacts:
    """What the record's columns read about one searching vehicle's finished search; the
    shared quantities are derived once, here."""

    def __init__(
        self,
        scenario: Scenario,
        backend: str,
        seed: int,
        settings_solver: str,  # the solver in effect
        log: SearchLog,
        sumo_version: str = "",
        mix: str = "",
    ) -> None:
        self.scenario, self.backend, self.seed, self.log = scenario, backend, seed, log
        self.mix = mix
        self.sumo_version = sumo_version
        self.strategy = log.strategy
        self.solver = row_solver(log.strategy, settings_solver)
        ctx = scenario.context()
        self.lot: Lot = ctx.lot
        n = self.lot.n_spots
        self.occupancy = 1.0 - log.free_at_entry / n if n else math.nan
        free = log.free_nodes_at_entry
        self.oracle_cost = oracle_cost(scenario, free, log.free_at_entry) if free else math.nan
        self.parked = log.parked_node if log.outcome == "parked" else None
        self.cost_running = self.cost_terminal = self.cost = self.regret = math.nan
        if self.parked is not None:
            costs = ctx.costs
            self.cost_running = costs.running(log.path)
            self.cost_terminal = costs.terminal[self.parked]
            self.cost = costs.total(self.cost_running, self.parked)
            if not math.isnan(self.oracle_cost):
                self.regret = self.cost - self.oracle_cost
        times = log.times
        self.planner_ms_mean = float(np.mean(times)) if times else 0.0
        self.planner_ms_max = float(np.max(times)) if times else 0.0


def record(facts: EpisodeFacts) -> EpisodeResult:
    """The row of one search: every declared column, measured once."""
    return EpisodeResult(**{name: measure(facts) for name, measure in MEASURES})
