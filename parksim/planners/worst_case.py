"""Worst-case values of the game, three ways (paper eqs. 4-6, SPEC section 5).

Every solver returns, for each direction, the value of moving that way (the parking-here option
left out, since ``max_p min(P, x_p) = min(P, max_p x_p)`` lets the caller add it back):

* :func:`exact_guarded`: ``Jbar(g)`` in closed form. The lot's best reply fills the most
  expensive unvisited nodes first, so ``Jbar(g)`` is the fill applied to the cheapest running
  cost to each node over the group's actions (a shortest-walk search), no enumeration at all.
* :func:`exact_secure`: ``min over a_v`` of the same fill along each action, a loop over ``A_v``
  done as one array operation.
* :func:`enumerated`: the definitions themselves over the listed (or sampled) action sets: the
  payoff ``J~`` of every (action, arrangement) pair as one array, then max/min over its axes.

On a lot of any shape (SPEC section 10, e.g. one read from a SUMO network) the closed forms
carry over unchanged: guarded and expected need only ``c*_g``, the cheapest admissible walk from
the first move ``g`` to each unvisited place, which :func:`parksim.routes.reach` finds as a
shortest path over (node, heading) states that never enters an aisle already driven in this
lap (the paper's "each aisle once"), never U-turns, and keeps the network's forbidden turns;
aisles are one-way or two-way as the lot says. Revisiting a driven aisle as a mere passage is
not an admissible walk, so a network whose aisles cannot all be covered that way is refused by
its reader rather than searched with a wrong rule.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence

import numpy as np

from parksim.knowledge import Knowledge
from parksim.planners.base import PlanContext
from parksim.routes import INF, reach


def fill_values(costs: np.ndarray, capacity: np.ndarray, n_available: int) -> np.ndarray:
    """The lot's best reply against each row of ``costs`` (actions x unvisited nodes).

    Put the free spots on the most expensive nodes, each holding its capacity, until they hold
    ``n_available``; the car then pays the cost of the last node filled (``inf`` when
    ``n_available`` is 0: nothing is free beyond what it has seen).
    """
    costs = np.atleast_2d(costs)
    if n_available <= 0 or costs.shape[1] == 0:
        return np.full(costs.shape[0], INF)
    if capacity.size and np.all(capacity == capacity[0]):  # one capacity: the k-th largest
        k = min(costs.shape[1], -(-n_available // int(capacity[0])))
        return -np.partition(-costs, k - 1, axis=1)[:, k - 1]
    order = np.argsort(-costs, axis=1, kind="stable")
    held = np.cumsum(capacity[order], axis=1)
    last = np.argmax(held >= n_available, axis=1)
    return np.take_along_axis(costs, order, axis=1)[np.arange(costs.shape[0]), last]


def unvisited_index(ctx: PlanContext, knowledge: Knowledge) -> np.ndarray:
    """Positions in the lot's spot-node arrays of the nodes not yet visited in this lap."""
    geo = ctx.geo
    return np.array([geo.index[n] for n in knowledge.unvisited_spot_nodes(ctx.lot)], dtype=np.int64)


def direction_costs(
    ctx: PlanContext, knowledge: Knowledge, move: str, idx: np.ndarray
) -> np.ndarray:
    """``c*_g`` over the unvisited spot nodes ``idx``: the least cost of parking at each one
    over the traversals that start with ``move`` (``w_r`` x cheapest admissible walk + ``w_t J_t``).
    """
    lot, costs, geo = ctx.lot, ctx.costs, ctx.geo
    row = lot.aisle_of(move)
    blocked = knowledge.blocked_aisles(lot)
    if row is not None:
        blocked |= {row}
    run = reach(geo, knowledge.here, move, blocked, base=costs.edge[(knowledge.here, move)])
    return costs.w_running * run.costs()[idx] + costs.w_terminal * geo.terminal[idx]


def exact_guarded(ctx: PlanContext, knowledge: Knowledge, moves: Sequence[str]) -> dict[str, float]:
    """``Jbar(g)`` for each direction ``g`` by the closed form (SPEC section 5)."""
    idx = unvisited_index(ctx, knowledge)
    capacity, n_available = ctx.geo.capacity[idx], knowledge.n_available(ctx.lot)
    return {
        move: float(
            fill_values(direction_costs(ctx, knowledge, move, idx), capacity, n_available)[0]
        )
        for move in moves
    }


def action_values(
    ctx: PlanContext, knowledge: Knowledge, orders: Sequence[Sequence[int]]
) -> np.ndarray:
    """Worst-case value of each vehicle action (the secure inner max), in closed form."""
    from parksim.planners.actions import order_costs

    geo, costs = ctx.geo, ctx.costs
    idx = unvisited_index(ctx, knowledge)
    run = order_costs(geo, knowledge, orders)[:, idx]
    total = costs.w_running * run + costs.w_terminal * geo.terminal[idx][None, :]
    return fill_values(total, geo.capacity[idx], knowledge.n_available(ctx.lot))


def group_min(values: np.ndarray, groups: Sequence[str | None]) -> dict[str | None, float]:
    out: dict[str | None, float] = defaultdict(lambda: INF)
    for value, group in zip(values, groups, strict=True):
        out[group] = min(out[group], float(value))
    return dict(out)


def payoffs(action_costs: np.ndarray, arrangements: np.ndarray, chunk: int = 1 << 22) -> np.ndarray:
    """``J~(a_v, a_p)`` (eq. 4) without the park-here option: the cheapest free node per pair."""
    n_actions, n_nodes = action_costs.shape
    out = np.empty((n_actions, arrangements.shape[0]))
    step = max(1, chunk // max(1, n_actions * n_nodes))
    for start in range(0, arrangements.shape[0], step):
        block = arrangements[start : start + step]
        masked = np.where(block[None, :, :], action_costs[:, None, :], INF)
        out[:, start : start + step] = masked.min(axis=2) if n_nodes else INF
    return out


def enumerated(
    action_costs: np.ndarray, arrangements: np.ndarray, groups: Sequence[str]
) -> tuple[np.ndarray, dict[str, float]]:
    """By definition: per action ``max_p J~`` (secure), per group ``max_p min_a J~`` (guarded)."""
    table = payoffs(action_costs, arrangements)
    secure = table.max(axis=1)
    guarded: dict[str, float] = {}
    labels = np.array(groups)
    for group in dict.fromkeys(groups):
        guarded[group] = float(table[labels == group].min(axis=0).max())
    return secure, guarded


def expected_fill(costs: np.ndarray, capacity: np.ndarray, n_available: int) -> float:
    """``E[min over free nodes of c]`` when the ``n_available`` free spots are spread uniformly
    over the unvisited spots (every set of spots equally likely).

    Sort the nodes by cost; the cheapest free node is the j-th when the spots of the first j-1
    nodes are all taken and the j-th node has a free one. With ``M`` spots in the first nodes,
    P(none of them free) = C(N - M, n_a) / C(N, n_a).
    """
    if n_available <= 0 or costs.size == 0:
        return INF
    order = np.argsort(costs, kind="stable")
    held = np.cumsum(capacity[order])
    total = int(held[-1])
    spots = np.arange(total)
    # q[M] = P(no free spot among the first M spots), by the ratio q[M+1] / q[M]
    ratio = np.clip((total - spots - n_available) / (total - spots), 0.0, None)
    q = np.concatenate([[1.0], np.cumprod(ratio)])
    before = np.concatenate([[1.0], q[held[:-1]]])
    return float(np.sum(costs[order] * (before - q[held])))


def expected_guarded(
    ctx: PlanContext, knowledge: Knowledge, moves: Sequence[str]
) -> dict[str, float]:
    """Per direction, the expected best cost over the group's reach under uniform occupancy."""
    idx = unvisited_index(ctx, knowledge)
    capacity, n_available = ctx.geo.capacity[idx], knowledge.n_available(ctx.lot)
    return {
        move: expected_fill(direction_costs(ctx, knowledge, move, idx), capacity, n_available)
        for move in moves
    }
