"""The per-searcher result record and its CSV schema (SPEC section 7), shared by all backends.

Every column is declared once, here, with how it is measured: ``measure`` reads the facts of
one finished search (:class:`parksim.episodes.recorder.EpisodeFacts`: the scenario, the
search log, the derived costs). The CSV columns are the declarations, in order, so a new metric
column is one more :func:`column` line.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, fields
from typing import Any

from parksim.version import __version__

OUTCOMES = ("parked", "no_spot", "timeout", "error")

Measure = Callable[[Any], Any]


def column(default: Any, measure: Measure, doc: str = "") -> Any:
    """A record field: its default (a list factory for ``list``), its measure, what it means."""
    meta = {"measure": measure, "doc": doc}
    if default is list:
        return field(default_factory=list, metadata=meta)
    return field(default=default, metadata=meta)


@dataclass
class EpisodeResult:
    """One search. Costs: ``cost = w_r * cost_running + w_t * cost_terminal`` (NaN if unparked)."""

    scenario: str = column("", lambda f: f.scenario.name)
    backend: str = column("", lambda f: f.backend)
    strategy: str = column("", lambda f: f.strategy)
    solver: str = column("", lambda f: f.solver, "the solver, for strategies that take one")
    seed: int = column(0, lambda f: f.seed)
    mix: str = column("", lambda f: f.mix, "the strategy mix of a population ('' for one ego)")
    vehicle: str = column("", lambda f: f.log.vehicle, "the searching vehicle's id")
    role: str = column(
        "searcher", lambda f: f.log.role, "searcher, or background (another driver searching)"
    )
    arrival_s: float = column(
        0.0, lambda f: f.log.arrival_s, "when it reached the gate, from the population's start"
    )
    occupancy: float = column(math.nan, lambda f: f.occupancy, "occupied fraction at entry")
    information: str = column(
        "exact", lambda f: f.scenario.information.level, "what the searcher is told (a level)"
    )
    n_spots: int = column(0, lambda f: f.lot.n_spots)
    free_at_entry: int = column(0, lambda f: f.log.free_at_entry)
    outcome: str = column("", lambda f: f.log.outcome, " / ".join(OUTCOMES))
    queued_s: float = column(
        0.0, lambda f: f.log.queued_s, "seconds waited at the gate before entering the lot"
    )
    parked_node: str = column("", lambda f: f.parked or "")
    parked_spot: str = column(
        "", lambda f: (f.log.parked_spot or "") if f.parked else "", "the spot it took"
    )
    cost: float = column(math.nan, lambda f: f.cost)
    cost_running: float = column(math.nan, lambda f: f.cost_running)
    cost_terminal: float = column(math.nan, lambda f: f.cost_terminal)
    oracle_cost: float = column(math.nan, lambda f: f.oracle_cost)
    regret: float = column(math.nan, lambda f: f.regret)
    # metres driven from the entrance node (the gate) to where the ego stops, on both backends:
    # the graph sums the path's edge lengths from the entrance (so the entrance-to-corner edge
    # is in); SUMO reads the odometer from the end of its entrance edge (the gate junction).
    # cost_running stays the scenario's cost of the node path, on both backends.
    drive_m: float = column(0.0, lambda f: f.log.drive_m)
    walk_m: float = column(math.nan, lambda f: f.log.walk_m if f.parked else math.nan)
    search_time_s: float = column(0.0, lambda f: f.log.search_time_s)
    # decision points: the entrance and every node the ego entered and was asked to decide at,
    # whatever the strategy (sumo-reroute: the entrance and every node it entered; SUMO's
    # rerouter may re-decide there). A re-decision at the same node (a replan, a new lap begun
    # there) is not a new cycle; ``replans`` and ``laps`` count those. ``max_cycles`` bounds it.
    cycles: int = column(0, lambda f: f.log.cycles)
    replans: int = column(0, lambda f: f.log.replans)
    # laps driven: 1, plus one for each new lap the ego began after driving every aisle without
    # parking (only in SUMO with moving traffic; a static lot ends at the first lap's end)
    laps: int = column(1, lambda f: f.log.laps)
    # the ego's CO2 and fuel from the gate to the stop, by SUMO's emission model (its vehicle
    # type's emission class, HBEFA4 by default); empty on the graph backend
    co2_g: float = column(math.nan, lambda f: f.log.co2_g, "grams of CO2, gate to stop (SUMO)")
    fuel_g: float = column(math.nan, lambda f: f.log.fuel_g, "grams of fuel, gate to stop (SUMO)")
    planner_ms_mean: float = column(0.0, lambda f: f.planner_ms_mean)
    planner_ms_max: float = column(0.0, lambda f: f.planner_ms_max)
    approximate: bool = column(False, lambda f: f.log.approximate)
    error: str = column("", lambda f: f.log.error)
    path: list[str] = column(list, lambda f: list(f.log.path), "space-separated node ids")
    parksim_version: str = column("", lambda f: __version__)
    sumo_version: str = column("", lambda f: f.sumo_version)
    scenario_hash: str = column("", lambda f: f.scenario.digest[:16])

    def row(self) -> dict:
        """The CSV row: the path as space-separated node ids."""
        data = asdict(self)
        data["path"] = " ".join(self.path)
        return data

    def to_json(self) -> dict:
        data = asdict(self)
        for k, v in data.items():
            if isinstance(v, float) and not math.isfinite(v):
                data[k] = None
        return data


COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(EpisodeResult))
MEASURES: tuple[tuple[str, Measure], ...] = tuple(
    (f.name, f.metadata["measure"]) for f in fields(EpisodeResult)
)
