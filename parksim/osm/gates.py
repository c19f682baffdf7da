"""Where searching cars come in and leave, and where their driver walks to.

Entrance: a road edge (not an aisle) that ends where an aisle starts; exit: a road edge that
starts where an aisle ends. Of the candidates that reach every place (entrance) or are reached
from every place (exit), the longest is chosen, because SUMO inserts the searching car on the
entrance edge and needs room there; ties go to the smaller id.
"""

from __future__ import annotations

from collections.abc import Sequence

from sumolib import geomhelper

from parksim.osm.errors import OsmImportError
from parksim.osm.stalls import Point


def _reaches(net, start, goal) -> bool:
    path, _ = net.getShortestPath(start, goal, vClass="passenger")
    return path is not None


def _longest(edges: list):
    return min(edges, key=lambda e: (-e.getLength(), e.getID()))


def choose_gates(net, aisles: list, place_edges: list, source: str) -> tuple[str, str]:
    """(entrance, exit) edge ids; refuses a lot that no road reaches or leaves."""
    aisle_ids = {e.getID() for e in aisles}
    starts = {e.getFromNode().getID() for e in aisles}
    ends = {e.getToNode().getID() for e in aisles}
    roads = [e for e in net.getEdges() if e.getID() not in aisle_ids and e.allows("passenger")]
    into = [e for e in roads if e.getToNode().getID() in starts]
    out_of = [e for e in roads if e.getFromNode().getID() in ends]
    if not into or not out_of:
        raise OsmImportError(f"{source}: no road connection: no public road meets the aisles")
    entrances = [e for e in into if all(_reaches(net, e, p) for p in place_edges)]
    if not entrances:
        raise OsmImportError(f"{source}: no road into the lot reaches every parking place")
    exits = [e for e in out_of if all(_reaches(net, p, e) for p in place_edges)]
    if not exits:
        raise OsmImportError(f"{source}: no road out of the lot is reached from every place")
    return _longest(entrances).getID(), _longest(exits).getID()


def choose_door(
    lot_outlines: Sequence[Sequence[Point]],
    entrances: Sequence[Point],
    buildings: Sequence[Sequence[Point]],
    source: str,
) -> Point:
    """The building entrance nearest the lot (distance to its outline), else the nearest point
    of a building outline's vertices; refuses an extract with neither."""

    def to_lot(point: Point) -> float:
        return min(
            0.0
            if geomhelper.isWithin(point, list(outline))
            else geomhelper.distancePointToPolygon(point, list(outline), perpendicular=False)
            for outline in lot_outlines
        )

    if entrances:
        return min(entrances, key=lambda p: (to_lot(p), p))
    corners = [p for outline in buildings for p in outline]
    if corners:
        return min(corners, key=lambda p: (to_lot(p), p))
    raise OsmImportError(
        f"{source}: no building entrance or building near the lot: give --door X,Y"
    )
