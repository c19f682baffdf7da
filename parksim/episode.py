"""Episodes: one ego vehicle searching one lot, on the graph backend or in SUMO.

Both backends take (scenario, strategy, seed) and return an :class:`EpisodeResult` with the same
fields. The graph backend drives the planner's own graph with a static occupancy, cycle by cycle:
sense the node, read the counter, decide, then park or move one edge.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np

from parksim import __version__
from parksim.knowledge import Knowledge
from parksim.lot import ENTRANCE
from parksim.occupancy import PLANNER_STREAM, draw_free_spots, free_per_node, stream
from parksim.planners import Decision, Planner, make_planner, row_solver
from parksim.planners import strategy as strategy_spec
from parksim.planners.oracle import OraclePlanner
from parksim.record import EpisodeResult
from parksim.scenario import Scenario

BACKENDS = ("graph", "sumo")


class EpisodeError(RuntimeError):
    """An episode could not run to an outcome (the message says why)."""


def run_episode(
    scenario: Scenario,
    strategy: str | None = None,
    seed: int = 0,
    backend: str = "graph",
    solver: str | None = None,
    **options,
) -> EpisodeResult:
    """Run one episode on the chosen backend."""
    strategy = strategy or scenario.strategy
    if backend == "graph":
        strategy_spec(strategy, "graph")
        return run_graph_episode(scenario, strategy, seed, solver, options.get("on_decision"))
    if backend == "sumo":
        from parksim.sumo.episode import run_sumo_episode

        strategy_spec(strategy, "sumo")
        return run_sumo_episode(scenario, strategy, seed, solver, **options)
    raise ValueError(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")


def timed_decide(
    planner: Planner, knowledge: Knowledge, rng: np.random.Generator, times: list[float]
):
    start = time.perf_counter()
    decision = planner.decide(knowledge, rng)
    times.append((time.perf_counter() - start) * 1000.0)
    return decision


def oracle_cost(scenario: Scenario, free_nodes: set[str] | frozenset[str], counter: int) -> float:
    """The full-information cost from the entrance (the lower bound with static occupancy)."""
    oracle = OraclePlanner(scenario.context(), frozenset(free_nodes))
    cost, target, _ = oracle.plan(Knowledge.at_entrance(counter))
    return cost if target is not None else math.nan


def base_record(scenario: Scenario, strategy: str, seed: int, backend: str, solver: str) -> dict:
    lot = scenario.lot()
    return dict(
        scenario=scenario.name,
        backend=backend,
        strategy=strategy,
        solver=row_solver(strategy, solver),
        seed=seed,
        n_spots=lot.n_spots,
        parksim_version=__version__,
        scenario_hash=scenario.digest[:16],
    )


def finish_record(
    scenario: Scenario,
    fields: dict,
    path: list[str],
    parked: str | None,
    times: list[float],
) -> EpisodeResult:
    """Fill the cost and distance fields from the driven path."""
    ctx = scenario.context()
    lot, costs = ctx.lot, ctx.costs
    fields["path"] = path
    fields["drive_m"] = sum(lot.edge_length(a, b) for a, b in zip(path, path[1:], strict=False))
    fields["planner_ms_mean"] = float(np.mean(times)) if times else 0.0
    fields["planner_ms_max"] = float(np.max(times)) if times else 0.0
    if parked is not None:
        running = costs.running(path)
        fields.update(
            parked_node=parked,
            cost_running=running,
            cost_terminal=costs.terminal[parked],
            cost=costs.total(running, parked),
            walk_m=lot.distance_to(parked, costs.target_point),
        )
        if not math.isnan(fields.get("oracle_cost", math.nan)):
            fields["regret"] = fields["cost"] - fields["oracle_cost"]
    return EpisodeResult(**fields)


def run_graph_episode(
    scenario: Scenario,
    strategy: str,
    seed: int,
    solver: str | None = None,
    on_decision: Callable[[Knowledge, Decision], None] | None = None,
) -> EpisodeResult:
    """One episode on the planner's graph with the scenario's (static) occupancy.

    ``on_decision(knowledge, decision)`` is called after every decision (``parksim run --trace``).
    """
    ctx = scenario.context(solver)
    lot = ctx.lot
    free_spots = draw_free_spots(lot, scenario.occupancy, seed)
    free_at = free_per_node(lot, free_spots)
    counter = len(free_spots)
    planner = make_planner(strategy, ctx, free_nodes=set(free_at))
    rng = stream(seed, PLANNER_STREAM)
    fields = base_record(scenario, strategy, seed, "graph", ctx.settings.solver)
    fields.update(
        free_at_entry=counter,
        occupancy=1.0 - counter / lot.n_spots if lot.n_spots else math.nan,
        oracle_cost=oracle_cost(scenario, set(free_at), counter),
        laps=1,  # a static lot: nothing to find on a second lap
    )
    speed = scenario.episode.speed_mps
    knowledge = Knowledge.at_entrance(counter)
    path = [ENTRANCE]
    times: list[float] = []
    approximate = False
    if counter == 0:  # nothing will change on a static lot: wait out the patience, give up
        fields.update(outcome="no_spot", search_time_s=scenario.episode.patience_s)
        return finish_record(scenario, fields, path, None, times)
    driven = 0.0  # metres from the entrance, for the time stamps of what the ego senses
    for cycle in range(1, scenario.episode.max_cycles + 1):
        decision = timed_decide(planner, knowledge, rng, times)
        if on_decision is not None:
            on_decision(knowledge, decision)
        approximate |= decision.approximate
        fields.update(cycles=cycle, approximate=approximate)
        if decision.park:
            if knowledge.free_here() <= 0:
                raise EpisodeError(f"{strategy} parked at {knowledge.here}, which has no free spot")
            fields.update(outcome="parked")
            record = finish_record(scenario, fields, path, knowledge.here, times)
            record.search_time_s = record.drive_m / speed
            return record
        if decision.next is None:  # every aisle driven: a static lot has nothing left to find
            fields.update(outcome="no_spot")
            record = finish_record(scenario, fields, path, None, times)
            record.search_time_s = record.drive_m / speed + scenario.episode.patience_s
            return record
        if decision.next not in lot.next_nodes(knowledge.prev, knowledge.here):
            raise EpisodeError(
                f"{strategy} chose {decision.next} from {knowledge.here}, which is not an"
                " admissible move"
            )
        driven += lot.edge_length(knowledge.here, decision.next)
        path.append(decision.next)
        knowledge = knowledge.arrive(
            decision.next, free_at.get(decision.next, 0), counter, driven / speed
        )
    fields.update(outcome="timeout")
    record = finish_record(scenario, fields, path, None, times)
    record.search_time_s = record.drive_m / speed
    return record
