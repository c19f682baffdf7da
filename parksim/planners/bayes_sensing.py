"""bayes's tables when the car senses more than the node it is at: ``aisle`` and ``range:K``.

What is sensed is still a function of the path (the car's own position and heading), so the
belief stays small: the table's state gains what has been sensed ahead but not yet reached, and
the vector still runs over ``f``, the free spots among those not sensed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from parksim.lot.model import EntrySide
from parksim.planners.bayes_tables import AisleWalk, BayesTables, mixed, reveal
from parksim.routes import INF


class SightTables(BayesTables):
    """Aisle sensing: on entering an aisle the car sees every spot of it at once.

    Arriving at an aisle's first node with ``f`` free among the ``U`` unseen spots reveals ``j``
    free in the aisle's ``c`` spots (hypergeometric); they lie uniformly among the aisle's spots,
    so the cheapest of them is the k-th cheapest spot with probability
    ``C(c - k, j - 1) / C(c, j)``. The car then parks at the cheapest free spot or drives
    through with ``f - j`` left, whichever costs less: nothing is left to learn in the aisle.
    """

    def first_arrival(self, walk: AisleWalk, driven: frozenset[int]) -> np.ndarray:
        return self.revealed(walk.aisle, self.lot.entry_side(walk.aisle, walk.entry), driven)

    def through(self, walk: AisleWalk, start: int, after: frozenset[int]) -> np.ndarray:
        """Cost to go from ``walk.nodes[start]`` on, driving through the aisle without parking."""
        run = walk.running(self.costs.edge, start)[-1]
        run += self.costs.edge[(walk.nodes[-1], walk.exit)]
        return self.costs.w_running * run + self.connector_value(walk.exit, walk.nodes[-1], after)

    def revealed(self, aisle: int, side: EntrySide, driven: frozenset[int]) -> np.ndarray:
        """Expected cost to go on arriving at the aisle's first node, the whole aisle seen."""
        lot, costs = self.lot, self.costs
        walk = AisleWalk.entered(lot, aisle, side)
        through = self.through(walk, 0, driven | {aisle})
        run = walk.running(costs.edge, 0)
        spots = sorted(
            costs.w_running * run[i] + costs.park_cost(node)
            for i, node in enumerate(walk.nodes)
            for _ in range(lot.capacity(node))
        )
        c = len(spots)
        if c == 0:
            return through
        unseen = sum(self.aisle_capacity[a] for a in self.aisle_set - driven)
        prob = reveal(unseen, c, self.n)
        out = prob[0] * np.where(prob[0] > 0, through, 0.0)
        for j in range(1, c + 1):
            after_j = np.concatenate((np.full(j, INF), through[:-j]))  # f - j left unseen
            best = np.zeros(self.n + 1)
            for k, cost in enumerate(spots, start=1):
                weight = math.comb(c - k, j - 1) / math.comb(c, j)
                if weight > 0:
                    best += weight * np.minimum(cost, after_j)
            out += prob[j] * np.where(prob[j] > 0, best, 0.0)
        return out

    def along(
        self, walk: AisleWalk, start: int, seen: dict[str, int], driven: frozenset[int]
    ) -> np.ndarray:
        """Cost to go from ``walk.nodes[start]`` on, the rest of the aisle seen (``seen``)."""
        costs = self.costs
        value = self.through(walk, start, driven)
        run = walk.running(costs.edge, start)
        for i, node in enumerate(walk.nodes[start:]):
            if seen.get(node, 0) > 0:
                value = np.minimum(value, costs.w_running * run[i] + costs.park_cost(node))
        return value


@dataclass(eq=False)
class RangeTables(BayesTables):
    """Range sensing: at an aisle node the car also sees the next ``sight`` nodes of the aisle.

    The state on arriving at the ``i``-th node of a walk gains the window: the free spots at
    that node and at the (up to) ``sight`` nodes after it, all sensed, none reached. Driving on
    to the next node brings one more node into the window (the ``i + 1 + sight``-th, if the
    aisle is that long) and reveals its free spots, hypergeometric among the ``U`` unsensed
    spots with ``f`` free; entering an aisle reveals its first ``sight + 1`` nodes one after the
    other. Each arrival parks or goes on, whichever costs less in expectation, so a known free
    spot ahead is weighed against the one here exactly. The same argument as for adjacent
    sensing makes the lap's end unreachable on a static lot while ``f > 0`` or a free spot is
    in the window, so the table is exact. Windows multiply the states by at most
    ``(c + 1)^sight`` (``c`` the most spots a node holds).
    """

    sight: int = 1
    ahead: dict[tuple, np.ndarray] = field(default_factory=dict)

    def first_arrival(self, walk: AisleWalk, driven: frozenset[int]) -> np.ndarray:
        """Reveal the first ``sight + 1`` nodes one after the other, then arrive."""
        window = min(self.sight, len(walk.nodes) - 1) + 1
        unseen = sum(self.aisle_capacity[a] for a in self.aisle_set - driven)

        def revealing(i: int, counts: tuple[int, ...], unseen: int) -> np.ndarray:
            if i == window:
                return self.arrival(walk, 0, counts, driven)
            places = self.lot.capacity(walk.nodes[i])
            outcomes = [revealing(i + 1, (*counts, j), unseen - places) for j in range(places + 1)]
            return mixed(reveal(unseen, places, self.n), outcomes)

        return revealing(0, (), unseen)

    def arrival(
        self, walk: AisleWalk, i: int, window: tuple[int, ...], driven: frozenset[int]
    ) -> np.ndarray:
        """Value on arriving at ``walk.nodes[i]``, ``window`` the free spots there and ahead."""
        go_on = self.go_on(walk, i, window[1:], driven)
        if window[0] == 0:
            return go_on
        return np.minimum(self.costs.park_cost(walk.nodes[i]), go_on)

    def go_on(
        self, walk: AisleWalk, i: int, ahead: tuple[int, ...], driven: frozenset[int]
    ) -> np.ndarray:
        """Cost to go driving on from ``walk.nodes[i]``, ``ahead`` the free spots sensed after
        it (the step to the next node included)."""
        key = (walk, i, ahead, driven)
        found = self.ahead.get(key)
        if found is not None:
            return found
        costs, nodes = self.costs, walk.nodes
        if i == len(nodes) - 1:
            after = driven | {walk.aisle}
            step = costs.w_running * costs.edge[(nodes[i], walk.exit)]
            found = step + self.connector_value(walk.exit, nodes[i], after)
        else:
            step = costs.w_running * costs.edge[(nodes[i], nodes[i + 1])]
            coming = i + 1 + self.sight  # the node entering the window
            if coming < len(nodes):
                places = self.lot.capacity(nodes[coming])
                unseen = self.unseen_beyond(walk, driven, coming)
                outcomes = [
                    self.arrival(walk, i + 1, (*ahead, j), driven) for j in range(places + 1)
                ]
                found = step + mixed(reveal(unseen, places, self.n), outcomes)
            else:
                found = step + self.arrival(walk, i + 1, ahead, driven)
        self.ahead[key] = found
        return found
