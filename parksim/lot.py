"""The parking lot: layout, graph, geometry and the admissible moves (SPEC sections 1 and 9).

A lot is declared by a :class:`Layout` and built into a :class:`Lot`, the graph that the
planners search and from which the SUMO network is generated, so both speak of the same node
ids (``r{row}c{col}`` and ``entrance``).

Rows (the paper's horizontal lanes, called aisles here) run from the door side (row 1) to the
entrance side (row R); columns from left (1) to right (C). Columns 1 and C of every row are
connector nodes on the vertical connector lanes; columns 2..C-1 are spot nodes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

from parksim.errors import InputError

ENTRANCE = "entrance"
CORNERS = ("bottom-right", "bottom-left", "top-right", "top-left")
SIDES = ("u", "d")  # "u": the spot faces row r-1 (towards row 1), "d": faces row r+1

NodeKind = Literal["spot", "connector", "entrance"]


class LayoutError(InputError):
    """A layout that cannot be built into a lot (the message names the problem)."""


def node_id(row: int, col: int) -> str:
    return f"r{row}c{col}"


@dataclass(frozen=True)
class Layout:
    """Everything needed to build a lot; distances in metres (or unit lengths)."""

    rows: int
    columns: int
    row_gap: float = 1.0
    col_gap: float = 1.0
    entrance: str = "bottom-right"
    door: tuple[float, float] | None = None  # None: at r1c1 (top left)
    spots_per_node: int = 2
    # Overrides: key is a node id ("r2c3") or a row ("r1"); value is the spot sides it has:
    # "ud" (two), "u" or "d" (one, against a wall), "" (none).
    sides: tuple[tuple[str, str], ...] = ()
    points: tuple[tuple[str, tuple[float, float]], ...] = ()  # extra points of interest

    def __post_init__(self) -> None:
        if self.rows < 1:
            raise LayoutError(f"layout.rows must be at least 1 (got {self.rows})")
        if self.columns < 3:
            raise LayoutError(
                f"layout.columns must be at least 3: two connector columns and one of spots"
                f" (got {self.columns})"
            )
        for name in ("row_gap", "col_gap"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise LayoutError(f"layout.{name} must be a positive number (got {value!r})")
        if self.entrance not in CORNERS:
            raise LayoutError(
                f"layout.entrance must be one of {', '.join(CORNERS)} (got {self.entrance!r})"
            )
        if self.spots_per_node not in (0, 1, 2):
            raise LayoutError(
                f"layout.spots_per_node must be 0, 1 or 2 (got {self.spots_per_node})"
            )
        for key, value in self.sides:
            if value not in ("ud", "du", "u", "d", ""):
                raise LayoutError(
                    f"layout.sides.{key} must be one of 'ud', 'u', 'd', '' (got {value!r})"
                )


@dataclass(frozen=True)
class Node:
    id: str
    x: float
    y: float
    kind: NodeKind
    row: int = 0  # 0 for the entrance
    col: int = 0
    sides: tuple[str, ...] = ()  # spot sides at this node, in SIDES order

    @property
    def capacity(self) -> int:
        return len(self.sides)


@dataclass(frozen=True)
class Spot:
    id: str  # node id + side, e.g. "r2c3u"
    node: str
    side: str


@dataclass(frozen=True, eq=False)  # compared and hashed by identity
class Lot:
    """The lot's graph with its geometry and movement rules (immutable)."""

    layout: Layout
    nodes: dict[str, Node] = field(repr=False)
    neighbors: dict[str, tuple[str, ...]] = field(repr=False)
    door: tuple[float, float] = (0.0, 0.0)

    # --- construction -----------------------------------------------------------------
    @classmethod
    def build(cls, layout: Layout) -> Lot:
        rows, cols = layout.rows, layout.columns
        overrides = dict(layout.sides)
        known = {node_id(r, c) for r in range(1, rows + 1) for c in range(2, cols)}
        known |= {f"r{r}" for r in range(1, rows + 1)}
        unknown = sorted(set(overrides) - known)
        if unknown:
            raise LayoutError(
                f"layout.sides names {', '.join(unknown)}, which is not a spot node or row of a"
                f" {rows}x{cols} lot"
            )
        default_sides = {0: "", 1: "u", 2: "ud"}[layout.spots_per_node]
        nodes: dict[str, Node] = {}
        for r in range(1, rows + 1):
            for c in range(1, cols + 1):
                nid = node_id(r, c)
                x, y = (c - 1) * layout.col_gap, (r - 1) * layout.row_gap
                if c in (1, cols):
                    nodes[nid] = Node(nid, x, y, "connector", r, c)
                else:
                    spec = overrides.get(nid, overrides.get(f"r{r}", default_sides))
                    sides = tuple(s for s in SIDES if s in spec)
                    nodes[nid] = Node(nid, x, y, "spot", r, c, sides)
        corner_row = rows if layout.entrance.startswith("bottom") else 1
        corner_col = cols if layout.entrance.endswith("right") else 1
        corner = node_id(corner_row, corner_col)
        ex = nodes[corner].x + (layout.col_gap if corner_col == cols else -layout.col_gap)
        nodes[ENTRANCE] = Node(ENTRANCE, ex, nodes[corner].y, "entrance")

        adjacency: dict[str, list[str]] = {nid: [] for nid in nodes}

        def join(a: str, b: str) -> None:
            adjacency[a].append(b)
            adjacency[b].append(a)

        for r in range(1, rows + 1):
            for c in range(1, cols):
                join(node_id(r, c), node_id(r, c + 1))
        for r in range(1, rows):
            join(node_id(r, 1), node_id(r + 1, 1))
            join(node_id(r, cols), node_id(r + 1, cols))
        join(ENTRANCE, corner)
        door = layout.door if layout.door is not None else (nodes["r1c1"].x, nodes["r1c1"].y)
        return cls(
            layout=layout,
            nodes=nodes,
            neighbors={k: tuple(v) for k, v in adjacency.items()},
            door=(float(door[0]), float(door[1])),
        )

    # --- structure --------------------------------------------------------------------
    @property
    def rows(self) -> int:
        return self.layout.rows

    @property
    def columns(self) -> int:
        return self.layout.columns

    @cached_property
    def entrance_corner(self) -> str:
        return self.neighbors[ENTRANCE][0]

    @cached_property
    def spot_nodes(self) -> tuple[str, ...]:
        """Nodes that hold at least one spot, row by row, left to right."""
        return tuple(n.id for n in self.nodes.values() if n.kind == "spot" and n.capacity > 0)

    @cached_property
    def spots(self) -> tuple[Spot, ...]:
        return tuple(
            Spot(f"{nid}{side}", nid, side)
            for nid in self.spot_nodes
            for side in self.nodes[nid].sides
        )

    @cached_property
    def aisles(self) -> tuple[int, ...]:
        """Rows that hold at least one spot: the aisles a traversal must cover.

        A row without spots (``layout.sides``) is never entered: it offers nothing.
        """
        return tuple(sorted({self.nodes[n].row for n in self.spot_nodes}))

    @property
    def n_spots(self) -> int:
        return len(self.spots)

    @cached_property
    def _capacity(self) -> dict[str, int]:
        return {nid: node.capacity for nid, node in self.nodes.items()}

    def capacity(self, nid: str) -> int:
        return self._capacity[nid]

    @cached_property
    def _next(self) -> dict[tuple[str | None, str], tuple[str, ...]]:
        table = {}
        for cur, nbrs in self.neighbors.items():
            for prev in (None, *nbrs):
                table[(prev, cur)] = tuple(n for n in nbrs if n != prev and n != ENTRANCE)
        return table

    def aisle_of(self, nid: str) -> int | None:
        """The aisle (row) whose interior holds ``nid``; None for connectors and the entrance."""
        node = self.nodes[nid]
        if node.kind == "spot":
            return node.row
        return None

    def aisle_nodes(self, row: int) -> tuple[str, ...]:
        """Interior nodes of an aisle, left to right."""
        return tuple(node_id(row, c) for c in range(2, self.columns))

    def connector(self, row: int, side: Literal["L", "R"]) -> str:
        return node_id(row, 1 if side == "L" else self.columns)

    def edge_length(self, a: str, b: str) -> float:
        na, nb = self.nodes[a], self.nodes[b]
        return math.hypot(na.x - nb.x, na.y - nb.y)

    def distance_to(self, nid: str, point: tuple[float, float]) -> float:
        node = self.nodes[nid]
        return math.hypot(node.x - point[0], node.y - point[1])

    # --- movement ---------------------------------------------------------------------
    def next_nodes(self, prev: str | None, cur: str) -> tuple[str, ...]:
        """Admissible next nodes: no U-turn, never back out through the entrance.

        In an aisle this leaves only the node ahead; at a connector node reached from an aisle
        it leaves up and down; reached along the connector, straight on or into the aisle.
        """
        return self._next[(prev, cur)]

    def heading_is_vertical(self, prev: str | None, cur: str) -> bool:
        if prev is None or prev == ENTRANCE:
            return False
        return self.nodes[prev].col == self.nodes[cur].col and self.nodes[cur].kind == "connector"

    def can_complete(self, prev: str | None, cur: str, unvisited: frozenset[int]) -> bool:
        """Whether some admissible traversal from here covers every aisle in ``unvisited``.

        Structure of the lot: after leaving an aisle the car may turn up or down and so reach
        any other aisle; the one way to strand it is to be on a connector heading up or down
        with no unvisited aisle at this row or further ahead (no U-turn on the connector).
        """
        if not unvisited:
            return True
        node = self.nodes[cur]
        if prev is None or node.kind != "connector" or not self.heading_is_vertical(prev, cur):
            return True
        step = node.row - self.nodes[prev].row  # +1 heading down, -1 heading up
        return any((a - node.row) * step >= 0 for a in unvisited)


def build_lot(layout: Layout) -> Lot:
    return Lot.build(layout)
