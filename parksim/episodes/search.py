"""What every searching vehicle keeps, whatever drives it: the search log and its rules.

The rules that end a search are the same for every agent on every backend: a cycle at the
entrance and at each node entered (``max_cycles`` of them at most), a lap complete without
parking starts the patience clock (``patience_s`` later the driver gives up, ``no_spot``), and
``search_limit_s`` of simulated search ends it as ``timeout``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from parksim.lot import ENTRANCE

SEARCH_LIMIT_S = 3600.0  # simulated search time before an episode ends as timeout


@dataclass(frozen=True)
class SearchLimits:
    """When a search ends without parking."""

    max_cycles: int
    patience_s: float
    search_limit_s: float = SEARCH_LIMIT_S


@dataclass
class SearchLog:
    """What one searching vehicle did; :mod:`parksim.episodes.recorder` turns it into a row."""

    vehicle: str
    strategy: str
    limits: SearchLimits
    outcome: str = "timeout"
    path: list[str] = field(default_factory=lambda: [ENTRANCE])
    parked_node: str | None = None
    parked_spot: str | None = None
    free_at_entry: int = 0
    arrival_s: float = math.nan  # when it reached the gate (simulated seconds)
    queued_s: float = 0.0  # how long it waited at the gate before it could enter
    role: str = "searcher"
    free_nodes_at_entry: frozenset[str] = frozenset()
    drive_m: float = 0.0
    search_time_s: float = 0.0
    walk_m: float = math.nan
    cycles: int = 0
    replans: int = 0
    laps: int = 1
    times: list[float] = field(default_factory=list)  # planner milliseconds per decision
    approximate: bool = False
    error: str = ""
    lap_done_at: float | None = None  # when the first lap was complete without parking
    # grams emitted from the gate to the stop, by SUMO's emission model (NaN where a backend
    # has none, e.g. the graph)
    co2_g: float = math.nan
    fuel_g: float = math.nan
    done: bool = False

    def entered(self, node: str) -> bool:
        """The vehicle entered ``node``: on the path; False if no decision is left for it."""
        self.path.append(node)
        if self.cycles >= self.limits.max_cycles:
            return False
        self.cycles += 1
        return True

    def lap_complete(self, now: float) -> None:
        """Every aisle driven without parking: a new lap, the patience clock from the first."""
        if self.lap_done_at is None:
            self.lap_done_at = now
        self.laps += 1

    def out_of_patience(self, now: float) -> bool:
        return self.lap_done_at is not None and now - self.lap_done_at > self.limits.patience_s

    def out_of_time(self, elapsed: float) -> bool:
        return elapsed > self.limits.search_limit_s

    def finish(self, outcome: str, search_time_s: float, drive_m: float) -> None:
        self.outcome, self.search_time_s, self.drive_m = outcome, search_time_s, drive_m
        self.done = True

    def fail(self, err: BaseException) -> None:
        """The search could not go on: an error record, with what it measured so far."""
        self.outcome, self.error = "error", f"{type(err).__name__}: {err}"
        self.done = True
