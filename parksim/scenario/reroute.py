"""``[reroute]``: SUMO's parking-search parameters for the ``sumo-reroute`` baseline.

Each key is one of SUMO's own (``parking.<name>`` vehicle parameters, and the ``visible``
attribute of ``parkingAreaReroute``) and defaults to SUMO's default, so a scenario without the
section runs SUMO's search as SUMO ships it (:mod:`parksim.sumo.reroute` sets them in SUMO).
When a vehicle's target area is full, SUMO scores every other area by the weighted, normalised
terms below and sends it to the lowest score.
"""

from __future__ import annotations

from dataclasses import dataclass

from parksim.knobs import knob

MAX_WEIGHT = 1e6  # SUMO normalises every term to [0, 1]: a larger weight only overflows
MAX_REROUTES = 1_000_000


def _weight(term: str, what: str, sumo_default: float = 0.0) -> float:
    return knob(
        "float",
        sumo_default,
        f"sumo-reroute: parking.{term}.weight, weight of {what} (SUMO: {sumo_default:g}).",
        minimum=0,
        maximum=MAX_WEIGHT,
    )


@dataclass(frozen=True)
class RerouteSettings:
    """How SUMO's own search picks the next area once the target is full; SUMO's defaults."""

    memory_s: float = knob(
        "float",
        600.0,
        "sumo-reroute: parking.memory, seconds a full area is not tried again (SUMO: 600).",
        minimum=0,
        maximum=1e8,
    )
    anywhere: int = knob(
        "int",
        -1,
        "sumo-reroute: parking.anywhere, after this many reroutes take any free area on the"
        " way; -1: never (SUMO: -1).",
        minimum=-1,
        maximum=MAX_REROUTES,
    )
    frustration: float = knob(
        "float",
        100.0,
        "sumo-reroute: parking.frustration, reroutes after which unseen areas are guessed"
        " full, their guessed occupancy rising with each reroute (SUMO: 100).",
        minimum=0.001,
        maximum=MAX_REROUTES,
    )
    knowledge: float = knob(
        "float",
        0.0,
        "sumo-reroute: parking.knowledge, chance of knowing an unseen area's occupancy (SUMO: 0).",
        minimum=0,
        maximum=1,
    )
    visible: bool = knob(
        "bool",
        False,
        "sumo-reroute: every area's occupancy is shown everywhere (a sign); false: known only"
        " on its own edge (SUMO's parkingAreaReroute visible, default false).",
    )
    probability_weight: float = _weight("probability", "the areas' probability attribute")
    capacity_weight: float = _weight("capacity", "a large capacity")
    absfreespace_weight: float = _weight("absfreespace", "many free spaces")
    relfreespace_weight: float = _weight("relfreespace", "a high share of free spaces")
    distanceto_weight: float = _weight("distanceto", "the road distance to the area", 1.0)
    timeto_weight: float = _weight("timeto", "the travel time to the area")
    distancefrom_weight: float = _weight(
        "distancefrom", "the distance from the area to the route's end"
    )
    timefrom_weight: float = _weight("timefrom", "the time from the area to the route's end")
