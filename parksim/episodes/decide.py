"""Asking a planner, timed: the planner's share of an episode's wall time is in every row."""

from __future__ import annotations

import time

import numpy as np

from parksim.knowledge import Knowledge
from parksim.planners import Decision, Planner


def timed_decide(
    planner: Planner, knowledge: Knowledge, rng: np.random.Generator, times: list[float]
) -> Decision:
    """The planner's decision; its wall time in milliseconds is appended to ``times``."""
    start = time.perf_counter()
    decision = planner.decide(knowledge, rng)
    times.append((time.perf_counter() - start) * 1000.0)
    return decision
