"""Episode functions that misbehave on purpose, for the fault tests (imported by workers)."""

from __future__ import annotations

import os

from parksim.episode import run_episode

CRASH_STRATEGY, CRASH_SEED = "meek", 2


def exit_on_one_episode(scenario, strategy, seed, backend="graph", solver=None, **options):
    """Kill the worker process (as a SUMO crash would) in one episode, run the others."""
    if strategy == CRASH_STRATEGY and seed == CRASH_SEED:
        os._exit(3)
    return run_episode(scenario, strategy, seed, backend, solver, **options)


def raise_on_one_episode(scenario, strategy, seed, backend="graph", solver=None, **options):
    if strategy == CRASH_STRATEGY and seed == CRASH_SEED:
        raise RuntimeError("simulated failure\nsecond line")
    return run_episode(scenario, strategy, seed, backend, solver, **options)


def slow_episode(scenario, strategy, seed, backend="graph", solver=None, **options):
    """A real episode that takes at least 20 ms: leaves time to kill a worker mid-sweep."""
    import time

    time.sleep(0.02)
    return run_episode(scenario, strategy, seed, backend, solver, **options)
