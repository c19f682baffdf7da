"""A population of searching vehicles: declared with the scenario (``[searchers]``,
:mod:`parksim.scenario.searchers`), named here for the crowd package."""

from parksim.scenario.searchers import (
    BACKGROUND_HEURISTICS,
    MIX_TOLERANCE,
    SearcherSettings,
    mix_label,
    normal_mix,
)

__all__ = ["BACKGROUND_HEURISTICS", "MIX_TOLERANCE", "SearcherSettings", "mix_label", "normal_mix"]
