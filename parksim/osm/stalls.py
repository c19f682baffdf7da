"""Stalls along the parking aisles: perpendicular places of a stated width on each side that has
room, one ``parkingArea`` of capacity 1 with one ``<space>`` per place (SPEC section 10).

Why not SUMO's ``generateParkingAreas.py``: it puts one roadside area on the whole length of
every chosen lane, with no notion of the lot polygon, of a side without room, or of place
identity. ``generateParkingLots.py`` draws a new synthetic lot with its own edges instead of
using the mapped aisles. Both are reused in spirit: the geometry comes from sumolib.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from sumolib import geomhelper

Point = tuple[float, float]


@dataclass(frozen=True)
class Stall:
    """One place: a parking area of capacity 1 on ``lane``, its ``<space>`` at ``x, y``."""

    place_id: str
    lane_id: str
    start_pos: float
    end_pos: float
    x: float
    y: float
    angle: float  # SUMO's navigation degrees: 0 north, clockwise
    lefthand: bool
    lot_way_id: str


@dataclass(frozen=True)
class StallSize:
    width: float = 2.5
    depth: float = 5.0


def way_of(edge_id: str) -> str:
    """The OSM way an edge comes from: netconvert names edges ``[-]WAY[#k]``."""
    return edge_id.removeprefix("-").split("#", 1)[0]


def aisle_edges(net, aisle_way_ids: frozenset[str]) -> list:
    """The edges cars may drive that come from ``service=parking_aisle`` ways, in id order."""
    edges = [e for e in net.getEdges() if way_of(e.getID()) in aisle_way_ids]
    return sorted((e for e in edges if e.allows("passenger")), key=lambda e: e.getID())


def _has_opposite(edge) -> bool:
    """A two-way aisle: the reverse edge of the same way carries the places on this one's left."""
    back = edge.getToNode().getOutgoing()
    return any(
        e.getToNode() is edge.getFromNode() and way_of(e.getID()) == way_of(edge.getID())
        for e in back
    )


def _lot_of(point: Point, lots: Mapping[str, Sequence[Point]]) -> str | None:
    for way_id, outline in lots.items():
        if geomhelper.isWithin(point, list(outline)):
            return way_id
    return None


def _candidates(edge, size: StallSize) -> Iterable[tuple[str, float, float, Point, float, bool]]:
    """Every stall position beside ``edge``'s outer lanes: (side, start, end, centre, angle,
    lefthand), centred along the lane so that the leftover length is split at both ends."""
    sides = [("R", edge.getLane(0), False)]
    if not _has_opposite(edge):
        sides.append(("L", edge.getLanes()[-1], True))
    for side, lane, lefthand in sides:
        length = lane.getLength()
        shape = lane.getShape()
        to_shape = geomhelper.polyLength(shape) / length if length > 0 else 1.0
        count = int(length // size.width)
        first = (length - count * size.width) / 2
        offset = lane.getWidth() / 2 + size.depth / 2
        for k in range(count):
            start = first + k * size.width
            middle = (start + size.width / 2) * to_shape
            cx, cy = geomhelper.positionAtShapeOffset(shape, middle)
            heading = geomhelper.rotationAtShapeOffset(shape, middle)  # radians, from east, ccw
            normal = heading + (math.pi / 2 if lefthand else -math.pi / 2)
            # rounded as written, so that the checks below hold for the written file
            centre = (
                round(cx + offset * math.cos(normal), 2),
                round(cy + offset * math.sin(normal), 2),
            )
            angle = geomhelper.naviDegree(normal)
            yield side, start, start + size.width, centre, angle % 360.0, lefthand


def _clear_of_roads(centre: Point, edge, net, size: StallSize) -> bool:
    """No other road's lane runs through the stall (a crossing aisle, the public road) and the
    stall does not stand in a junction."""
    for node in net.getNodes():
        shape = node.getShape()
        if len(shape) >= 3 and geomhelper.isWithin(centre, shape):
            return False
    own = {edge.getID()} | {
        e.getID() for e in edge.getToNode().getOutgoing() if e.getToNode() is edge.getFromNode()
    }
    for other in net.getEdges():
        if other.getID() in own:
            continue
        for lane in other.getLanes():
            gap = geomhelper.distancePointToPolygon(centre, lane.getShape(), perpendicular=False)
            if gap < size.depth / 2 + lane.getWidth() / 2:
                return False
    return True


def generate_stalls(
    net,
    aisle_way_ids: frozenset[str],
    lots: Mapping[str, Sequence[Point]],
    capacities: Mapping[str, int | None],
    size: StallSize,
) -> tuple[Stall, ...]:
    """Stalls whose centre lies inside a lot polygon and that overlap no road and no earlier
    stall; at most ``capacities[lot]`` per lot where it is tagged (the first ones in edge-id and
    position order are kept)."""
    stalls: list[Stall] = []
    per_lot: dict[str, int] = {}
    for edge in aisle_edges(net, aisle_way_ids):
        for side, start, end, centre, angle, lefthand in _candidates(edge, size):
            lot = _lot_of(centre, lots)
            if lot is None:
                continue
            limit = capacities.get(lot)
            if limit is not None and per_lot.get(lot, 0) >= limit:
                continue
            if any(math.dist(centre, (s.x, s.y)) < size.width * 0.9 for s in stalls):
                continue
            if not _clear_of_roads(centre, edge, net, size):
                continue
            lane = edge.getLane(0) if side == "R" else edge.getLanes()[-1]
            index = sum(1 for s in stalls if s.lane_id == lane.getID() and s.lefthand == lefthand)
            stalls.append(
                Stall(
                    place_id=f"pa{edge.getID()}_{side}{index:02d}",
                    lane_id=lane.getID(),
                    start_pos=round(start, 2),
                    end_pos=round(end, 2),
                    x=centre[0],
                    y=centre[1],
                    angle=round(angle, 1),
                    lefthand=lefthand,
                    lot_way_id=lot,
                )
            )
            per_lot[lot] = per_lot.get(lot, 0) + 1
    return tuple(stalls)
