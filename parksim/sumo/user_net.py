"""The SUMO side of a lot read from a user's network (:mod:`parksim.lot.sumo_net`).

:class:`UserNetMap` answers what :class:`~parksim.sumo.netgen.NetMap` answers for a generated
grid (planner node <-> SUMO edge, places <-> parking areas, entrance and exit edges), from the
reader's :class:`~parksim.lot.sumo_net.SumoLot`: a spot node is its edge, a junction node is
reached on entering the edge without places that leads to it, or at once at the end of a
parking edge (an empty move: the decision there is taken while still on that edge).

:func:`user_net_files` names the user's files as they are; the rerouter of the
``sumo-reroute`` baseline, which names the user's parking areas, is generated into a cache
folder of its own, never beside the user's files.
"""

from __future__ import annotations

import hashlib
import tempfile
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from xml.sax.saxutils import quoteattr

from parksim.errors import InputError
from parksim.lot import Lot, Spot
from parksim.lot.sumo_net import SumoLot


@dataclass(frozen=True, eq=False)
class UserNetMap:
    """Graph <-> SUMO ids of a lot read from a SUMO network."""

    source: SumoLot
    twins = False  # one parking area per place (no twin areas to mirror)
    positional = False  # each planner node is entered with an edge of its own

    @property
    def lot(self) -> Lot:
        return self.source.lot

    @property
    def entrance_edge(self) -> str:
        return self.source.spec.entrance

    @property
    def leave_edge(self) -> str:
        return self.source.spec.exit

    @property
    def exit_edges(self) -> tuple[str, ...]:
        return (self.source.spec.exit,)

    @cached_property
    def segment_length(self) -> float:
        """The shortest edge the searching car decides on (SUMO_NOTES gotcha 2)."""
        lengths = self.source.edge_lengths
        return min(lengths[e] for e in self.source.arrivals if e != self.entrance_edge)

    def to_sumo(self, point: tuple[float, float]) -> tuple[float, float]:
        """Lot coordinates are the network's own."""
        return (float(point[0]), float(point[1]))

    # --- ids --------------------------------------------------------------------------
    @cached_property
    def _spots(self) -> dict[str, Spot]:
        return {s.id: s for s in self.lot.spots}

    def spot(self, spot_id: str) -> Spot:
        return self._spots[spot_id]

    def spot_xy(self, spot_id: str) -> tuple[float, float]:
        place = self.source.places[spot_id]
        return (place.x, place.y)

    def node_of_edge(self, edge: str) -> str | None:
        return self.source.arrivals.get(edge)

    def move_edges(self, prev: str, nid: str) -> list[str]:
        return list(self.source.move_edges[(prev, nid)])

    def passed(self, prev: str, nid: str) -> tuple[str, ...]:
        """Junction nodes passed between ``prev`` and ``nid`` without an edge of their own
        (the end of a parking edge): what a car SUMO routes, not the planner, drives through."""
        for mid in self.lot.neighbors.get(prev, ()):
            if self.source.move_edges.get((prev, mid)) == () and nid in self.lot.neighbors[mid]:
                return (mid,)
        return ()

    def areas_of_spot(self, spot_id: str) -> tuple[str, ...]:
        return (self.source.places[spot_id].area,)

    def area_for(self, spot_id: str, edge: str) -> str:
        return self.source.places[spot_id].area

    @cached_property
    def _spot_of_area(self) -> dict[str, str]:
        return {p.area: p.spot for p in self.source.places.values()}

    def spot_of_area(self, area: str) -> str:
        return self._spot_of_area[area]

    def lane_of_area(self, area: str) -> str:
        return self.source.places[self._spot_of_area[area]].lane

    def area_position(self, area: str) -> float:
        """Where the area begins on its lane."""
        return self.source.places[self._spot_of_area[area]].pos

    @cached_property
    def all_areas(self) -> tuple[str, ...]:
        return tuple(self.source.places[s.id].area for s in self.lot.spots)

    @cached_property
    def node_edges(self) -> tuple[str, ...]:
        """Every edge that arrives at a planner node (where the rerouter acts)."""
        return tuple(sorted(self.source.arrivals))

    def check_runnable(self) -> None:
        """The SUMO backend tells places apart by their parking areas: one place per area."""
        shared = [p for p in self.source.places.values() if p.index > 0]
        if shared:
            raise InputError(
                f"{self.source.spec.net.name}: parkingArea {shared[0].area} holds more than one"
                " place; the SUMO backend needs one place per parkingArea (one <space> each)"
            )


@dataclass(frozen=True)
class UserNetFiles:
    """The user's network files, and a generated rerouter for ``sumo-reroute``."""

    net: Path
    additional: str  # comma-separated, as SUMO's ``-a`` takes them
    rerouter: Path


def _rerouter_xml(netmap: UserNetMap) -> str:
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<additional>",
        f'    <rerouter id="parking" edges={quoteattr(" ".join(netmap.node_edges))} vTypes="ego">',
        '        <interval begin="0" end="1e9">',
    ]
    for area in netmap.all_areas:
        lines.append(f'            <parkingAreaReroute id={quoteattr(area)} visible="false"/>')
    lines += ["        </interval>", "    </rerouter>", "</additional>"]
    return "\n".join(lines) + "\n"


def user_net_files(netmap: UserNetMap) -> UserNetFiles:
    """The user's files, with the rerouter written (once) into a cache folder keyed by it."""
    spec = netmap.source.spec
    text = _rerouter_xml(netmap)
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    folder = Path(tempfile.gettempdir()) / "parksim-rerouters"
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{digest}.rerouter.add.xml"
    if not path.is_file():
        staging = folder / f".{digest}.{id(netmap)}.tmp"
        staging.write_text(text, encoding="utf-8")
        staging.replace(path)  # atomic: a concurrent writer writes the same text
    return UserNetFiles(spec.net, ",".join(str(a) for a in spec.additional), path)
