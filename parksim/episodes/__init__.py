"""Episodes: searching vehicles in one lot, on the graph backend or in SUMO.

``engine`` runs an episode and returns its records, ``backend`` is what it needs of a world
(and the registry of backends), ``graph`` is the graph backend (the SUMO one is
:mod:`parksim.sumo.backend`), ``search`` the log and rules every searching vehicle shares, and
``recorder`` turns a finished search into its row.
"""

from parksim.episodes.backend import BACKENDS, EpisodeError
from parksim.episodes.engine import run_episode, run_graph_episode, run_searchers

__all__ = ["BACKENDS", "EpisodeError", "run_episode", "run_graph_episode", "run_searchers"]
