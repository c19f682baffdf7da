"""The SUMO side of a lot read from a user's network (:mod:`parksim.lot.sumo_net`).

:class:`UserNetMap` answers what :class:`~parksim.sumo.netgen.NetMap` answers for a generated
grid (planner node <-> SUMO edge and lane position, places <-> parking areas, entrance and exit
edges), from the reader's :class:`~parksim.lot.sumo_net.SumoLot`. As on the grid, the planner's
nodes are positions along the edges (a place where SUMO stops a car for it, a junction at the
end of the lane that leads to it), and the searching car arrives at a node by its odometer.

:func:`user_net_files` names the user's files as they are, except where a ``parkingArea``
holds several places: that file is rewritten with the area split into areas of one place each
(``<area>#k``), so that a car can be sent to one place. The rewritten files and the rerouter of
the ``sumo-reroute`` baseline (which names the areas) are generated into a cache folder of
their own, never beside the user's files.
"""

from __future__ import annotations

import hashlib
import os
import stat
import subprocess
import tempfile
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from xml.sax.saxutils import quoteattr

from parksim.errors import InputError
from parksim.lot import Lot, Spot
from parksim.lot.sumo_net import Place, SumoLot

LOAD_TIMEOUT_S = 300.0  # loading a network SUMO takes longer for is refused


@dataclass(frozen=True, eq=False)
class UserNetMap:
    """Graph <-> SUMO ids and lane positions of a lot read from a SUMO network."""

    source: SumoLot
    twins = False  # one parking area per place (no twin areas to mirror)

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
    def shortest_edge(self) -> float:
        """The shortest edge with planner nodes: SUMO may skip an edge shorter than a step's
        drive (SUMO_NOTES gotcha 2), and ``sumo-reroute``'s car senses by the edges it is on."""
        lengths = self.source.edge_lengths
        return min(lengths[e] for e in self.source.edge_nodes)

    def to_sumo(self, point: tuple[float, float]) -> tuple[float, float]:
        """Lot coordinates are the network's own."""
        return (float(point[0]), float(point[1]))

    # --- positions --------------------------------------------------------------------
    def edge_nodes(self, edge: str) -> tuple[tuple[str, float], ...]:
        """The planner nodes along ``edge`` in driving order, with their lane positions."""
        return self.source.edge_nodes.get(edge, ())

    def position(self, nid: str, edge: str) -> float:
        """The lane position of a planner node on ``edge`` (the entrance: its edge's end)."""
        if nid == self.lot.entrance.id and edge == self.entrance_edge:
            return self.source.edge_lengths[edge]
        for node, pos in self.edge_nodes(edge):
            if node == nid:
                return pos
        raise KeyError(f"{nid} is not on {edge}")

    def move_length(self, here: str, nxt: str, edge: str, ahead: list[str]) -> float:
        """What SUMO drives from ``here`` on ``edge`` through the edges ``ahead`` to ``nxt``:
        exact, with the internal lane of each junction crossed (the planner's length of the
        move takes the mean over the lanes leading in)."""
        if not ahead:
            return self.position(nxt, edge) - self.position(here, edge)
        lengths, gaps = self.source.edge_lengths, self.source.gaps
        run = lengths[edge] - self.position(here, edge)
        for before, after in zip([edge, *ahead], ahead, strict=False):
            run += gaps[(before, after)]
        run += sum(lengths[e] for e in ahead[:-1])
        return run + self.position(nxt, ahead[-1])

    def move_edges(self, prev: str, nid: str) -> list[str]:
        """SUMO edges to drive after the one holding ``prev`` to arrive at ``nid``."""
        return list(self.source.move_edges[(prev, nid)])

    # --- ids --------------------------------------------------------------------------
    @cached_property
    def _spots(self) -> dict[str, Spot]:
        return {s.id: s for s in self.lot.spots}

    def spot(self, spot_id: str) -> Spot:
        return self._spots[spot_id]

    def spot_xy(self, spot_id: str) -> tuple[float, float]:
        place = self.source.places[spot_id]
        return (place.x, place.y)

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
        """Where on its lane a car stops in the area."""
        return self.source.places[self._spot_of_area[area]].pos

    @cached_property
    def all_areas(self) -> tuple[str, ...]:
        return tuple(self.source.places[s.id].area for s in self.lot.spots)

    @cached_property
    def node_edges(self) -> tuple[str, ...]:
        """Every edge that holds a planner node (where the rerouter acts)."""
        return tuple(sorted(self.source.edge_nodes))


@dataclass(frozen=True)
class UserNetFiles:
    """The user's network files (rewritten where areas are split), and a generated rerouter
    for ``sumo-reroute``."""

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


def _split_areas(path: Path, places: list[Place]) -> str:
    """The additional file at ``path`` with each area of several places split into areas of
    one place each (its attributes kept, its stretch of the lane and its own ``<space>``)."""
    import xml.etree.ElementTree as ET

    tree = ET.parse(path)
    root = tree.getroot()
    by_source: dict[str, list[Place]] = {}
    for place in places:
        by_source.setdefault(place.source, []).append(place)
    for index, element in reversed(list(enumerate(root))):
        if element.tag != "parkingArea" or element.get("id") not in by_source:
            continue
        root.remove(element)
        ordered = sorted(
            by_source[element.get("id", "")], key=lambda p: int(p.area.rsplit("#", 1)[1])
        )
        for offset, place in enumerate(ordered):
            one = ET.Element("parkingArea", dict(element.attrib))
            one.set("id", place.area)
            one.set("startPos", f"{place.start:.3f}")
            one.set("endPos", f"{place.pos:.3f}")
            if not place.space:
                one.set("roadsideCapacity", "1")
            else:
                one.set("roadsideCapacity", "0")
                space = ET.SubElement(one, "space", {"x": f"{place.x:.3f}", "y": f"{place.y:.3f}"})
                if place.angle is not None:
                    space.set("angle", f"{place.angle:g}")
            for child in element:
                if child.tag != "space":
                    one.append(child)
            one.tail = element.tail
            root.insert(index + offset, one)
    return ET.tostring(root, encoding="unicode") + "\n"


def _cached(folder: Path, name: str, text: str) -> Path:
    """Write ``text`` into ``folder`` under a name keyed by it, unless a file there already
    holds exactly it (atomic: a concurrent writer writes the same text)."""
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    path = folder / f"{digest}.{name}"
    try:
        if path.is_file() and not path.is_symlink() and path.read_text(encoding="utf-8") == text:
            return path
        staging = folder / f".{digest}.{os.getpid()}.tmp"
        staging.write_text(text, encoding="utf-8")
        staging.replace(path)
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"{path}: cannot write a generated SUMO file there ({err})") from None
    return path


def cache_folder() -> Path:
    """This user's private folder for generated SUMO files (refused if anyone else could
    write there, or if it is a link: SUMO loads what it holds)."""
    folder = Path(tempfile.gettempdir()) / f"parksim-user-nets-{os.getuid()}"
    if "," in str(folder):
        raise InputError(
            f"{folder}: SUMO takes no ',' in a file's path; set TMPDIR to a folder without one"
        )
    try:
        folder.mkdir(mode=0o700, exist_ok=True)
        info = folder.lstat()
    except OSError as err:
        raise InputError(f"{folder}: cannot keep generated SUMO files there ({err})") from None
    if (
        not stat.S_ISDIR(info.st_mode)
        or info.st_uid != os.getuid()
        or info.st_mode & (stat.S_IWGRP | stat.S_IWOTH)
    ):
        raise InputError(
            f"{folder}: not a folder only this user can write; parksim keeps the SUMO files it"
            " generates for a network there (remove it and run again)"
        )
    return folder


def user_net_files(netmap: UserNetMap) -> UserNetFiles:
    """The user's files (those with areas to split rewritten into a cache folder), and the
    rerouter, written there too."""
    spec = netmap.source.spec
    folder = cache_folder()
    split = [p for p in netmap.source.places.values() if p.split]
    additional = []
    for path in spec.additional:
        names = _areas_in(path)
        mine = [p for p in split if p.source in names]
        if mine:
            text = _split_areas(path, mine)
            additional.append(_cached(folder, path.name, text))
        else:
            additional.append(path)
    rerouter = _cached(folder, "rerouter.add.xml", _rerouter_xml(netmap))
    return UserNetFiles(spec.net, ",".join(str(a) for a in additional), rerouter)


def _areas_in(path: Path) -> set[str]:
    import sumolib

    return {str(a.id) for a in sumolib.xml.parse(str(path), "parkingArea")}


def _sumo_binary() -> str:
    import sumolib

    return sumolib.checkBinary("sumo")


@lru_cache(maxsize=64)
def _load_problem(net: Path, additional: str, stamp: tuple) -> str | None:
    """SUMO's first error on loading the files (None: they load). ``stamp`` keys the cache to
    the files' sizes and times."""
    result = subprocess.run(
        [_sumo_binary(), "-n", str(net), "-a", additional, "--begin", "0", "--end", "0"]
        + ["--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true"],
        capture_output=True,
        text=True,
        timeout=LOAD_TIMEOUT_S,
    )
    if result.returncode == 0:
        return None
    lines = [line.strip() for line in result.stderr.splitlines() if line.strip()]
    errors = [line for line in lines if line.startswith("Error:")] or lines or ["(no message)"]
    return errors[0].removeprefix("Error:").strip()


def check_loads(netmap: UserNetMap) -> None:
    """Refuse a network SUMO itself will not load (whatever the reader let through), with
    SUMO's own first error, before any episode starts."""
    files = user_net_files(netmap)
    paths = [files.net, *(Path(a) for a in files.additional.split(","))]
    stamp = tuple((str(p), p.stat().st_size, p.stat().st_mtime_ns) for p in paths)
    try:
        problem = _load_problem(files.net, files.additional, stamp)
    except subprocess.TimeoutExpired:
        problem = f"it took over {LOAD_TIMEOUT_S:g} s to load"
    if problem is not None:
        raise InputError(f"{netmap.source.spec.net.name}: SUMO does not load it: {problem}")
