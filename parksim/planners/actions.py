"""The two players' action spaces (paper section III-A, SPEC section 4).

* ``A_v(k)``, the vehicle's: every admissible traversal from where the car stands (forward only,
  no aisle twice, covering every aisle not yet driven in this lap). :func:`vehicle_actions` lists
  them with the paper's breadth-first search whose frontier holds position, heading and the
  aisles still unexplored. Because a traversal is fixed by the order in which it drives the
  aisles, :func:`aisle_orders` and :func:`sample_aisle_orders` give the same set (or a uniform
  sample of it) as orders, which :func:`order_costs` prices for all actions at once.
  On a lot of any shape the same rules hold (forward only, each aisle once, the lot's own
  connections and forbidden turns): secure lists the orders exactly while
  :func:`count_vehicle_actions` stays under the cap, and beyond it draws them step by step
  (:func:`sample_aisle_orders`, uniform only on lots where any order is a traversal) and flags
  the decision ``approximate``.
* ``A_p(k)``, the lot's (Algorithm 1): every arrangement of free nodes over the unvisited spot
  nodes that can hold ``n_a(k)`` free spots, as a boolean matrix (arrangements x nodes).
"""

from __future__ import annotations

import itertools
import math
from collections import deque
from collections.abc import Iterator, Mapping, Sequence

import numpy as np

from parksim.errors import InputError
from parksim.knowledge import Knowledge
from parksim.lot import AisleEntry, Lot
from parksim.lot.model import State
from parksim.routes import INF, AisleGeometry


class ActionSpaceTooLarge(InputError):
    """Enumeration was asked for an action space beyond the configured limit."""


# --- A_v: the vehicle's traversals ------------------------------------------------------
def vehicle_actions(lot: Lot, knowledge: Knowledge) -> list[tuple[str, ...]]:
    """Every admissible traversal from the current position, by breadth-first search.

    A frontier entry is (walk so far, aisles still to explore); the walk's last two nodes give
    position and heading. A traversal ends at the junction where it leaves its last aisle.
    """
    here, prev = knowledge.here, knowledge.prev
    unexplored = knowledge.unvisited_aisles(lot)
    start: tuple[str, ...] = (prev, here) if prev else (here,)
    frontier: deque[tuple[tuple[str, ...], frozenset[int]]] = deque([(start, unexplored)])
    done: list[tuple[str, ...]] = []
    while frontier:
        walk, todo = frontier.popleft()
        cur = walk[-1]
        if not todo and lot.aisle_of(cur) is None:
            done.append(walk[1:] if prev else walk)
            continue
        before = walk[-2] if len(walk) > 1 else None
        for nxt in lot.next_nodes(before, cur):
            row = lot.aisle_of(nxt)
            if row is not None and lot.aisle_of(cur) is None:  # turning into an aisle
                if row not in todo:
                    continue
                frontier.append(((*walk, nxt), todo - {row}))
            else:
                frontier.append(((*walk, nxt), todo))
    return sorted(done)


def traversal_running_costs(
    edge_cost: Mapping[tuple[str, str], float], traversal: Sequence[str], nodes: Sequence[str]
) -> np.ndarray:
    """Running cost from the start of ``traversal`` to the first arrival at each of ``nodes``."""
    first: dict[str, float] = {}
    total = 0.0
    first[traversal[0]] = 0.0
    for a, b in zip(traversal, traversal[1:], strict=False):
        total += edge_cost[(a, b)]
        first.setdefault(b, total)
    return np.array([first.get(n, INF) for n in nodes])


def _first_aisles(lot: Lot, knowledge: Knowledge, unvisited: frozenset[int]) -> list[int]:
    """Aisles an order may start with, given the heading: those the junctions ahead lead into
    once the current aisle is driven (on the paper's grid, heading up or down a connector, the
    aisles at this row or ahead; just out of an aisle, not that aisle again)."""
    return [e.aisle for e in _next_entries(lot, _start_state(lot, knowledge), unvisited)]


def _start_state(lot: Lot, knowledge: Knowledge) -> State:
    return lot.aisle_exit(knowledge.prev, knowledge.here)


def _next_entries(lot: Lot, state: State, remaining: frozenset[int]) -> list[AisleEntry]:
    """Entries into aisles of ``remaining`` after which the rest can still be covered."""
    return sorted(
        (
            e
            for e in lot.entries(*state)
            if e.aisle in remaining
            and (lot.any_order or lot.can_complete(*e.exit_state, remaining - {e.aisle}))
        ),
        key=lambda e: e.aisle,
    )


def _orders_from(lot: Lot, state: State, remaining: frozenset[int]) -> Iterator[tuple[int, ...]]:
    """Admissible aisle orders from a state, in lexicographic order (depth-first)."""
    if not remaining:
        yield ()
        return
    for e in _next_entries(lot, state, remaining):
        for tail in _orders_from(lot, e.exit_state, remaining - {e.aisle}):
            yield (e.aisle, *tail)


def _count_from(lot: Lot, state: State, remaining: frozenset[int], memo: dict) -> int:
    if not remaining:
        return 1
    key = (state, remaining)
    if key not in memo:
        memo[key] = sum(
            _count_from(lot, e.exit_state, remaining - {e.aisle}, memo)
            for e in _next_entries(lot, state, remaining)
        )
    return memo[key]


def count_vehicle_actions(lot: Lot, knowledge: Knowledge) -> int:
    """|A_v|. On a lot where every aisle leads to every other (:attr:`Lot.any_order`, the
    paper's grid) it is the number of first aisles times (n - 1)!; elsewhere it is counted."""
    unvisited = knowledge.unvisited_aisles(lot)
    if not unvisited:
        return 1
    if lot.any_order:
        return len(_first_aisles(lot, knowledge, unvisited)) * math.factorial(len(unvisited) - 1)
    return _count_from(lot, _start_state(lot, knowledge), unvisited, {})


def aisle_orders(lot: Lot, knowledge: Knowledge) -> list[tuple[int, ...]]:
    """``A_v`` as aisle orders (the same set as :func:`vehicle_actions`), sorted."""
    unvisited = knowledge.unvisited_aisles(lot)
    if not unvisited:
        return [()]
    if not lot.any_order:
        return list(_orders_from(lot, _start_state(lot, knowledge), unvisited))
    orders: list[tuple[int, ...]] = []
    for first in _first_aisles(lot, knowledge, unvisited):
        rest = sorted(unvisited - {first})
        orders.extend((first, *perm) for perm in itertools.permutations(rest))
    return orders


def sample_aisle_orders(
    lot: Lot, knowledge: Knowledge, cap: int, rng: np.random.Generator
) -> list[tuple[int, ...]]:
    """Up to ``cap`` distinct orders drawn from ``A_v`` (all of them if it is small).

    Uniform where every aisle leads to every other (the paper's grid); elsewhere each next
    aisle is drawn uniformly among those that keep the traversal completable, which favours
    orders with fewer alternatives.
    """
    total = count_vehicle_actions(lot, knowledge)
    if total <= cap:
        return aisle_orders(lot, knowledge)
    unvisited = knowledge.unvisited_aisles(lot)
    chosen: dict[tuple[int, ...], None] = {}
    if not lot.any_order:
        start = _start_state(lot, knowledge)
        while len(chosen) < cap:
            state, remaining, drawn = start, unvisited, []
            while remaining:
                options = _next_entries(lot, state, remaining)
                e = options[int(rng.integers(len(options)))]
                drawn.append(e.aisle)
                state, remaining = e.exit_state, remaining - {e.aisle}
            chosen.setdefault(tuple(drawn), None)
        return list(chosen)
    firsts = _first_aisles(lot, knowledge, unvisited)
    while len(chosen) < cap:
        first = firsts[int(rng.integers(len(firsts)))]
        rest = np.array(sorted(unvisited - {first}), dtype=np.int64)
        order = (first, *(int(a) for a in rng.permutation(rest)))
        chosen.setdefault(order, None)
    return list(chosen)


def _entry(entries: Mapping[int, AisleEntry], aisle: int) -> AisleEntry:
    if aisle not in entries:
        raise ValueError(f"aisle {aisle} cannot be entered from here")
    return entries[aisle]


def traversal_of_order(
    lot: Lot, knowledge: Knowledge, order: Sequence[int], geo: AisleGeometry | None = None
) -> tuple[str, ...]:
    """The node sequence of the traversal that drives the aisles in ``order`` (between aisles,
    the cheapest junction walk with ``geo``'s costs, else the one of fewest moves)."""
    walk = [knowledge.here]
    prev = knowledge.prev
    # finish the current aisle
    while lot.aisle_of(walk[-1]) is not None:
        (nxt,) = lot.next_nodes(prev, walk[-1])
        prev = walk[-1]
        walk.append(nxt)
    state = (prev, walk[-1])
    for aisle in order:
        if geo is not None:
            e = _entry(geo.entries_from(*state), aisle)
        else:
            e = _entry({x.aisle: x for x in lot.entries(*state)}, aisle)
        walk.extend(e.walk[1:])
        walk.extend(lot.aisle(aisle).span(e.side)[1:])
        state = e.exit_state
    return tuple(walk)


def order_costs(
    geo: AisleGeometry, knowledge: Knowledge, orders: Sequence[Sequence[int]]
) -> np.ndarray:
    """Running cost along each order to every spot node (``len(orders)`` x ``geo.n``), at once.

    Nodes the order does not reach (behind the car, in aisles already driven) cost ``inf``.
    """
    lot, edge = geo.lot, geo.costs.edge
    here, prev = knowledge.here, knowledge.prev
    base = np.full(geo.n, INF)
    cost, cur = 0.0, here
    # the rest of the current aisle (or the step in from the entrance)
    if lot.aisle_of(here) is not None:
        if lot.capacity(here) > 0:
            base[geo.index[here]] = 0.0
        while lot.aisle_of(cur) is not None:
            (nxt,) = lot.next_nodes(prev, cur)
            cost += edge[(cur, nxt)]
            prev, cur = cur, nxt
            if cur in geo.index:
                base[geo.index[cur]] = cost
    start = (prev, cur)
    entries_from = geo.entries_from
    n_orders = len(orders)
    enter_left = np.full((n_orders, geo.n_aisle_slots), INF)
    enter_right = np.full((n_orders, geo.n_aisle_slots), INF)
    for k, order in enumerate(orders):
        c, state = cost, start
        for a in order:
            e = entries_from(*state)[a]
            c += e.cost
            if e.side == 0:
                enter_left[k, a] = c
            else:
                enter_right[k, a] = c
            c += geo.through[(a, e.side)]
            state = e.exit_state
    d = np.minimum(
        enter_left[:, geo.aisle] + geo.from_left, enter_right[:, geo.aisle] + geo.from_right
    )
    return np.minimum(d, base[None, :])


def first_moves(
    lot: Lot, knowledge: Knowledge, orders: Sequence[Sequence[int]]
) -> list[str | None]:
    """The direction (second node) of each order's traversal; it depends on the first aisle only."""
    by_first: dict[int | None, str | None] = {}
    out = []
    for order in orders:
        first = order[0] if order else None
        if first not in by_first:
            traversal = traversal_of_order(lot, knowledge, order[:1])
            by_first[first] = traversal[1] if len(traversal) > 1 else None
        out.append(by_first[first])
    return out


# --- A_p: the lot's arrangements --------------------------------------------------------
def _size_range(capacity: np.ndarray, n_available: int) -> tuple[int, int]:
    """Sizes of free-node sets that can hold ``n_available`` free spots (|S| <= n_a <= cap(S))."""
    if n_available == 0:
        return 0, 0
    largest = np.cumsum(np.sort(capacity)[::-1])
    smallest = int(np.searchsorted(largest, n_available) + 1)
    return smallest, min(n_available, len(capacity))


def count_lot_actions(capacity: np.ndarray, n_available: int) -> int:
    """|A_p|, exactly (Python integers: it is about 3.7e26 on the paper's 180-spot lot)."""
    ones = int(np.sum(capacity == 1))
    twos = int(np.sum(capacity == 2))
    low, high = _size_range(capacity, n_available)
    total = 0
    for m in range(low, high + 1):
        for j in range(0, min(m, twos) + 1):  # j nodes of capacity 2, m - j of capacity 1
            if m - j <= ones and 2 * j + (m - j) >= n_available:
                total += math.comb(twos, j) * math.comb(ones, m - j)
    return total


def lot_actions(capacity: np.ndarray, n_available: int, limit: int) -> np.ndarray:
    """Algorithm 1: every feasible free-node set, as rows of a boolean matrix."""
    total = count_lot_actions(capacity, n_available)
    if total > limit:
        raise ActionSpaceTooLarge(
            f"A_p has {total} arrangements (limit {limit}): use the exact or sampled solver"
        )
    n = len(capacity)
    low, high = _size_range(capacity, n_available)
    rows = []
    for m in range(low, high + 1):
        for comb in itertools.combinations(range(n), m):
            if capacity[list(comb)].sum() >= n_available:
                rows.append(comb)
    matrix = np.zeros((len(rows), n), dtype=bool)
    for i, comb in enumerate(rows):
        matrix[i, list(comb)] = True
    return matrix


def sample_lot_actions(
    capacity: np.ndarray, n_available: int, cap: int, rng: np.random.Generator, limit: int
) -> np.ndarray:
    """Up to ``cap`` arrangements drawn uniformly from ``A_p`` (all of them if it is small)."""
    total = count_lot_actions(capacity, n_available)
    if total <= cap:
        return lot_actions(capacity, n_available, limit)
    ones_idx = np.flatnonzero(capacity == 1)
    twos_idx = np.flatnonzero(capacity == 2)
    low, high = _size_range(capacity, n_available)
    classes, logw = [], []
    for m in range(low, high + 1):
        for j in range(0, min(m, len(twos_idx)) + 1):
            if m - j <= len(ones_idx) and 2 * j + (m - j) >= n_available:
                classes.append((j, m - j))
                logw.append(
                    math.lgamma(len(twos_idx) + 1)
                    - math.lgamma(j + 1)
                    - math.lgamma(len(twos_idx) - j + 1)
                    + math.lgamma(len(ones_idx) + 1)
                    - math.lgamma(m - j + 1)
                    - math.lgamma(len(ones_idx) - (m - j) + 1)
                )
    weights = np.exp(np.array(logw) - max(logw))
    weights /= weights.sum()
    chosen: dict[bytes, np.ndarray] = {}
    while len(chosen) < cap:
        j, i = classes[int(rng.choice(len(classes), p=weights))]
        row = np.zeros(len(capacity), dtype=bool)
        row[rng.choice(twos_idx, size=j, replace=False)] = True
        row[rng.choice(ones_idx, size=i, replace=False)] = True
        chosen.setdefault(row.tobytes(), row)
    return np.array(list(chosen.values()))
