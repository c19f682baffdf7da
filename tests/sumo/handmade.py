"""Small SUMO lots drawn by hand: plain nodes and edges through netconvert, parking areas placed
on the converted lanes (by default one place per area, an explicit ``<space>`` beside the lane;
or one area of several places per lane).

Each lot is a dict: ``nodes`` {id: (x, y)}, ``edges`` [(id, from, to)], ``parking`` {edge id:
number of places}, and ``entrance``, ``exit``, ``door``.
"""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import sumolib
import sumolib.geomhelper as gh

from parksim.lot.sumo_net import NetworkSpec, spec_of

PLACE_STEP = 6.0  # m between places along a lane
PLACE_OFFSET = 4.1  # m from the lane's centre line to the place's centre


def two_way(name: str, a: str, b: str) -> list[tuple[str, str, str]]:
    return [(name, a, b), (f"-{name}", b, a)]


# An L: the entrance at the corner's arm tip, two two-way arms meeting at a corner, dead ends
# (with the turnarounds netconvert builds there) at both tips.
L_LOT = {
    "nodes": {"g": (-20, 0), "a": (0, 0), "k": (60, 0), "t": (60, 50)},
    "edges": [
        ("in", "g", "a"),
        ("out", "a", "g"),
        *two_way("south", "a", "k"),
        *two_way("east", "k", "t"),
    ],
    "parking": {"south": 6, "-south": 4, "east": 5, "-east": 3},
    "entrance": "in",
    "exit": "out",
    "door": (70.0, 55.0),
}

# One-way aisles: a ring driven anticlockwise, places on its bottom and top, and a one-way
# cross street without places through its middle (a short way back to the entrance).
ONE_WAY_LOT = {
    "nodes": {
        "g": (-20, 0),
        "a": (0, 0),
        "b": (60, 0),
        "c": (60, 40),
        "d": (0, 40),
        "m": (0, 20),
        "n": (60, 20),
    },
    "edges": [
        ("in", "g", "a"),
        ("out", "a", "g"),
        ("bottom", "a", "b"),
        ("right1", "b", "n"),
        ("right2", "n", "c"),
        ("top", "c", "d"),
        ("left1", "d", "m"),
        ("left2", "m", "a"),
        ("cross", "n", "m"),
    ],
    "parking": {"bottom": 8, "top": 8, "left1": 3},
    "entrance": "in",
    "exit": "out",
    "door": (30.0, 50.0),
}

# Two parallel two-way aisles joined by a link in their middle; the entrance at one end of the
# lower aisle, all four ends dead ends.
JOINED_LOT = {
    "nodes": {
        "g": (-20, 0),
        "w1": (0, 0),
        "m1": (40, 0),
        "e1": (80, 0),
        "w2": (0, 30),
        "m2": (40, 30),
        "e2": (80, 30),
    },
    "edges": [
        ("in", "g", "w1"),
        ("out", "w1", "g"),
        *two_way("low_w", "w1", "m1"),
        *two_way("low_e", "m1", "e1"),
        *two_way("up_w", "w2", "m2"),
        *two_way("up_e", "m2", "e2"),
        *two_way("link", "m1", "m2"),
    ],
    "parking": {"low_w": 4, "-low_e": 4, "low_e": 5, "up_w": 5, "-up_w": 3, "up_e": 5},
    "entrance": "in",
    "exit": "out",
    "door": (40.0, 40.0),
}

LOTS = {"l_lot": L_LOT, "one_way": ONE_WAY_LOT, "joined": JOINED_LOT}

# The L with a road of its own beside it, joined to nothing (for the bad-network checks).
ISLAND_LOT = {
    **L_LOT,
    "nodes": {**L_LOT["nodes"], "x1": (20, 30), "x2": (40, 30)},
    "edges": [*L_LOT["edges"], ("island", "x1", "x2")],
}


def _plain(lot: dict, folder: Path, name: str, lanes: int = 1) -> tuple[Path, Path]:
    nod, edg = folder / f"{name}.nod.xml", folder / f"{name}.edg.xml"
    nodes = "".join(
        f'  <node id="{n}" x="{x}" y="{y}" type="priority"/>\n'
        for n, (x, y) in lot["nodes"].items()
    )
    nod.write_text(f"<nodes>\n{nodes}</nodes>\n")
    edges = "".join(
        f'  <edge id="{e}" from="{a}" to="{b}" numLanes="{lanes}" speed="13.89"/>\n'
        for e, a, b in lot["edges"]
    )
    edg.write_text(f"<edges>\n{edges}</edges>\n")
    return nod, edg


def _areas(lot: dict, net_file: Path, areas: str = "single") -> str:
    """One area per place (``single``), or one per edge holding all its places as ``<space>``s
    (``spaces``) or as ``roadsideCapacity`` (``roadside``)."""
    net = sumolib.net.readNet(str(net_file))
    lines = ["<additional>"]
    for edge_id, count in lot["parking"].items():
        lane = net.getEdge(edge_id).getLane(0)
        shape, length = lane.getShape(), lane.getLength()
        step = min(PLACE_STEP, length / (count + 1))
        head = f'  <parkingArea id="pa_{edge_id}" lane="{lane.getID()}" startPos="0"'
        if areas == "roadside":
            lines.append(f'{head} endPos="{count * step:.2f}" roadsideCapacity="{count}"/>')
            continue
        if areas == "spaces":
            lines.append(f'{head} endPos="{count * step:.2f}" roadsideCapacity="0">')
        for k in range(count):
            pos = (k + 0.5) * step
            x, y = gh.positionAtShapeOffset(shape, pos)
            ax, ay = gh.positionAtShapeOffset(shape, min(pos + 0.5, length))
            heading = math.atan2(ay - y, ax - x)
            sx = x + PLACE_OFFSET * math.sin(heading)  # to the right of the driving direction
            sy = y - PLACE_OFFSET * math.cos(heading)
            if areas == "spaces":
                lines.append(f'    <space x="{sx:.2f}" y="{sy:.2f}"/>')
                continue
            lines.append(
                f'  <parkingArea id="pa_{edge_id}_{k}" lane="{lane.getID()}"'
                f' startPos="{k * step:.2f}" endPos="{(k + 1) * step:.2f}" roadsideCapacity="0">'
                f'<space x="{sx:.2f}" y="{sy:.2f}"/></parkingArea>'
            )
        if areas == "spaces":
            lines.append("  </parkingArea>")
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


def build(
    name: str, folder: Path, lot: dict | None = None, areas: str = "single", lanes: int = 1
) -> NetworkSpec:
    """Write the lot's net and parking areas into ``folder``; the network spec naming them
    (``areas``: how places are grouped into parking areas, see :func:`_areas`; ``lanes``:
    lanes per edge, the places on the rightmost)."""
    lot = LOTS[name] if lot is None else lot
    folder.mkdir(parents=True, exist_ok=True)
    nod, edg = _plain(lot, folder, name, lanes)
    net_file = folder / f"{name}.net.xml"
    subprocess.run(
        [
            sumolib.checkBinary("netconvert"),
            "-n",
            str(nod),
            "-e",
            str(edg),
            "-o",
            str(net_file),
            "--no-warnings",
            "true",
            "--offset.disable-normalization",
            "true",
            "--default.junctions.radius",
            "4",
        ],
        check=True,
        capture_output=True,
    )
    add_file = folder / f"{name}.add.xml"
    add_file.write_text(_areas(lot, net_file, areas))
    return spec_of(net_file, [add_file], lot["entrance"], lot["exit"], lot["door"])
