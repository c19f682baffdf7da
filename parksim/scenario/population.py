"""Reading ``[searchers]`` and the mixes ``[sweep]`` runs it with: one line per problem."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from parksim.errors import InputError
from parksim.scenario.schema import ScenarioError, read_section
from parksim.scenario.searchers import Mix, SearcherSettings, normal_mix, parse_mix, penetration


def read_searchers(
    source: str, data: Mapping[str, Any], sweep: Mapping[str, Any]
) -> SearcherSettings | None:
    """The population the file declares (None without ``[searchers]``), its mix checked; the
    ``[sweep]`` mixes checked too, and refused without a population to run them with."""
    if "searchers" not in data:
        for key in ("mixes", "penetration"):
            if sweep[key]:
                raise ScenarioError(
                    f"{source}: sweep.{key}: expected a [searchers] section to run the mixes"
                    " with, got none"
                )
        return None
    raw = read_section(source, data, "searchers")
    try:
        mix = normal_mix(raw["mix"], "searchers.mix")
        sweep_mixes(sweep)
    except InputError as err:
        raise ScenarioError(f"{source}: {err}") from None
    return SearcherSettings(**{**raw, "mix": mix})


def sweep_mixes(sweep: Mapping[str, Any]) -> list[Mix]:
    """The mixes of ``sweep.mixes`` or ``sweep.penetration`` (empty when neither is given)."""
    if sweep["mixes"] and sweep["penetration"]:
        raise InputError("sweep.mixes and sweep.penetration: give one of them, not both")
    if sweep["penetration"]:
        return penetration(sweep["penetration"], sweep["rest"], "sweep.penetration")
    return [parse_mix(text, "sweep.mixes") for text in sweep["mixes"]]
