"""The ``sumo-reroute`` baseline's tuning: SUMO's parking-search parameters, set per run.

SUMO's ``parkingAreaReroute`` scores every alternative area by weighted, normalised terms and
sends the vehicle to the lowest score when its target is full (SUMO's ``MSTriggeredRerouter``).
The ``[reroute]`` keys of a scenario map one to one onto the vehicle parameters SUMO reads; only
those that differ from SUMO's own defaults are set (``vehicle.setParameter`` on the searcher),
so a scenario without the section runs SUMO exactly as before. Visibility is an attribute of the
rerouter's areas, not of the vehicle: a run that asks for visible areas gets its own rerouter
file (the committed one has ``visible="false"``).
"""

from __future__ import annotations

from typing import Any

# scenario key -> (SUMO vehicle parameter, SUMO's default)
VEHICLE_PARAMS: dict[str, tuple[str, float]] = {
    "memory_s": ("parking.memory", 600.0),
    "anywhere": ("parking.anywhere", -1.0),
    "frustration": ("parking.frustration", 100.0),
    "knowledge": ("parking.knowledge", 0.0),
    "probability_weight": ("parking.probability.weight", 0.0),
    "capacity_weight": ("parking.capacity.weight", 0.0),
    "absfreespace_weight": ("parking.absfreespace.weight", 0.0),
    "relfreespace_weight": ("parking.relfreespace.weight", 0.0),
    "distanceto_weight": ("parking.distanceto.weight", 1.0),
    "timeto_weight": ("parking.timeto.weight", 0.0),
    "distancefrom_weight": ("parking.distancefrom.weight", 0.0),
    "timefrom_weight": ("parking.timefrom.weight", 0.0),
}
VISIBLE_DEFAULT = False  # SUMO's default for parkingAreaReroute's ``visible``


def vehicle_params(settings: Any) -> dict[str, str]:
    """The SUMO parameters a run sets on the searcher: those that differ from SUMO's defaults."""
    if settings is None:
        return {}
    params = {}
    for key, (param, default) in VEHICLE_PARAMS.items():
        value = float(getattr(settings, key))
        if value != default:
            params[param] = str(int(value)) if param == "parking.anywhere" else f"{value:g}"
    return params


def visible(settings: Any) -> bool:
    return bool(getattr(settings, "visible", VISIBLE_DEFAULT)) if settings is not None else False


def apply(api: Any, vehicle: str, settings: Any) -> None:
    """Set the tuned parameters on the running vehicle."""
    for param, value in vehicle_params(settings).items():
        api.vehicle.setParameter(vehicle, param, value)
