"""The graph backend: the planner's own graph with a static occupancy, cycle by cycle.

Each step every searching vehicle senses its node, reads the counter, decides, then parks or
moves one edge; its clock is the distance it drove at the scenario's speed. A spot a vehicle
parks in is taken for the others (the counter and the node's free spots drop).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from parksim.episodes.backend import (
    EpisodeError,
    EpisodeRun,
    Searcher,
    World,
    drive,
    limits_of,
)
from parksim.episodes.decide import timed_decide
from parksim.episodes.search import SearchLog
from parksim.information import CounterReader, information_rng, sensed_ahead
from parksim.knowledge import Knowledge
from parksim.occupancy import draw_free_spots, free_per_node
from parksim.planners import Decision, PlanContext, Planner, make_planner
from parksim.scenario import Scenario

DecisionHook = Callable[[Knowledge, Decision], None]


class GraphWorld:
    """A static lot: the free spots per node, less those the searchers park in."""

    def __init__(self, free_at: dict[str, int], counter: int) -> None:
        self.free_at = free_at
        self._counter = counter
        self._ticks = 0

    def now(self) -> float:
        return float(self._ticks)

    def step(self) -> float:
        self._ticks += 1
        return float(self._ticks)

    def counter(self) -> int:
        return self._counter

    def free_here(self, node: str) -> int:
        return self.free_at.get(node, 0)

    def free_nodes(self) -> frozenset[str]:
        return frozenset(n for n, k in self.free_at.items() if k > 0)

    def take(self, node: str) -> None:
        """A searcher parks at ``node``."""
        self.free_at[node] -= 1
        self._counter -= 1


class GraphAgent:
    """A planner-driven vehicle on the graph: one decision per step."""

    def __init__(
        self,
        world: GraphWorld,
        ctx: PlanContext,
        scenario: Scenario,
        searcher: Searcher,
        planner: Planner,
        rng: np.random.Generator,
        on_decision: DecisionHook | None = None,
        reader: CounterReader | None = None,
    ) -> None:
        self.world, self.ctx, self.planner, self.rng = world, ctx, planner, rng
        self.information = scenario.information
        self.reader = reader or CounterReader(self.information, ctx.lot.n_spots, rng)
        self.on_decision = on_decision
        self.vehicle = searcher.vehicle
        self.lot = ctx.lot
        self.speed = scenario.episode.speed_mps
        self.patience = scenario.episode.patience_s
        self.log = SearchLog(searcher.vehicle, searcher.strategy, limits_of(scenario))
        counter = world.counter()
        self.log.free_at_entry = counter
        self.log.free_nodes_at_entry = world.free_nodes()
        self.knowledge = Knowledge.at_entrance(self.reader.read(counter, 0.0))
        self.arrived = True  # the entrance: the first node where it decides
        self.driven = 0.0  # metres from the entrance, for the time stamps of what it senses

    def _drive_m(self) -> float:
        path = self.log.path
        return sum(self.lot.edge_length(a, b) for a, b in zip(path, path[1:], strict=False))

    def act(self, now: float) -> None:
        log, knowledge = self.log, self.knowledge
        if log.free_at_entry == 0:  # nothing will change on a static lot: wait out the patience
            log.finish("no_spot", self.patience, self._drive_m())
            return
        if self.arrived:  # a decision is due at a node just entered: a new cycle
            if log.cycles >= log.limits.max_cycles:
                drive_m = self._drive_m()
                log.finish("timeout", drive_m / self.speed, drive_m)
                return
            log.cycles += 1
            self.arrived = False
        decision = timed_decide(self.planner, knowledge, self.rng, log.times)
        if self.on_decision is not None:
            self.on_decision(knowledge, decision)
        log.approximate |= decision.approximate
        if decision.park:
            if knowledge.free_here() <= 0:
                raise EpisodeError(
                    f"{log.strategy} parked at {knowledge.here}, which has no free spot"
                )
            if self.world.free_here(knowledge.here) <= 0:  # another searcher parked there
                log.replans += 1
                knowledge = knowledge.sense_again(0, self.driven / self.speed)
                self.knowledge = knowledge.with_counter(self._reading(knowledge))
                return
            self.world.take(knowledge.here)
            log.parked_node = knowledge.here
            log.walk_m = self.lot.distance_to(knowledge.here, self.ctx.costs.target_point)
            drive_m = self._drive_m()
            log.finish("parked", drive_m / self.speed, drive_m)
            return
        if decision.next is None:  # every aisle driven: a static lot has nothing left to find
            drive_m = self._drive_m()
            log.finish("no_spot", drive_m / self.speed + self.patience, drive_m)
            return
        if decision.next not in self.lot.next_nodes(knowledge.prev, knowledge.here):
            raise EpisodeError(
                f"{log.strategy} chose {decision.next} from {knowledge.here}, which is not an"
                " admissible move"
            )
        self.driven += self.lot.edge_length(knowledge.here, decision.next)
        log.path.append(decision.next)
        self.arrived = True
        self.knowledge = self._sense(knowledge, decision.next)

    def _reading(self, knowledge: Knowledge) -> int:
        """The counter as this searcher's information model shows it now."""
        now = self.driven / self.speed
        return self.reader.read(self.world.counter(), now, knowledge.free_seen_in_lap())

    def _sense(self, knowledge: Knowledge, node: str) -> Knowledge:
        """Arrive at ``node``: sense it and what the sensing model shows ahead; read the counter."""
        now = self.driven / self.speed
        here = knowledge.here
        knowledge = knowledge.arrive(node, self.world.free_here(node), knowledge.counter, now)
        ahead = sensed_ahead(self.lot, here, node, self.information)
        knowledge = knowledge.glimpse({n: self.world.free_here(n) for n in ahead}, now)
        return knowledge.with_counter(self._reading(knowledge))


class GraphBackend:
    name = "graph"

    def run(
        self,
        scenario: Scenario,
        searchers: Sequence[Searcher],
        seed: int,
        solver: str | None,
        on_decision: DecisionHook | None = None,
        **options,
    ) -> EpisodeRun:
        """``on_decision(knowledge, decision)`` is called after every decision (``--trace``)."""
        ctx = scenario.context(solver)
        free_spots = draw_free_spots(ctx.lot, scenario.occupancy, seed)
        free_at = free_per_node(ctx.lot, free_spots)
        world = GraphWorld(free_at, len(free_spots))
        agents = []
        for searcher in searchers:
            planner = make_planner(searcher.strategy, ctx, free_nodes=set(world.free_at))
            reader = CounterReader(
                scenario.information, ctx.lot.n_spots, information_rng(seed, searcher.index)
            )
            agent = GraphAgent(
                world, ctx, scenario, searcher, planner, searcher.rng(seed), on_decision, reader
            )
            agents.append(agent)
        drive(world, agents)
        return EpisodeRun(scenario, ctx.settings.solver, [a.log for a in agents])


BACKEND = GraphBackend()

__all__ = ["BACKEND", "GraphAgent", "GraphBackend", "GraphWorld", "World"]
