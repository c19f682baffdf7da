"""The episode engine: a scenario, its searching vehicles and a seed in, one record each out.

The engine checks each strategy against the backend's, builds the searchers (ids, strategies,
planner streams), lets the backend run them in its world and hands every search log to the
recorder. A single-ego episode is the case of one searcher.
"""

from __future__ import annotations

from collections.abc import Sequence

from parksim.episodes.backend import backend as backend_named
from parksim.episodes.backend import searchers
from parksim.episodes.recorder import EpisodeFacts, record
from parksim.planners import strategy as strategy_spec
from parksim.record import EpisodeResult
from parksim.scenario import Scenario


def run_searchers(
    scenario: Scenario,
    strategies: Sequence[str],
    seed: int = 0,
    backend: str = "graph",
    solver: str | None = None,
    **options,
) -> list[EpisodeResult]:
    """One episode with a searching vehicle per strategy (in that order); a record each."""
    impl = backend_named(backend)
    for name in strategies:
        strategy_spec(name, backend)
    ran = impl.run(scenario, searchers(strategies), seed, solver, **options)
    return [
        record(EpisodeFacts(ran.scenario, backend, seed, ran.solver, log, ran.sumo_version))
        for log in ran.logs
    ]


def run_episode(
    scenario: Scenario,
    strategy: str | None = None,
    seed: int = 0,
    backend: str = "graph",
    solver: str | None = None,
    **options,
) -> EpisodeResult:
    """Run one episode of one searching vehicle on the chosen backend."""
    return run_searchers(
        scenario, [strategy or scenario.strategy], seed, backend, solver, **options
    )[0]


def run_graph_episode(
    scenario: Scenario, strategy: str, seed: int, solver: str | None = None, on_decision=None
) -> EpisodeResult:
    """One episode on the planner's graph; ``on_decision(knowledge, decision)`` sees each."""
    return run_episode(scenario, strategy, seed, "graph", solver, on_decision=on_decision)
