"""The paper's rectangular lot: a :class:`Layout` built into a :class:`Lot`.

Rows (the paper's horizontal lanes) are the aisles, numbered from the door side (row 1) to the
entrance side (row R); columns run from left (1) to right (C). Columns 1 and C of every row are
junctions on the two vertical connector lanes; columns 2..C-1 are the aisle's spot nodes, and
aisle ``r`` runs from ``r{r}c1`` to ``r{r}c{C}``. Node ids are ``r{row}c{col}`` and ``entrance``;
this module is the only one that knows how they are made.
"""

from __future__ import annotations

import re

from parksim.lot.layout import Layout, LayoutError
from parksim.lot.model import Aisle, Entrance, Exit, Lot, Node, make_lot

ENTRANCE = "entrance"  # the entrance node, and the road searching cars arrive by
EXIT = "leave"  # the road cars leave by
SIDES = ("u", "d")  # "u": the spot faces row r-1 (towards row 1), "d": faces row r+1
# At most nine digits: a lot has at most 1000 columns, and a longer number in a scenario's key
# is refused as not a node instead of reaching int() (which refuses some 4300 digits and more).
NODE_ID = re.compile(r"^r(\d{1,9})c(\d{1,9})$")  # groups: row, column
ROW_KEY = re.compile(r"^r(\d{1,9})$")  # a whole row, as ``layout.sides`` names it


def node_id(row: int, col: int) -> str:
    return f"r{row}c{col}"


def corner_node(corner: str, rows: int, cols: int) -> str:
    """The junction at a named corner of a rows x cols lot."""
    row = rows if corner.startswith("bottom") else 1
    return node_id(row, cols if corner.endswith("right") else 1)


def build_grid(layout: Layout) -> Lot:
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
                nodes[nid] = Node(nid, x, y, "connector")
            else:
                spec = overrides.get(nid, overrides.get(f"r{r}", default_sides))
                sides = tuple(s for s in SIDES if s in spec)
                nodes[nid] = Node(nid, x, y, "spot", sides, aisle=r)
    corner = corner_node(layout.entrance, rows, cols)
    corner_col = cols if layout.entrance.endswith("right") else 1
    ex = nodes[corner].x + (layout.col_gap if corner_col == cols else -layout.col_gap)
    nodes[ENTRANCE] = Node(ENTRANCE, ex, nodes[corner].y, "entrance")

    connections: list[tuple[str, str]] = []

    def join(a: str, b: str) -> None:
        connections.extend([(a, b), (b, a)])

    for r in range(1, rows + 1):
        for c in range(1, cols):
            join(node_id(r, c), node_id(r, c + 1))
    for r in range(1, rows):
        join(node_id(r, 1), node_id(r + 1, 1))
        join(node_id(r, cols), node_id(r + 1, cols))
    join(ENTRANCE, corner)
    aisles = [
        Aisle(
            id=r,
            nodes=tuple(node_id(r, c) for c in range(2, cols)),
            ends=(node_id(r, 1), node_id(r, cols)),
            name=f"r{r}",
        )
        for r in range(1, rows + 1)
    ]
    door = layout.door if layout.door is not None else (nodes["r1c1"].x, nodes["r1c1"].y)
    return make_lot(
        nodes.values(),
        connections,
        aisles,
        entrances=[Entrance(ENTRANCE, corner)],
        exits=[Exit(EXIT, corner)],
        door=(float(door[0]), float(door[1])),
        points=dict(layout.points),
        layout=layout,
        id_hint=f"entrance, r1c1..r{rows}c{cols}",
    )
