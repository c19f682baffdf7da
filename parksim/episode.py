"""The episode entry points (kept for callers): see :mod:`parksim.episodes`."""

from parksim.episodes import (
    BACKENDS,
    EpisodeError,
    run_episode,
    run_graph_episode,
    run_searchers,
)
from parksim.episodes.decide import timed_decide
from parksim.episodes.recorder import oracle_cost

__all__ = [
    "BACKENDS",
    "EpisodeError",
    "oracle_cost",
    "run_episode",
    "run_graph_episode",
    "run_searchers",
    "timed_decide",
]
