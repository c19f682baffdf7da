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
from parksim.knobs import check_fields, knob

ENTRANCE = "entrance"
CORNERS = ("bottom-right", "bottom-left", "top-right", "top-left")
SIDES = ("u", "d")  # "u": the spot faces row r-1 (towards row 1), "d": faces row r+1

NodeKind = Literal["spot", "connector", "entrance"]


class LayoutError(InputError):
    """A layout that cannot be built into a lot (the message names the problem)."""


def node_id(row: int, col: int) -> str:
    return f"r{row}c{col}"


# Bounds that keep a lot buildable in well under a second (100 x 1000 nodes takes about 0.6 s).
MAX_ROWS = 100
MAX_COLUMNS = 1000
# Gaps within [1 cm, 1 km]: every distance and cost of the largest lot stays finite.
MIN_GAP, MAX_GAP = 0.01, 1000.0
SIDE_VALUES = ("ud", "du", "u", "d", "")


@dataclass(frozen=True)
class Layout:
    """Everything needed to build a lot; distances in metres (or unit lengths)."""

    rows: int = knob(
        "int",
        None,
        "Number of aisles R (the paper's horizontal lanes).",
        minimum=1,
        maximum=MAX_ROWS,
        required=True,
    )
    columns: int = knob(
        "int",
        None,
        "Nodes per aisle C: two connector columns plus C-2 spot columns.",
        minimum=3,
        maximum=MAX_COLUMNS,
        required=True,
    )
    row_gap: float = knob(
        "float", 1.0, "Distance between aisles (m or unit).", minimum=MIN_GAP, maximum=MAX_GAP
    )
    col_gap: float = knob(
        "float",
        1.0,
        "Distance between nodes along an aisle (m or unit).",
        minimum=MIN_GAP,
        maximum=MAX_GAP,
    )
    entrance: str = knob(
        "str", "bottom-right", "Corner of the lot where the entrance is.", choices=CORNERS
    )
    door: tuple[float, float] | None = knob(
        "point",
        "r1c1",
        "The front door: a node id ('r1c1'), a corner of the lot ('top-left', ...), or [x, y].",
        field_default=None,  # None: at r1c1 (top left)
    )
    spots_per_node: int = knob(
        "int", 2, "Spots at each spot node (one per side).", minimum=0, maximum=2
    )
    # Overrides: key is a node id ("r2c3") or a row ("r1"); value is the spot sides it has:
    # "ud" (two), "u" or "d" (one, against a wall), "" (none).
    sides: tuple[tuple[str, str], ...] = knob(
        "table",
        {},
        "Per node or row ('r2c3' or 'r1'): the spot sides it has,"
        " 'ud', 'u' (towards row 1), 'd' or ''.",
        field_default=(),
    )
    points: tuple[tuple[str, tuple[float, float]], ...] = knob(
        "table",
        {},
        "Named points of interest, name = [x, y] (for costs.target).",
        field_default=(),
    )

    def __post_init__(self) -> None:
        check_fields(self, "layout", LayoutError)
        for key, value in self.sides:
            if value not in SIDE_VALUES:
                raise LayoutError(
                    f"layout.sides.{key}: expected one of 'ud', 'u', 'd', '', got {value!r}"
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
