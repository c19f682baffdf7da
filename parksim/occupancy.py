"""The true occupancy of an episode: fixed by the scenario, or drawn from the episode's seed.

Every strategy run with the same scenario and seed sees the same occupancy (paired comparison):
the draw uses its own stream of the seed, untouched by what the planners draw.
"""

from __future__ import annotations

import numpy as np

from parksim.lot import Lot
from parksim.scenario import OccupancySpec, ScenarioError, resolve_free_spots

OCCUPANCY_STREAM = 1
PLANNER_STREAM = 2
TRAFFIC_STREAM = 3


def stream(seed: int, which: int) -> np.random.Generator:
    """An independent generator for one purpose of one episode."""
    return np.random.default_rng([int(seed), which])


def free_spot_count(lot: Lot, spec: OccupancySpec) -> int:
    if spec.mode == "fixed":
        return len(spec.free)
    if spec.free_count is not None:
        count = spec.free_count
    else:
        count = int(round((spec.free_fraction or 0.0) * lot.n_spots))
    if count > lot.n_spots:
        raise ScenarioError(
            f"occupancy: {count} free spots asked for, but the lot holds {lot.n_spots}"
        )
    return count


def draw_free_spots(lot: Lot, spec: OccupancySpec, seed: int) -> frozenset[str]:
    """Spot ids that are free at the start of the episode."""
    if spec.mode == "fixed":
        return resolve_free_spots(lot, spec.free)
    count = free_spot_count(lot, spec)
    ids = [s.id for s in lot.spots]
    picked = stream(seed, OCCUPANCY_STREAM).choice(len(ids), size=count, replace=False)
    return frozenset(ids[i] for i in sorted(picked))


def free_per_node(lot: Lot, free_spots: frozenset[str]) -> dict[str, int]:
    spot_node = {s.id: s.node for s in lot.spots}
    out: dict[str, int] = {}
    for spot in free_spots:
        out[spot_node[spot]] = out.get(spot_node[spot], 0) + 1
    return out
