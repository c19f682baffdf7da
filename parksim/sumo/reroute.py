"""The ``sumo-reroute`` baseline's tuning: SUMO's parking-search parameters, set per run.

SUMO's ``parkingAreaReroute`` scores every alternative area by weighted, normalised terms and
sends the vehicle to the lowest score when its target is full (SUMO's ``MSTriggeredRerouter``).
The ``[reroute]`` keys (:class:`parksim.scenario.reroute.RerouteSettings`, whose defaults are
SUMO's) map one to one onto the vehicle parameters SUMO reads; only those that differ from the
defaults are set (``vehicle.setParameter`` on the searcher), so a scenario without the section
runs SUMO exactly as before. Visibility is an attribute of the rerouter's areas, not of the
vehicle: a run that asks for visible areas gets its own rerouter file (the committed one has
``visible="false"``).
"""

from __future__ import annotations

from typing import Any

from parksim.knobs import knobs_of
from parksim.scenario.reroute import RerouteSettings

# scenario key -> SUMO vehicle parameter
VEHICLE_PARAMS: dict[str, str] = {
    "memory_s": "parking.memory",
    "anywhere": "parking.anywhere",
    "frustration": "parking.frustration",
    "knowledge": "parking.knowledge",
    "probability_weight": "parking.probability.weight",
    "capacity_weight": "parking.capacity.weight",
    "absfreespace_weight": "parking.absfreespace.weight",
    "relfreespace_weight": "parking.relfreespace.weight",
    "distanceto_weight": "parking.distanceto.weight",
    "timeto_weight": "parking.timeto.weight",
    "distancefrom_weight": "parking.distancefrom.weight",
    "timefrom_weight": "parking.timefrom.weight",
}
SUMO_DEFAULTS = {key: spec.default for key, spec in knobs_of(RerouteSettings).items()}


def vehicle_params(settings: RerouteSettings | None) -> dict[str, str]:
    """The SUMO parameters a run sets on the searcher: those that differ from SUMO's defaults."""
    if settings is None:
        return {}
    params = {}
    for key, param in VEHICLE_PARAMS.items():
        value = getattr(settings, key)
        if value != SUMO_DEFAULTS[key]:
            params[param] = str(value) if isinstance(value, int) else repr(float(value))
    return params


def visible(settings: RerouteSettings | None) -> bool:
    return settings is not None and settings.visible


def apply(api: Any, vehicle: str, settings: RerouteSettings | None) -> None:
    """Set the tuned parameters on the running vehicle."""
    for param, value in vehicle_params(settings).items():
        api.vehicle.setParameter(vehicle, param, value)
