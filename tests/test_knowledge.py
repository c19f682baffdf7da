"""What the ego knows: immutable updates and the derived n_a(k), n_u(k) (SPEC section 2)."""

from __future__ import annotations

import dataclasses

import pytest

from parksim.knowledge import Knowledge
from parksim.lot import Layout, build_lot


@pytest.fixture
def lot():
    return build_lot(Layout(rows=3, columns=8))


def test_updates_return_new_knowledge_and_leave_the_old_one(lot):
    k0 = Knowledge.at_entrance(5)
    k1 = k0.arrive("r3c8", 0, 5, time=1.5)
    assert k0.path == ("entrance",) and dict(k0.seen) == {}
    assert k1.path == ("entrance", "r3c8") and dict(k1.seen) == {"r3c8": 0}
    assert k1.seen_at["r3c8"] == 1.5
    with pytest.raises(dataclasses.FrozenInstanceError):
        k1.counter = 3  # type: ignore[misc]
    with pytest.raises(TypeError):
        k1.seen["r3c7"] = 1  # type: ignore[index]


def test_n_a_and_n_u_follow_the_counter_and_what_was_seen(lot):
    k = Knowledge.at_entrance(6)
    assert k.n_available(lot) == 6 and k.n_unavailable(lot) == 36 - 6
    k = k.arrive("r3c8", 0, 6).arrive("r3c7", 2, 6).arrive("r3c6", 1, 6)
    assert k.here == "r3c6" and k.prev == "r3c7"
    assert k.free_here() == 1
    assert k.visited_aisles(lot) == frozenset({3})
    assert k.unvisited_aisles(lot) == frozenset({1, 2})
    assert len(k.unvisited_spot_nodes(lot)) == 18 - 2
    assert k.n_available(lot) == 6 - 3  # the free spots seen left the unvisited set
    assert k.n_unavailable(lot) == 32 - 3


def test_n_a_is_clipped_to_what_the_unvisited_nodes_can_hold(lot):
    k = Knowledge.at_entrance(2).arrive("r3c8", 0, 2).arrive("r3c7", 2, 0)
    assert k.n_available(lot) == 0  # counter 0 after seeing two free: clipped at 0
    k = Knowledge.at_entrance(36)
    assert k.n_available(lot) == 36


def test_new_lap_forgets_visits_but_keeps_the_record(lot):
    k = Knowledge.at_entrance(1).arrive("r3c8", 0, 1).arrive("r3c7", 0, 1)
    lap = k.new_lap()
    assert lap.visited_nodes == frozenset({"r3c7"})
    assert lap.seen["r3c7"] == 0 and lap.path == k.path
    assert lap.unvisited_aisles(lot) == frozenset({1, 2})
