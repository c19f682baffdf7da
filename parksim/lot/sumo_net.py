"""A lot read from any SUMO network with parking areas (SPEC section 10).

The planner's graph is derived from the network with sumolib, keeping SUMO's ids:

- Planner nodes. A lane that carries places (an edge with ``parkingArea`` elements) is one
  *spot node*, named by its edge id: the car senses all of that edge's places on entering it,
  which the SUMO backend can do exactly (it decides on entering an edge). SPEC 10 asks for one
  node per stall position; one node per edge is coarser on long lanes (the car knows all the
  lane's places at its start), and is what both backends sense alike. Every junction the car can
  decide at is a *junction node* ``:<junction id>``; the entrance edge is the planner's
  ``entrance`` node, as on the grid.
- Aisles. A maximal chain of parking edges where each one leads only into the next (and the next
  is entered only from it) is one aisle, driven in one direction: a two-way street is two
  aisles, one per direction, each with the places of its own lanes (SUMO places belong to one
  lane). Edges without places are driven, never searched: each is one move between the junction
  nodes at its ends.
- Moves. The network's own connections: a move ``(p, :J) -> n`` is allowed only if a
  connection leads from the edge the car arrived by to the edge of ``n``; the planner never
  U-turns back to the node it came from (where the network has a turnaround at a dead end, the
  lane back is a different node, so it is driven).
- Lengths. A move's length is what SUMO drives: the lane lengths plus the junction gaps (the
  straight line from a lane's end to the next lane's start), so both backends measure a path
  alike, up to where in its lane the car stops.

Bad networks raise :class:`NetworkError` (an input error: one line, exit code 2).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from parksim.errors import InputError
from parksim.lot.grid import ENTRANCE
from parksim.lot.model import Aisle, Entrance, Exit, Lot, Node, make_lot

JUNCTION_PREFIX = ":"  # planner node of a junction: ":<junction id>" (SUMO's own notation)
PLACE_MARK = "@"  # a place is "<edge>@<parking area>" (+ "#k" for the k-th of a roadside area)
DOOR_MARGIN = 0.5  # the door may lie this fraction of the network's diagonal outside it
VEHICLE_CLASS = "passenger"


class NetworkError(InputError):
    """A SUMO network that cannot be a lot; the message names the problem."""


@dataclass(frozen=True)
class NetworkSpec:
    """What a scenario's ``[network]`` section declares."""

    net: Path
    additional: tuple[Path, ...]
    entrance: str
    exit: str
    door: tuple[float, float]


@dataclass(frozen=True)
class Place:
    """One parking place: a unit of a ``parkingArea`` on a lane."""

    spot: str  # the planner's spot id: edge + PLACE_MARK + area (+ "#k")
    area: str  # the SUMO parkingArea id
    index: int  # which of the area's places (0 for an area of one)
    lane: str
    pos: float  # along the lane (startPos)
    x: float
    y: float


@dataclass(frozen=True, eq=False)
class SumoLot:
    """The lot and what the SUMO backend needs to drive it: node <-> edge, places <-> areas."""

    lot: Lot
    spec: NetworkSpec
    places: dict[str, Place] = field(repr=False)  # spot id -> place
    arrivals: dict[str, str] = field(repr=False)  # edge -> the planner node entering it reaches
    move_edges: dict[tuple[str, str], tuple[str, ...]] = field(repr=False)
    edge_lengths: dict[str, float] = field(repr=False)  # the edges the car may drive
    shapes: dict[str, tuple[tuple[float, float], ...]] = field(repr=False)  # their lane 0

    def drive_shape(self, path: Iterable[str]) -> list[tuple[float, float]]:
        """The lane geometry of a planner path, edge after edge (for pictures)."""
        nodes = list(path)
        points: list[tuple[float, float]] = []
        for a, b in zip(nodes, nodes[1:], strict=False):
            for edge in self.move_edges.get((a, b), ()):
                points.extend(self.shapes.get(edge, ()))
        return points

    bounds: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)


def junction_node(junction_id: str) -> str:
    return f"{JUNCTION_PREFIX}{junction_id}"


def _fail(spec: NetworkSpec, what: str) -> NetworkError:
    return NetworkError(f"{spec.net.name}: {what}")


def _read_places(spec: NetworkSpec, net) -> dict[str, list[Place]]:
    """Edge id -> its places, in lane order."""
    import sumolib

    by_edge: dict[str, list[Place]] = {}
    for path in spec.additional:
        if not path.is_file():
            raise _fail(spec, f"additional file {path} does not exist")
        try:
            areas = list(sumolib.xml.parse(str(path), "parkingArea"))
        except Exception as err:  # noqa: BLE001 - any parse failure is bad input
            raise _fail(spec, f"cannot read {path.name}: {err}") from None
        for area in areas:
            lane_id = area.lane
            if not net.hasEdge(lane_id.rsplit("_", 1)[0]):
                raise _fail(spec, f"parkingArea {area.id} is on lane {lane_id}, not in the net")
            lane = net.getLane(lane_id)
            edge = lane.getEdge().getID()
            start = float(area.startPos or 0.0)
            end = float(area.endPos) if area.endPos is not None else lane.getLength()
            spaces = list(area.space) if area.hasChild("space") else []
            units = [(float(s.x), float(s.y)) for s in spaces]
            roadside = int(float(area.roadsideCapacity or 0))
            if roadside > 0:
                step = (end - start) / roadside
                shape = lane.getShape()
                import sumolib.geomhelper as gh

                for k in range(roadside):
                    units.append(gh.positionAtShapeOffset(shape, start + (k + 0.5) * step))
            for k, (x, y) in enumerate(units):
                suffix = f"#{k}" if len(units) > 1 else ""
                spot = f"{edge}{PLACE_MARK}{area.id}{suffix}"
                by_edge.setdefault(edge, []).append(
                    Place(spot, area.id, k, lane_id, start, float(x), float(y))
                )
    for places in by_edge.values():
        places.sort(key=lambda p: (p.pos, p.area, p.index))
    return by_edge


def _drivable(edge) -> bool:
    return edge.getFunction() != "internal" and edge.allows(VEHICLE_CLASS)


def _successors(edge) -> list:
    """Edges reachable from ``edge`` by one of the network's connections, for cars."""
    return [e for e in edge.getOutgoing() if _drivable(e)]


def _reachable(start) -> set[str]:
    seen = {start.getID()}
    queue = deque([start])
    while queue:
        for nxt in _successors(queue.popleft()):
            if nxt.getID() not in seen:
                seen.add(nxt.getID())
                queue.append(nxt)
    return seen


def _gap(a, b) -> float:
    """The junction's length between lane ``a``'s end and lane ``b``'s start."""
    end = a.getLane(0).getShape()[-1]
    start = b.getLane(0).getShape()[0]
    return math.dist(end, start)


def _is_uturn(a, b) -> bool:
    return a.getToNode() == b.getFromNode() and b.getToNode() == a.getFromNode()


def read_sumo_lot(spec: NetworkSpec) -> SumoLot:
    """The lot of a SUMO network and its parking areas (raises :class:`NetworkError`)."""
    import sumolib

    if not spec.net.is_file():
        raise _fail(spec, "the network file does not exist")
    try:
        net = sumolib.net.readNet(str(spec.net))
    except Exception as err:  # noqa: BLE001 - any parse failure is bad input
        raise _fail(spec, f"cannot read the network: {err}") from None
    for role, edge_id in (("entrance", spec.entrance), ("exit", spec.exit)):
        if not net.hasEdge(edge_id):
            raise _fail(spec, f"{role} {edge_id!r} is not an edge of the network")
    places = _read_places(spec, net)
    if not places:
        raise _fail(spec, "the network has no parking areas (no parkingArea in its additionals)")
    (x0, y0), (x1, y1) = net.getBBoxXY()
    margin = DOOR_MARGIN * math.hypot(x1 - x0, y1 - y0)
    dx, dy = spec.door
    if not (x0 - margin <= dx <= x1 + margin and y0 - margin <= dy <= y1 + margin):
        raise _fail(
            spec,
            f"door {list(spec.door)} is far outside the network's bounds"
            f" [{x0:.0f}, {y0:.0f}]..[{x1:.0f}, {y1:.0f}]",
        )
    entrance = net.getEdge(spec.entrance)
    if spec.entrance in places:
        raise _fail(spec, f"the entrance {spec.entrance!r} carries parking areas; start before")
    if spec.entrance != ENTRANCE and net.hasEdge(ENTRANCE):
        raise _fail(spec, f"edge {ENTRANCE!r} is not the entrance: the name is the planner's")
    reached = _reachable(entrance)
    unreached = sorted(e for e in places if e not in reached)
    if unreached:
        area = places[unreached[0]][0].area
        raise _fail(
            spec,
            f"parking unreachable from the entrance {spec.entrance!r}: {area} on edge"
            f" {unreached[0]} (and {len(unreached) - 1} more edges)",
        )
    for edge_id in sorted(places):
        if spec.exit not in _reachable(net.getEdge(edge_id)):
            raise _fail(
                spec, f"the exit {spec.exit!r} is unreachable from parking on edge {edge_id}"
            )
    built = _build(spec, net, places, reached, (x0, y0, x1, y1))
    lot = built.lot
    if not lot.can_complete(ENTRANCE, lot.entrance_corner, frozenset(lot.searched_aisles)):
        raise _fail(
            spec,
            "no drive from the entrance covers every parking aisle once by junctions and"
            " streets without places (the planners' traversals need one)",
        )
    return built


def _build(spec, net, places, reached, bounds) -> SumoLot:
    edges = {eid: net.getEdge(eid) for eid in sorted(reached)}
    parking = [eid for eid in edges if eid in places]

    def succ(eid: str) -> list[str]:
        e = edges[eid]
        return [n.getID() for n in _successors(e) if n.getID() in edges and not _is_uturn(e, n)]

    preds: dict[str, list[str]] = {eid: [] for eid in edges}
    for eid in edges:
        for n in succ(eid):
            preds[n].append(eid)
    # chains of parking edges: each leads only into the next, which only it enters
    follows: dict[str, str] = {}
    for eid in parking:
        ahead = succ(eid)
        if len(ahead) == 1 and ahead[0] in places and preds[ahead[0]] == [eid] and ahead[0] != eid:
            follows[eid] = ahead[0]
    heads = [e for e in parking if e not in set(follows.values())]
    chains: list[list[str]] = []
    chained: set[str] = set()
    for head in heads:
        chain = [head]
        while chain[-1] in follows and follows[chain[-1]] not in chained | set(chain):
            chain.append(follows[chain[-1]])
        chains.append(chain)
        chained |= set(chain)
    for eid in parking:  # a closed ring of parking edges: cut it at its first edge
        if eid not in chained:
            chain = [eid]
            while follows.get(chain[-1]) not in (None, eid, *chain):
                chain.append(follows[chain[-1]])
            chains.append(chain)
            chained |= set(chain)

    def jnode(junction) -> str:
        return junction_node(junction.getID())

    def jxy(junction) -> tuple[float, float]:
        x, y = junction.getCoord()[:2]
        return (float(x), float(y))

    nodes: dict[str, Node] = {}
    lengths: dict[tuple[str, str], float] = {}
    move_edges: dict[tuple[str, str], tuple[str, ...]] = {}
    arrivals: dict[str, str] = {spec.entrance: ENTRANCE}
    arrived_by: dict[tuple[str, str], str] = {}  # (prev node, node) -> the edge that arrives

    def add_junction(junction) -> str:
        nid = jnode(junction)
        if nid not in nodes:
            nodes[nid] = Node(nid, *jxy(junction), "connector")
        return nid

    entrance = edges[spec.entrance]
    gate = add_junction(entrance.getToNode())
    ex, ey = entrance.getLane(0).getShape()[-1][:2]
    nodes[ENTRANCE] = Node(ENTRANCE, float(ex), float(ey), "entrance")
    connections: list[tuple[str, str]] = [(ENTRANCE, gate)]
    lengths[(ENTRANCE, gate)] = 0.0
    move_edges[(ENTRANCE, gate)] = ()
    arrived_by[(ENTRANCE, gate)] = spec.entrance

    def gap_into(eid: str) -> float:
        """The junction's length before ``eid``: the mean over the edges leading into it."""
        e = edges[eid]
        into = [edges[p] for p in preds[eid]] or [e]
        return sum(_gap(p, e) for p in into) / len(into)

    aisles: list[Aisle] = []
    for k, chain in enumerate(chains, start=1):
        first, last = edges[chain[0]], edges[chain[-1]]
        start, end = add_junction(first.getFromNode()), add_junction(last.getToNode())
        for eid in chain:
            spots = places[eid]
            cx = sum(p.x for p in spots) / len(spots)
            cy = sum(p.y for p in spots) / len(spots)
            sides = tuple(p.spot[len(eid) :] for p in spots)
            nodes[eid] = Node(eid, cx, cy, "spot", sides, aisle=k)
            arrivals[eid] = eid
        walk = [start, *chain, end]
        for a, b in zip(walk, walk[1:], strict=False):
            connections.append((a, b))
            if b == end:
                lengths[(a, b)] = edges[a].getLength()
                move_edges[(a, b)] = ()
                arrived_by[(a, b)] = a
            elif a == start:
                lengths[(a, b)] = gap_into(b)
                move_edges[(a, b)] = (b,)
            else:
                lengths[(a, b)] = edges[a].getLength() + _gap(edges[a], edges[b])
                move_edges[(a, b)] = (b,)
        aisles.append(Aisle(k, tuple(chain), (start, end), two_way=False, name=chain[0]))
    # edges without places: one move each between the junctions at their ends
    for eid, e in edges.items():
        if eid in places or eid == spec.entrance or e.getFromNode() == e.getToNode():
            continue
        a, b = add_junction(e.getFromNode()), add_junction(e.getToNode())
        length = gap_into(eid) + e.getLength()
        if (a, b) in move_edges and lengths[(a, b)] <= length:
            continue  # a parallel, longer edge: driven never by choice
        if (a, b) not in move_edges:
            connections.append((a, b))
        old = move_edges.get((a, b))
        if old:
            arrivals.pop(old[0], None)
        lengths[(a, b)] = length
        move_edges[(a, b)] = (eid,)
        arrived_by[(a, b)] = eid
        arrivals[eid] = b
    # turns the network does not connect
    outgoing: dict[str, list[str]] = {}
    for a, b in connections:
        outgoing.setdefault(a, []).append(b)
    forbidden: set[tuple[str, str, str]] = set()
    for (prev, cur), in_edge in arrived_by.items():
        allowed = {n.getID() for n in _successors(edges[in_edge])}
        for nxt in outgoing.get(cur, ()):
            out = move_edges[(cur, nxt)]
            if out and out[0] not in allowed:
                forbidden.add((prev, cur, nxt))
    all_places = {p.spot: p for ps in places.values() for p in ps}
    lot = make_lot(
        nodes.values(),
        connections,
        aisles,
        entrances=[Entrance(ENTRANCE, gate)],
        exits=[Exit(spec.exit, jnode(edges[spec.exit].getFromNode()))],
        door=(float(spec.door[0]), float(spec.door[1])),
        forbidden_turns=frozenset(forbidden),
        lengths=lengths,
        layout=spec,
        id_hint=f"{spec.entrance}, the network's edge ids and :junction ids",
    )
    return SumoLot(
        lot=lot,
        spec=spec,
        places=all_places,
        arrivals=arrivals,
        move_edges=move_edges,
        edge_lengths={eid: e.getLength() for eid, e in edges.items()},
        shapes={
            eid: tuple((float(x), float(y)) for x, y, *_ in e.getLane(0).getShape())
            for eid, e in edges.items()
        },
        bounds=bounds,
    )


def spec_of(
    net: str | Path,
    additional: Iterable[str | Path],
    entrance: str,
    exit: str,  # noqa: A002 - the scenario's own key
    door: tuple[float, float],
    base: str | Path = ".",
) -> NetworkSpec:
    """A :class:`NetworkSpec` with paths resolved against ``base`` (the scenario's folder)."""
    root = Path(base)
    return NetworkSpec(
        net=(root / net).resolve(),
        additional=tuple((root / a).resolve() for a in additional),
        entrance=str(entrance),
        exit=str(exit),
        door=(float(door[0]), float(door[1])),
    )
