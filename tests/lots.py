"""Lots built by hand (not by the grid builder), shared by the tests of several modules."""

from __future__ import annotations

from parksim.lot import Aisle, Entrance, Exit, Lot, Node, make_lot


def two_way(*pairs: tuple[str, str]) -> list[tuple[str, str]]:
    return [c for a, b in pairs for c in ((a, b), (b, a))]


def l_lot() -> Lot:
    """An L of two aisles, the second one-way, with a side lane J1-K-J3."""
    nodes = [
        Node("J1", 0, 0, "connector"),
        Node("a1", 1, 0, "spot", ("u", "d"), aisle=1),
        Node("a2", 2, 0, "spot", ("u", "d"), aisle=1),
        Node("J2", 3, 0, "connector"),
        Node("b1", 3, 1, "spot", ("u",), aisle=2),
        Node("b2", 3, 2, "spot", ("u",), aisle=2),
        Node("J3", 3, 3, "connector"),
        Node("K", 0, 3, "connector"),
        Node("E", -1, 0, "entrance"),
    ]
    connections = two_way(("E", "J1"), ("J1", "a1"), ("a1", "a2"), ("a2", "J2"))
    connections += [("J2", "b1"), ("b1", "b2"), ("b2", "J3")]
    connections += two_way(("J1", "K"), ("K", "J3"))
    aisles = [
        Aisle(1, ("a1", "a2"), ("J1", "J2")),
        Aisle(2, ("b1", "b2"), ("J2", "J3"), two_way=False),
    ]
    return make_lot(
        nodes, connections, aisles, [Entrance("E", "J1")], [Exit("out", "J3")], door=(3.0, 3.0)
    )
