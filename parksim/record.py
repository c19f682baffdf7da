"""The per-episode result record and its CSV schema (SPEC section 7), shared by all backends."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

COLUMNS = (
    "scenario",
    "backend",
    "strategy",
    "solver",
    "seed",
    "occupancy",
    "n_spots",
    "free_at_entry",
    "outcome",
    "parked_node",
    "cost",
    "cost_running",
    "cost_terminal",
    "oracle_cost",
    "regret",
    "drive_m",
    "walk_m",
    "search_time_s",
    "cycles",
    "replans",
    "laps",
    "planner_ms_mean",
    "planner_ms_max",
    "approximate",
    "error",
    "path",
    "parksim_version",
    "sumo_version",
    "scenario_hash",
)

OUTCOMES = ("parked", "no_spot", "timeout", "error")


@dataclass
class EpisodeResult:
    """One episode. Costs: ``cost = w_r * cost_running + w_t * cost_terminal`` (NaN if unparked)."""

    scenario: str
    backend: str
    strategy: str
    seed: int
    n_spots: int
    free_at_entry: int
    outcome: str
    solver: str = ""
    occupancy: float = math.nan  # occupied fraction at entry
    parked_node: str = ""
    cost: float = math.nan
    cost_running: float = math.nan
    cost_terminal: float = math.nan
    oracle_cost: float = math.nan
    regret: float = math.nan
    # metres driven from the entrance node (the gate) to where the ego stops, on both backends:
    # the graph sums the path's edge lengths from ``entrance`` (so the entrance-to-corner edge
    # is in); SUMO reads the odometer from the end of its ``entrance`` edge (the gate junction).
    # cost_running stays the scenario's cost of the node path, on both backends.
    drive_m: float = 0.0
    walk_m: float = math.nan
    search_time_s: float = 0.0
    # decision points: the entrance and every node the ego entered and was asked to decide at,
    # whatever the strategy (sumo-reroute: the entrance and every node it entered; SUMO's
    # rerouter may re-decide there). A re-decision at the same node (a replan, a new lap begun
    # there) is not a new cycle; ``replans`` and ``laps`` count those. ``max_cycles`` bounds it.
    cycles: int = 0
    replans: int = 0
    # laps driven: 1, plus one for each new lap the ego began after driving every aisle without
    # parking (only in SUMO with moving traffic; a static lot ends at the first lap's end)
    laps: int = 1
    planner_ms_mean: float = 0.0
    planner_ms_max: float = 0.0
    approximate: bool = False
    error: str = ""
    path: list[str] = field(default_factory=list)
    parksim_version: str = ""
    sumo_version: str = ""
    scenario_hash: str = ""

    def row(self) -> dict:
        """The CSV row: the path as space-separated node ids."""
        data = asdict(self)
        data["path"] = " ".join(self.path)
        return {k: data[k] for k in COLUMNS}

    def to_json(self) -> dict:
        data = asdict(self)
        for k, v in data.items():
            if isinstance(v, float) and not math.isfinite(v):
                data[k] = None
        return data
