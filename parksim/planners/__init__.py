"""Strategies by name. Every planner answers ``decide(knowledge, rng) -> Decision``.

Build one with :func:`make_planner`; the oracle alone is given the truth (the free nodes).
"""

from __future__ import annotations

from collections.abc import Callable, Collection

from parksim.planners.base import Decision, PlanContext, Planner, PlannerSettings
from parksim.planners.game import SOLVERS, ExpectedPlanner, GuardedPlanner, SecurePlanner
from parksim.planners.heuristics import (
    MeekPlanner,
    OptimisticPlanner,
    PickARowPlanner,
    PrudentPlanner,
    RandomPlanner,
)
from parksim.planners.oracle import OraclePlanner

_BUILDERS: dict[str, Callable[[PlanContext], Planner]] = {
    "guarded": GuardedPlanner,
    "secure": SecurePlanner,
    "expected": ExpectedPlanner,
    "prudent": PrudentPlanner,
    "meek": MeekPlanner,
    "optimistic": OptimisticPlanner,
    "pick-a-row": PickARowPlanner,
    "random": RandomPlanner,
}
# Strategies run by the planner interface; "sumo-reroute" exists on the SUMO backend only.
STRATEGIES: tuple[str, ...] = (*_BUILDERS, "oracle")
SUMO_ONLY_STRATEGIES: tuple[str, ...] = ("sumo-reroute",)
# The strategies that take a game solver (and whose rows name it); "expected" takes none.
SOLVER_STRATEGIES: tuple[str, ...] = ("guarded", "secure")


class UnknownStrategy(ValueError):
    pass


def check_strategy(name: str, allow_sumo: bool = False) -> None:
    known = STRATEGIES + (SUMO_ONLY_STRATEGIES if allow_sumo else ())
    if name not in known:
        raise UnknownStrategy(f"strategy: expected one of {', '.join(known)}, got {name!r}")


def check_solver(name: str) -> None:
    if name not in SOLVERS:
        raise UnknownStrategy(f"solver: expected one of {', '.join(SOLVERS)}, got {name!r}")


def make_planner(name: str, ctx: PlanContext, free_nodes: Collection[str] | None = None) -> Planner:
    check_strategy(name)
    check_solver(ctx.settings.solver)
    if name == "oracle":
        return OraclePlanner(ctx, frozenset(free_nodes or ()))
    return _BUILDERS[name](ctx)


__all__ = [
    "Decision",
    "PlanContext",
    "Planner",
    "PlannerSettings",
    "STRATEGIES",
    "SOLVERS",
    "make_planner",
    "check_strategy",
    "check_solver",
    "UnknownStrategy",
]
