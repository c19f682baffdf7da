"""Cheapest admissible walks from where the car stands to every spot node (SPEC section 5).

An admissible walk goes forward in an aisle, never U-turns, never leaves by the entrance and
never drives an aisle twice (nor one the car has already driven in this lap). Once a car turns
into an aisle it drives all of it, so the search runs over the junction nodes only (those off
the aisles), with each aisle as one jump; the costs along an aisle come out of precomputed
offsets from either end, vectorised. Nothing here assumes a shape: aisles, their ends and the
moves come from the :class:`~parksim.lot.Lot`.

The search is over (node, previous node) states and does not remember the aisles a walk has
used. That is exact as long as no relaxation would re-enter an aisle the walk already drove;
when one would, :func:`reach` says so and redoes the search with the used aisles in the state
(:func:`_reach_tracking_aisles`), which is exact always.

A walk to a spot node never strands the car: it drives on to the far end of that aisle, where
it may go on towards any aisle left (on the paper's grid it may turn up or down; elsewhere a
planner only offers moves from which :meth:`~parksim.lot.Lot.can_complete` holds), so the
cheapest walk's cost is the group's ``d_g`` of SPEC section 5.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from typing import Any

import numpy as np

from parksim.costs import CostModel
from parksim.lot import AisleEntry, Lot, junction_entries

INF = math.inf

State = tuple[str, str | None]  # (node, previous node): the previous node fixes the heading
SEARCH_CACHE_SIZE = 50_000


@dataclass(frozen=True)
class AisleGeometry:
    """Per-lot arrays over ``lot.spot_nodes`` that turn aisle entry costs into node costs."""

    lot: Lot
    costs: CostModel
    index: dict[str, int] = field(repr=False)
    aisle: np.ndarray = field(repr=False)  # aisle id of each spot node
    from_left: np.ndarray = field(repr=False)  # running cost from the aisle's end 0
    from_right: np.ndarray = field(repr=False)  # ... from its end 1 (inf: one-way aisle)
    capacity: np.ndarray = field(repr=False)
    terminal: np.ndarray = field(repr=False)  # J_t of each spot node
    through: dict[tuple[int, int], float] = field(repr=False)  # aisle cost entered from side
    # for each (node, previous node) state off the aisles' interiors, what the search may do:
    # ("aisle", aisle, side, exit node, last interior node, cost) or ("move", next node, cost)
    transitions: dict[State, tuple[tuple, ...]] = field(repr=False, default_factory=dict)
    # searches already done, by (previous node, node, blocked aisles, base cost): a sweep meets
    # the same states over and over (every episode starts at the entrance)
    searches: dict[tuple, Reach] = field(repr=False, default_factory=dict)

    # cheapest junction-only walks into each aisle, by state (see ``junction_entries``)
    entries: dict[tuple[str | None, str], dict[int, AisleEntry]] = field(
        repr=False, default_factory=dict
    )

    @property
    def n(self) -> int:
        return len(self.index)

    @cached_property
    def n_aisle_slots(self) -> int:
        """Length of arrays indexed by aisle id."""
        return max(self.lot.aisle_ids, default=0) + 1

    def entries_from(self, prev: str | None, cur: str) -> dict[int, AisleEntry]:
        """Cheapest junction-only walks from a state off the aisles into each aisle, by aisle."""
        key = (prev, cur)
        found = self.entries.get(key)
        if found is None:
            walks = junction_entries(self.lot, prev, cur, self.costs.edge)
            found = self.entries[key] = {e.aisle: e for e in walks}
        return found

    def moves(self, cur: str, prev: str | None) -> tuple[tuple, ...]:
        key = (cur, prev)
        found = self.transitions.get(key)
        if found is None:
            found = self.transitions[key] = _transitions(self, cur, prev)
        return found


def _transitions(geo: AisleGeometry, cur: str, prev: str | None) -> tuple[tuple, ...]:
    lot, costs = geo.lot, geo.costs
    out: list[tuple] = []
    for nxt in lot.next_nodes(prev, cur):
        aisle = lot.aisle_of(nxt)
        if aisle is not None:
            side = lot.entry_side(aisle, cur)
            span = lot.aisle(aisle).span(side)
            out.append(("aisle", aisle, side, span[-1], span[-2], geo.through[(aisle, side)]))
        else:
            out.append(("move", nxt, costs.edge[(cur, nxt)]))
    return tuple(out)


@lru_cache(maxsize=64)
def geometry(lot: Lot, costs: CostModel) -> AisleGeometry:
    index = {nid: i for i, nid in enumerate(lot.spot_nodes)}
    aisle = np.array([lot.aisle_of(n) for n in lot.spot_nodes], dtype=np.int64)
    from_left = np.zeros(len(index))
    from_right = np.full(len(index), INF)
    through: dict[tuple[int, int], float] = {}
    for a in lot.aisles:
        row = a.span(0)
        steps = [costs.edge[(x, y)] for x, y in zip(row, row[1:], strict=False)]
        left = np.concatenate([[0.0], np.cumsum(steps)])
        through[(a.id, 0)] = float(left[-1])
        right = np.full(len(row), INF)
        if a.two_way:
            back = [costs.edge[(y, x)] for x, y in zip(row, row[1:], strict=False)]
            right = np.concatenate([np.cumsum(back[::-1])[::-1], [0.0]])
            through[(a.id, 1)] = float(right[0])
        for k, nid in enumerate(row):
            if nid in index:
                from_left[index[nid]] = left[k]
                from_right[index[nid]] = right[k]
    capacity = np.array([lot.capacity(n) for n in lot.spot_nodes], dtype=np.int64)
    terminal = np.array([costs.terminal[n] for n in lot.spot_nodes])
    return AisleGeometry(
        lot, costs, index, aisle, from_left, from_right, capacity, terminal, through
    )


@dataclass
class Reach:
    """Least running cost from a start to every spot node, and the walks that achieve it.

    Shared through the search cache: treat as read-only.
    """

    geo: AisleGeometry
    start: State
    base: float  # running cost already spent to reach ``start`` (a first move)
    # cost at the end node just before turning into aisle a from side s, and the walk there
    entry: dict[tuple[int, int], tuple[float, object]]
    ahead: dict[str, float]  # nodes ahead in the aisle the walk starts in
    exact_fallback: bool = False
    invalid: set[tuple[int, int]] = field(default_factory=set)

    def _entries(self) -> tuple[np.ndarray, np.ndarray]:
        slots = self.geo.n_aisle_slots
        enter_left = np.full(slots, INF)
        enter_right = np.full(slots, INF)
        for (a, side), (cost, _) in self.entry.items():
            if side == 0:
                enter_left[a] = cost
            else:
                enter_right[a] = cost
        return enter_left, enter_right

    def relies_on_invalid_entry(self) -> bool:
        """Whether some node's cheapest walk would drive an aisle twice (then search exactly)."""
        if not self.invalid:
            return False
        geo = self.geo
        enter_left, enter_right = self._entries()
        via_left = enter_left[geo.aisle] + geo.from_left
        via_right = enter_right[geo.aisle] + geo.from_right
        for row, side in self.invalid:
            in_row = geo.aisle == row
            if side == 0:
                used = in_row & (via_left <= via_right) & np.isfinite(via_left)
            else:
                used = in_row & (via_right <= via_left) & np.isfinite(via_right)
            if used.any():
                return True
        return False

    def costs(self) -> np.ndarray:
        """Running cost to each spot node (``inf`` where no admissible walk gets there)."""
        geo = self.geo
        enter_left, enter_right = self._entries()
        d = np.minimum(
            enter_left[geo.aisle] + geo.from_left, enter_right[geo.aisle] + geo.from_right
        )
        for nid, cost in self.ahead.items():
            d[geo.index[nid]] = cost
        return d

    def walk_to(self, target: str) -> list[str]:
        """The node-level walk from the start to ``target`` (start node first)."""
        lot = self.geo.lot
        if target in self.ahead:
            here, prev = self.start
            walk = [here]
            while walk[-1] != target:
                walk.append(lot.next_nodes(prev, walk[-1])[0])
                prev = walk[-2]
            return walk
        row = lot.aisle_of(target)
        assert row is not None, target
        best = None
        for side in (0, 1):
            if (row, side) in self.entry:
                cost, chain = self.entry[(row, side)]
                off = self.geo.from_left if side == 0 else self.geo.from_right
                total = cost + off[self.geo.index[target]]
                if best is None or total < best[0] - 1e-12:
                    best = (total, side, chain)
        if best is None:
            raise ValueError(f"no admissible walk to {target}")
        _, side, chain = best
        walk = _expand_chain(lot, chain)
        span = lot.aisle(row).span(side)
        walk.extend(span[1 : span.index(target) + 1])
        return walk


def _expand_chain(lot: Lot, chain: Any) -> list[str]:
    """Turn a predecessor chain into the node list, start first."""
    pieces: list[list[str]] = []
    while chain is not None:
        kind, payload, parent = chain  # (kind, payload, parent chain)
        if kind == "aisle":
            aisle, side = payload
            pieces.append(list(lot.aisle(aisle).span(side)))
        else:
            pieces.append(list(payload))
        chain = parent
    walk: list[str] = []
    for piece in reversed(pieces):
        for nid in piece:
            if not walk or walk[-1] != nid:
                walk.append(nid)
    return walk


def reach(
    geo: AisleGeometry,
    prev: str | None,
    here: str,
    blocked: frozenset[int],
    base: float = 0.0,
) -> Reach:
    """Cheapest admissible walks from state (``prev`` -> ``here``), after ``base`` running cost.

    ``blocked`` are the aisles the walk may not enter (those driven in this lap; when ``here`` is
    inside an aisle that aisle too, the rest of it being driven first).
    """
    key = (prev, here, blocked, base)
    found = geo.searches.get(key)
    if found is not None:
        return found
    result = _reach_fast(geo, prev, here, blocked, base)
    if result.relies_on_invalid_entry():
        result = _reach_tracking_aisles(geo, prev, here, blocked, base)
    if len(geo.searches) >= SEARCH_CACHE_SIZE:
        geo.searches.clear()
    geo.searches[key] = result
    return result


def _start(geo: AisleGeometry, prev: str | None, here: str, base: float):
    """Initial labels: the rest of the current aisle when starting inside one."""
    lot, costs = geo.lot, geo.costs
    ahead: dict[str, float] = {}
    node = lot.nodes[here]
    if node.kind != "spot":
        return ahead, [(base, here, prev, ("start", [here], None), frozenset())]
    walk, cost, cur, p = [here], base, here, prev
    if lot.capacity(here) > 0:
        ahead[here] = base
    while lot.nodes[cur].kind == "spot":
        (nxt,) = lot.next_nodes(p, cur)
        cost += costs.edge[(cur, nxt)]
        walk.append(nxt)
        p, cur = cur, nxt
        if lot.nodes[cur].kind == "spot" and lot.capacity(cur) > 0:
            ahead[cur] = cost
    return ahead, [(cost, cur, p, ("start", walk, None), frozenset({node.aisle}))]


def _search(geo, prev, here, blocked, base, track_aisles: bool) -> Reach:
    """Least-cost labels over the connector states, each aisle one jump.

    ``track_aisles=False``: states are (node, previous node); a relaxation that re-enters an
    aisle of its own walk is kept but its entry is flagged invalid (see ``reach``).
    ``track_aisles=True``: the walk's used aisles are part of the state and re-entry is
    refused, which is exact always (exponential in the worst case).
    """
    ahead, seeds = _start(geo, prev, here, base)
    entry: dict[tuple[int, int], tuple[float, object]] = {}
    invalid: set[tuple[int, int]] = set()  # entries whose cheapest walk re-enters an aisle
    best: dict[tuple, float] = {}
    heap: list = []
    counter = 0
    for cost, cur, p, chain, used in seeds:
        heapq.heappush(heap, (cost, counter, cur, p, chain, used, True))
        counter += 1
    while heap:
        cost, _, cur, p, chain, used, valid = heapq.heappop(heap)
        key = (cur, p, used) if track_aisles else (cur, p)
        if best.get(key, INF) <= cost:
            continue
        best[key] = cost
        for move in geo.moves(cur, p):
            if move[0] == "aisle":
                _, row, side, exit_node, last, through = move
                if row in blocked or (track_aisles and row in used):
                    continue
                ok = valid and row not in used
                if cost < entry.get((row, side), (INF, None))[0]:
                    entry[(row, side)] = (cost, chain)
                    if ok:
                        invalid.discard((row, side))
                    else:
                        invalid.add((row, side))
                link = ("aisle", (row, side), chain)
                heapq.heappush(
                    heap, (cost + through, counter, exit_node, last, link, used | {row}, ok)
                )
            else:
                _, nxt, step = move
                link = ("move", (cur, nxt), chain)
                heapq.heappush(heap, (cost + step, counter, nxt, cur, link, used, valid))
            counter += 1
    return Reach(geo, (here, prev), base, entry, ahead, track_aisles, invalid)


def _reach_fast(geo, prev, here, blocked, base) -> Reach:
    """The search over (node, previous node) states, flagging walks that re-enter an aisle."""
    return _search(geo, prev, here, blocked, base, track_aisles=False)


def _reach_tracking_aisles(geo, prev, here, blocked, base) -> Reach:
    """The exact search with the used aisles in the state."""
    return _search(geo, prev, here, blocked, base, track_aisles=True)
