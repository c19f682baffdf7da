"""bayes: the searcher of least expected cost with the same information (SPEC section 11).

Prior: given the counter ``F``, every set of ``F`` free spots is equally likely. After any drive
the posterior is uniform again over the ``U`` spots not yet seen in this lap, with
``f = n_a(k)`` of them free (exchangeability), so the belief is (where the car stands, its
heading, the aisles driven in this lap, ``f``). Arriving at a node with ``m`` unseen spots
reveals ``j`` free ones with the hypergeometric probability ``C(f, j) C(U - f, m - j) / C(U, m)``;
the Bellman equation over that belief, solved here by memoised backward induction, gives the
policy of least expected ``J = w_r J_r + w_t J_t`` among every policy that uses only the counter
and the spots sensed, under the movement rules every planner obeys (forward in an aisle, no
U-turns, each aisle once per lap, only moves after which the lap can still be completed).

How it is solved. Once the car turns into an aisle it drives all of it, so the decisions are
"which aisle next, entered at which end" off the aisles and "park here or go on" at each free
node. Between two aisles the car drives junctions only and sees nothing, so it takes the
cheapest junction walk to the chosen end; the choices are the (aisle, end) pairs the lot's
moves lead to, keeping those after which every aisle left can still be driven
(:meth:`~parksim.lot.Lot.can_complete`). The value of turning into aisle ``a`` at end ``s``
with aisles ``D`` driven is a vector over ``f = 0..N`` (independent of the counter, so one
table per lot and costs serves every counter, cycle and episode: see :func:`tables`), computed
node by node backwards from the aisle's far end, where the value is the best next aisle. Each
reachable (aisle, end, driven set) is solved once. Nothing here depends on the lot's shape.

Passed free spots. A spot passed in this lap can only be reached again on a new lap, after every
aisle has been driven; on a static lot the car never gets there without parking while ``f > 0``
(the spots not yet seen still hold ``f`` free ones, and every remaining traversal passes them),
and with ``f = 0`` it parks at a free node, since driving on can only end the lap empty-handed.
So the model's value at the end of a lap is "no spot" (``inf``); the exception is a car that
stands on a node with nothing free while ``f = 0`` (the counter fell under it, in traffic): the
remaining problem is then deterministic, and bayes values each direction by the cheapest walk
that completes the lap and drives, on the next lap, to the best free spot it passed.

Limits. The table has one entry per (aisle, end, driven subset) that can be reached, so the work
grows as ``2^R`` with ``R`` aisles to drive: exact while ``2^R x R x L`` stays under
:data:`MAX_WORK` = 60,000, ``L`` being the nodes of the longest aisle, its two ends included
(8 aisles of 27 nodes, 10 of 5; the 300-spot default lot, 6 aisles of 27, needs about 10,000
and is solved in full in about 0.2 s, then read from the table). The table
holds one vector of ``N + 1`` floats per aisle node state, so memory grows the same way. Beyond
it bayes falls back to the ``expected`` values (the average reply of one look-ahead per
direction) and flags the decision ``approximate``, as secure does when it samples.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from parksim.costs import CostModel
from parksim.knowledge import Knowledge
from parksim.lot import Lot
from parksim.lot.model import EntrySide
from parksim.planners.base import Decision, PlanContext, directions, not_above
from parksim.planners.worst_case import expected_guarded
from parksim.routes import INF, reach

MAX_WORK = 60_000  # 2^R x R x L node steps: above this the exact table is not built
NOTHING_LEFT_RISK = 1e-3  # counter off: the chance of no free spot ahead bayes lets pass

Entry = tuple[int, EntrySide, float]  # (aisle, end it is entered at, junction walk's cost)
Junction = tuple[str, str | None]  # (node off the aisles, previous node)


@lru_cache(maxsize=1024)
def _reveal(unseen: int, places: int, n: int) -> np.ndarray:
    """P(j free among ``places`` spots | f free among ``unseen``), shape (places + 1, n + 1).

    Rows are j = 0..places, columns f = 0..n (f above ``unseen`` is clipped: never reached).
    """
    f = np.minimum(np.arange(n + 1, dtype=float), unseen)
    out = np.zeros((places + 1, n + 1))
    for j in range(places + 1):
        term = np.full(n + 1, float(math.comb(places, j)))
        for i in range(j):
            term *= f - i
        for i in range(places - j):
            term *= unseen - f - i
        for i in range(places):
            term /= unseen - i
        out[j] = np.clip(term, 0.0, None)
    return out


@dataclass(eq=False)
class BayesTables:
    """The value vectors over ``f`` of one lot and cost model, filled as they are asked for."""

    lot: Lot
    costs: CostModel
    n: int  # spots in the lot: vectors run over f = 0..n
    entered: dict[tuple[int, EntrySide, frozenset[int]], np.ndarray] = field(default_factory=dict)
    inside: dict[tuple[str, str, frozenset[int]], np.ndarray] = field(default_factory=dict)
    exits: dict[tuple[str, str | None, frozenset[int]], np.ndarray] = field(default_factory=dict)
    lap_ends: dict[tuple, dict[tuple[str, str], float]] = field(default_factory=dict)
    walks: dict[Junction, dict[tuple[int, EntrySide], float]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        lot = self.lot
        self.aisle_set = frozenset(lot.searched_aisles)
        self.aisle_capacity = {
            a: sum(lot.capacity(x) for x in lot.aisle_nodes(a)) for a in lot.searched_aisles
        }
        self.no_spot = np.full(self.n + 1, INF)

    # --- movement off the aisles -----------------------------------------------------
    def entries(self, node: str, prev: str | None, driven: frozenset[int]) -> list[Entry]:
        """Aisle ends the car can turn in at next from junction state (``prev`` -> ``node``),
        with the cheapest junction walk to each: aisles with spots not yet driven, after which
        the rest can still be driven."""
        lot = self.lot
        left = self.aisle_set - driven
        out: list[Entry] = []
        for (aisle, side), cost in self._junction_walks(node, prev).items():
            if aisle not in left:
                continue
            if not lot.any_order:
                span = lot.aisle(aisle).span(side)
                if not lot.can_complete(span[-2], span[-1], left - {aisle}):
                    continue
            out.append((aisle, side, cost))
        return out

    def _junction_walks(self, node: str, prev: str | None) -> dict[tuple[int, EntrySide], float]:
        """Least running cost over junctions only to the end of each (aisle, end) enterable."""
        key = (node, prev)
        found = self.walks.get(key)
        if found is not None:
            return found
        lot, edge = self.lot, self.costs.edge
        best: dict[tuple[int, EntrySide], float] = {}
        done: set[tuple[str | None, str]] = set()
        heap: list[tuple[float, int, str | None, str]] = [(0.0, 0, prev, node)]
        counter = 1
        while heap:
            cost, _, p, cur = heapq.heappop(heap)
            if (p, cur) in done:
                continue
            done.add((p, cur))
            for nxt in lot.next_nodes(p, cur):
                aisle = lot.aisle_of(nxt)
                if aisle is not None:
                    turn = (aisle, lot.entry_side(aisle, cur))
                    best[turn] = min(best.get(turn, INF), cost)
                elif lot.nodes[nxt].kind == "connector":
                    heapq.heappush(heap, (cost + edge[(cur, nxt)], counter, cur, nxt))
                    counter += 1
        self.walks[key] = best
        return best

    def connector_value(self, node: str, prev: str | None, driven: frozenset[int]) -> np.ndarray:
        """Expected cost to go from junction state (``prev`` -> ``node``), per f."""
        key = (node, prev, driven)
        found = self.exits.get(key)
        if found is not None:
            return found
        w_r = self.costs.w_running
        best = self.no_spot
        for aisle, side, cost in self.entries(node, prev, driven):
            best = np.minimum(best, w_r * cost + self.aisle_value(aisle, side, driven))
        self.exits[key] = best
        return best

    # --- the aisles ------------------------------------------------------------------
    def aisle_value(self, aisle: int, side: EntrySide, driven: frozenset[int]) -> np.ndarray:
        """Expected cost to go from the end ``side`` of ``aisle``, turning in."""
        key = (aisle, side, driven)
        found = self.entered.get(key)
        if found is None:
            end, first = self.lot.aisle(aisle).span(side)[:2]
            step = self.costs.w_running * self.costs.edge[(end, first)]
            found = self.entered[key] = step + self.node_value(first, end, driven)
        return found

    def _heading(self, node: str, prev: str) -> tuple[str, ...]:
        """The span of ``node``'s aisle in the direction of a car that came from ``prev``."""
        aisle_id = self.lot.aisle_of(node)
        assert aisle_id is not None, node
        aisle = self.lot.aisle(aisle_id)
        forward = aisle.span(0)
        if forward[forward.index(node) - 1] == prev:
            return forward
        return aisle.span(1)

    def node_value(self, node: str, prev: str, driven: frozenset[int]) -> np.ndarray:
        """Expected cost to go on arriving at aisle node ``node`` (its spots not yet seen).

        ``driven``: the aisles driven before this one. The values of the nodes further on come
        first (backward induction along the aisle), each stored.
        """
        key = (node, prev, driven)
        found = self.inside.get(key)
        if found is not None:
            return found
        lot, costs = self.lot, self.costs
        walk = self._heading(node, prev)
        entry_end, span, exit_end = walk[0], list(walk[1:-1]), walk[-1]
        start = span.index(node)
        prevs = [entry_end, *span[:-1]]
        aisle = lot.aisle_of(node)
        assert aisle is not None, node
        after = driven | {aisle}
        # resume from the nearest node further on whose value is known, else from the far end
        known = next(
            (i for i in range(start + 1, len(span)) if (span[i], prevs[i], driven) in self.inside),
            None,
        )
        if known is None:
            last = len(span) - 1
            go_on = costs.w_running * costs.edge[(span[last], exit_end)] + self.connector_value(
                exit_end, span[last], after
            )
        else:
            last = known - 1
            go_on = (
                costs.w_running * costs.edge[(span[last], span[known])]
                + self.inside[(span[known], prevs[known], driven)]
            )
        unseen = sum(self.aisle_capacity[a] for a in self.aisle_set - after)
        unseen += sum(lot.capacity(x) for x in span[last + 1 :])
        for i in range(last, start - 1, -1):
            here = span[i]
            places = lot.capacity(here)
            unseen += places
            arrived = self._arrive(here, places, unseen, go_on)
            self.inside[(here, prevs[i], driven)] = arrived
            if i > start:
                go_on = costs.w_running * costs.edge[(span[i - 1], here)] + arrived
        return self.inside[key]

    def _arrive(self, here: str, places: int, unseen: int, go_on: np.ndarray) -> np.ndarray:
        """Value on arrival: reveal j free with its probability, then park or go on."""
        if places == 0:
            return go_on
        park = self.costs.park_cost(here)
        prob = _reveal(unseen, places, self.n)
        out = prob[0] * np.where(prob[0] > 0, go_on, 0.0)
        for j in range(1, places + 1):
            # going on after j free here leaves f - j free: shift the vector by j
            choice = np.concatenate((np.full(j, park), np.minimum(park, go_on[:-j])))
            out += prob[j] * choice
        return out


class SightTables(BayesTables):
    """Aisle sensing: on entering an aisle the car sees every spot of it at once.

    Arriving at an aisle's first node with ``f`` free among the ``U`` unseen spots reveals ``j``
    free in the aisle's ``c`` spots (hypergeometric); they lie uniformly among the aisle's spots,
    so the cheapest of them is the k-th cheapest spot with probability
    ``C(c - k, j - 1) / C(c, j)``. The car then parks at the cheapest free spot or drives
    through with ``f - j`` left, whichever costs less: nothing is left to learn in the aisle.
    """

    def aisle_value(self, aisle: int, side: EntrySide, driven: frozenset[int]) -> np.ndarray:
        key = (aisle, side, driven)
        found = self.entered.get(key)
        if found is None:
            end, first = self.lot.aisle(aisle).span(side)[:2]
            step = self.costs.w_running * self.costs.edge[(end, first)]
            found = self.entered[key] = step + self.revealed(aisle, side, driven)
        return found

    def run_along(self, span: list[str], start: int) -> list[float]:
        """Running cost from ``span[start]`` to each node of ``span`` from there on."""
        edge, out = self.costs.edge, [0.0]
        for a, b in zip(span[start:], span[start + 1 :], strict=False):
            out.append(out[-1] + edge[(a, b)])
        return out

    def through(
        self, span: list[str], start: int, exit_end: str, after: frozenset[int]
    ) -> np.ndarray:
        """Cost to go from ``span[start]`` on, driving through the aisle without parking."""
        run = self.run_along(span, start)[-1] + self.costs.edge[(span[-1], exit_end)]
        return self.costs.w_running * run + self.connector_value(exit_end, span[-1], after)

    def revealed(self, aisle: int, side: EntrySide, driven: frozenset[int]) -> np.ndarray:
        """Expected cost to go on arriving at the aisle's first node, the whole aisle seen."""
        lot, costs = self.lot, self.costs
        walk = lot.aisle(aisle).span(side)
        span, exit_end = list(walk[1:-1]), walk[-1]
        through = self.through(span, 0, exit_end, driven | {aisle})
        run = self.run_along(span, 0)
        spots = sorted(
            costs.w_running * run[i] + costs.park_cost(node)
            for i, node in enumerate(span)
            for _ in range(lot.capacity(node))
        )
        c = len(spots)
        if c == 0:
            return through
        unseen = sum(self.aisle_capacity[a] for a in self.aisle_set - driven)
        prob = _reveal(unseen, c, self.n)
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


@lru_cache(maxsize=4)
def tables(lot: Lot, costs: CostModel) -> BayesTables:
    """The per-lot, per-costs table: every episode and counter reads the same one."""
    return BayesTables(lot, costs, lot.n_spots)


@lru_cache(maxsize=4)
def sight_tables(lot: Lot, costs: CostModel) -> SightTables:
    """The table of aisle sensing, shared as :func:`tables` is."""
    return SightTables(lot, costs, lot.n_spots)


def counter_posterior(unseen: int, seen_free: int, n: int, spot_left: bool = True) -> np.ndarray:
    """P(f free among the ``unseen`` spots), no counter: uniform prior over the lot's count.

    With every count ``F`` of the ``n`` spots equally likely and every arrangement of a count
    equally likely, ``P(f | seen_free free sensed) ~ C(unseen, f) / C(n, seen_free + f)``;
    ``spot_left`` conditions on ``f >= 1`` while any spot is unseen. Shape ``(n + 1,)``, zero
    beyond ``unseen``.
    """
    out = np.zeros(n + 1)
    if unseen <= 0:
        out[0] = 1.0
        return out
    f = np.arange(1 if spot_left else 0, min(unseen, n - seen_free) + 1)
    if len(f) == 0:
        out[0] = 1.0
        return out
    logs = np.array(
        [
            math.lgamma(unseen + 1)
            - math.lgamma(k + 1)
            - math.lgamma(unseen - k + 1)
            - (
                math.lgamma(n + 1)
                - math.lgamma(seen_free + k + 1)
                - math.lgamma(n - seen_free - k + 1)
            )
            for k in f
        ]
    )
    w = np.exp(logs - logs.max())
    out[f] = w / w.sum()
    return out


def exact_work(lot: Lot, knowledge: Knowledge) -> int:
    """Node steps the exact table may need from here: 2^R x R x L for R aisles still to drive,
    L the nodes of the longest aisle (its ends included)."""
    left = len(knowledge.unvisited_aisles(lot))
    longest = max((len(lot.aisle(a).span(0)) for a in lot.searched_aisles), default=0)
    return (2**left) * max(1, left) * longest


def _lap_ends(
    tab: BayesTables, node: str, prev: str | None, driven: frozenset[int]
) -> dict[tuple[str, str], float]:
    """The cheapest running cost to finish the lap at each end state (end node, its prev)."""
    key = (node, prev, driven)
    found = tab.lap_ends.get(key)
    if found is not None:
        return found
    lot, edge = tab.lot, tab.costs.edge
    ends: dict[tuple[str, str], float] = {}
    if driven >= tab.aisle_set:
        ends[(node, prev or lot.entrance.id)] = 0.0
    for aisle, side, cost in tab.entries(node, prev, driven):
        walk = lot.aisle(aisle).span(side)
        through = sum(edge[(a, b)] for a, b in zip(walk, walk[1:], strict=False))
        for end, more in _lap_ends(tab, walk[-1], walk[-2], driven | {aisle}).items():
            ends[end] = min(ends.get(end, INF), cost + through + more)
    tab.lap_ends[key] = ends
    return ends


def _second_lap_values(
    ctx: PlanContext, knowledge: Knowledge, moves: list[str]
) -> dict[str, float]:
    """With f = 0 and nothing free here: finish the lap, then drive to the best passed spot."""
    lot, costs, geo = ctx.lot, ctx.costs, ctx.geo
    tab = tables(lot, costs)
    passed = [n for n in knowledge.visited_nodes if knowledge.seen.get(n, 0) > 0 and n in geo.index]
    values = {m: INF for m in moves}
    if not passed:
        return values
    idx = np.array([geo.index[n] for n in passed])
    spotless = frozenset(lot.aisle_ids) - frozenset(lot.searched_aisles)
    for move in moves:
        driven = knowledge.visited_aisles(lot)
        base, node, prev = costs.edge[(knowledge.here, move)], move, knowledge.here
        aisle = lot.aisle_of(move)
        if aisle is not None:  # drive the rest of this aisle first
            driven |= {aisle}
            while lot.aisle_of(node) is not None:
                (nxt,) = lot.next_nodes(prev, node)
                base += costs.edge[(node, nxt)]
                prev, node = node, nxt
        for (end, end_prev), cost in _lap_ends(tab, node, prev, driven).items():
            run = reach(geo, end_prev, end, spotless).costs()[idx]
            total = costs.w_running * (base + cost + run) + costs.w_terminal * geo.terminal[idx]
            values[move] = min(values[move], float(np.min(total)))
    return values


@dataclass
class BayesPlanner:
    """bayes: least expected cost under the uniform prior, re-solved from the counter each cycle.

    ``values`` are the expected costs to go of each direction, ``park_cost`` the cost of parking
    here; it parks when that is not above the best direction's expected cost.

    What it is told (``ctx.information``): a ``noisy``, ``delayed`` or ``biased`` reading is used
    as if exact (clipped to [seen, capacity] before it gets here). With the counter ``off`` the
    unseen free count has the posterior of a uniform prior over the lot's count
    (:func:`counter_posterior`). Passing a free spot risks ending the lap with none (no second
    lap on a static lot, an infinite cost): while the posterior chance that nothing is free
    ahead exceeds :data:`NOTHING_LEFT_RISK` it weighs that chance, so it never passes a free
    spot unless one ahead is certain (seen); below it, it plans given a spot is left. Either way
    a direction is valued by the known-counter values averaged over the posterior (the value of
    learning the count at once: an optimistic stand-in for the partially observed problem), and
    the decision is flagged ``approximate``. With ``aisle`` sensing it plans on
    :class:`SightTables` (exact: it sees the whole aisle on entering it); with ``range`` sensing
    it plans as with ``adjacent`` (a policy that ignores what it sees ahead: valid, not optimal).
    """

    ctx: PlanContext
    name: str = "bayes"

    def decide(self, knowledge: Knowledge, rng: np.random.Generator) -> Decision:
        ctx = self.ctx
        lot, costs = ctx.lot, ctx.costs
        moves = directions(lot, knowledge, costs)
        free_here = knowledge.free_here() > 0
        park_cost = costs.park_cost(knowledge.here) if free_here else INF
        if not moves:
            return Decision(park=free_here, next=None, park_cost=_finite(park_cost))
        f = knowledge.n_available(lot)
        approximate = False
        info = ctx.information
        if exact_work(lot, knowledge) > MAX_WORK:
            values = expected_guarded(ctx, knowledge, moves)
            approximate = True
        elif info.sensing == "aisle" or not info.counter_known:
            values, approximate = self.informed_values(knowledge, moves, free_here)
        elif f == 0 and not free_here:
            values = _second_lap_values(ctx, knowledge, moves)
        else:
            values = self.expected_values(knowledge, moves, f)
        best = moves[0]
        for move in moves[1:]:
            if values[move] < values[best] and not not_above(values[best], values[move]):
                best = move
        park = free_here and not_above(park_cost, values[best])
        return Decision(park, None if park else best, values, _finite(park_cost), approximate)

    def expected_values(self, knowledge: Knowledge, moves: list[str], f: int) -> dict[str, float]:
        """Expected cost to go of each move, from the table (built on first use)."""
        lot, costs = self.ctx.lot, self.ctx.costs
        tab = tables(lot, costs)
        here = knowledge.here
        driven = knowledge.visited_aisles(lot)
        here_aisle = lot.aisle_of(here)
        out: dict[str, float] = {}
        for move in moves:
            step = costs.w_running * costs.edge[(here, move)]
            aisle = lot.aisle_of(move)
            if aisle is not None and aisle == here_aisle:  # on along the current aisle
                value = tab.node_value(move, here, driven - {aisle})
            elif aisle is not None:  # turning into a new aisle
                value = tab.node_value(move, here, driven)
            else:
                value = tab.connector_value(move, here, driven)
            out[move] = float(step + value[f])
        return out

    def informed_values(
        self, knowledge: Knowledge, moves: list[str], free_here: bool
    ) -> tuple[dict[str, float], bool]:
        """The values under the scenario's information model; and whether they are approximate."""
        lot, info = self.ctx.lot, self.ctx.information
        sight = info.sensing == "aisle"
        vectors, unseen, ahead_free = self.value_vectors(knowledge, moves, sight)
        if info.counter_known:
            f = max(0, min(unseen, knowledge.n_available(lot) - ahead_free))
            values = {m: float(v[f]) for m, v in vectors.items()}
            approximate = False
        else:
            f = 0 if unseen == 0 else -1
            seen = knowledge.free_seen_in_lap() + ahead_free
            full = counter_posterior(unseen, seen, lot.n_spots, spot_left=False)
            values = {}
            # a real chance of nothing ahead: weigh it (a free spot is then never passed unless
            # one ahead is certain); else, and when every move risks it, plan given a spot left
            for spot_left in (False, True) if full[0] > NOTHING_LEFT_RISK else (True,):
                weights = counter_posterior(unseen, seen, lot.n_spots, spot_left)
                values = {
                    m: float(np.sum(np.where(weights > 0, v, 0.0) * weights))
                    for m, v in vectors.items()
                }
                if free_here or any(v < INF for v in values.values()):
                    break
            approximate = True
        if f == 0 and not free_here and all(v == INF for v in values.values()):
            values = _second_lap_values(self.ctx, knowledge, moves)
        return values, approximate

    def value_vectors(
        self, knowledge: Knowledge, moves: list[str], sight: bool
    ) -> tuple[dict[str, np.ndarray], int, int]:
        """Each move's cost to go as a vector over the free count among the spots not sensed;
        with that count's room (the unsensed capacity) and the free spots sensed ahead."""
        lot, costs = self.ctx.lot, self.ctx.costs
        tab = sight_tables(lot, costs) if sight else tables(lot, costs)
        here = knowledge.here
        driven = knowledge.visited_aisles(lot)
        here_aisle = lot.aisle_of(here)
        unseen, ahead_free = knowledge.unvisited_capacity(lot), 0
        out: dict[str, np.ndarray] = {}
        for move in moves:
            step = costs.w_running * costs.edge[(here, move)]
            aisle = lot.aisle_of(move)
            if aisle is not None and aisle == here_aisle and isinstance(tab, SightTables):
                # on along the current aisle, its rest seen on entering
                walk = tab._heading(here, knowledge.prev or here)
                span, exit_end = list(walk[1:-1]), walk[-1]
                start = span.index(move)
                ahead = span[start:]
                ahead_free = sum(int(knowledge.seen.get(n, 0)) for n in ahead)
                unseen -= sum(lot.capacity(n) for n in ahead)
                value = tab.through(span, start, exit_end, driven)
                run = tab.run_along(span, start)
                for i, n in enumerate(ahead):
                    if knowledge.seen.get(n, 0) > 0:
                        value = np.minimum(value, costs.w_running * run[i] + costs.park_cost(n))
            elif aisle is not None and aisle == here_aisle:  # on along the current aisle
                value = tab.node_value(move, here, driven - {aisle})
            elif aisle is not None and isinstance(tab, SightTables):  # into a new aisle, seen
                value = tab.revealed(aisle, lot.entry_side(aisle, here), driven)
            elif aisle is not None:  # turning into a new aisle
                value = tab.node_value(move, here, driven)
            else:
                value = tab.connector_value(move, here, driven)
            out[move] = step + value
        return out, unseen, ahead_free


def _finite(value: float) -> float | None:
    return None if value == INF else value


def expected_cost_at_entrance(ctx: PlanContext, counter: int) -> float:
    """bayes's expected J from the entrance with ``counter`` free spots (the table's value)."""
    planner = BayesPlanner(ctx)
    knowledge = Knowledge.at_entrance(counter, ctx.lot.entrance.id)
    moves = directions(ctx.lot, knowledge, ctx.costs)
    return min(planner.expected_values(knowledge, moves, counter).values())
