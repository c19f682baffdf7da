"""SUMO networks generated from a lot's layout (SPEC section 6).

Plain ``.nod.xml``/``.edg.xml`` go through ``netconvert`` to a ``.net.xml``; the parking areas
(``.add.xml``), the rerouter of the ``sumo-reroute`` baseline (``.rerouter.add.xml``) and a
``.sumocfg`` are written next to it, in ``sumo_nets/<scenario name>/``; ``parksim build-nets``
adds the demand of the scenario's seed-0 episode (``.rou.xml``, :mod:`parksim.sumo.export`), so
``sumo-gui -c`` shows the lot filling and the ego parking.

Id mapping (graph ids of :mod:`parksim.lot` -> SUMO ids):

- An aisle is two-way (the ego may enter it from either end), so every spot node ``r2c3`` is
  two SUMO edges, one per heading: ``r2c3.e`` and ``r2c3.w``, each the segment centred on the
  node (one ``col_gap`` long), in front of its spots. Entering either is arriving at ``r2c3``.
- A connector node ``r2c1`` is a SUMO junction of the same id. Arriving at it is entering an edge
  that ends there: ``r2c1.w`` (from the aisle; ``r2c8.e`` on the right side), ``r2c1.s`` (from
  ``r1c1``, heading down/south) or ``r2c1.n`` (from ``r3c1``, heading up/north).
- The ego departs on the edge ``entrance`` (graph node ``entrance``); it reaches the entrance
  corner by ``r3c8.w`` (bottom-right entrance) from the junction ``gate``. Background cars leave
  by ``exit`` and ``leave``.
- Transit edges, which arrive at no graph node: ``r2c1-r2c2`` (from a connector into its aisle),
  ``exit`` and ``leave``. Junctions between two aisle segments are ``r2b3`` (the boundary between
  columns 3 and 4).
- A spot ``r2c3u`` is two parking areas of capacity 1, one per heading, sharing the same
  ``<space>``: ``r2c3u.e`` on lane ``r2c3.e_0`` and ``r2c3u.w`` on ``r2c3.w_0``. The spot is
  taken when either holds a car; the controller and the traffic never let both hold one.
  (SUMO cannot reach a parking area from the opposite edge, eclipse-sumo/sumo#15917, hence two.)

Geometry: SUMO's y axis points up, so lot y (growing from row 1 downward) is negated and row 1 is
north. Spot sides: ``u`` is north of the aisle, ``d`` south. Scale rule: lot coordinates are
multiplied per axis by ``sx = max(1, STALL_WIDTH / col_gap)`` and
``sy = max(1, MIN_ROW_GAP / row_gap)``, so a lot in unit lengths (the paper's IV-A) gets
realistic stalls and aisles in SUMO while its ids and topology stay identical; lots already in
metres (IV-B, IV-C) are unchanged. The connector lanes sit ``END_MARGIN`` beyond the outer
segments (the junctions eat lane length), and the gate ``GATE_LENGTH`` beyond the corner.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import shutil
import subprocess
import tempfile
from dataclasses import asdict, dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING
from xml.sax.saxutils import quoteattr

from parksim.lot import Lot

if TYPE_CHECKING:
    from parksim.scenario import Scenario

LANE_WIDTH = 3.2  # m, one lane of a two-way aisle
STALL_WIDTH = 2.5  # m, the narrowest stall (along the aisle)
STALL_LENGTH = 5.0  # m, stall depth (across the aisle)
MIN_ROW_GAP = 19.0  # m, as the paper's IV-B lot: two lanes, a stall each side, and room for
# the connector junctions (shorter gaps leave connector edges shorter than 2 x v x dt)
END_MARGIN = 12.0  # m, from an aisle's outer segment to its connector lane
GATE_LENGTH = 12.0  # m, from the entrance corner to the gate
OUTSIDE_LENGTH = 20.0  # m, the road outside the gate, where cars enter and leave
EDGE_SPEED = 13.89  # m/s, the nets' speed limit; vehicles are capped by their own max speed
FORMAT = 1  # bump when the generated files change in form, so committed nets are rebuilt

NETS_DIR = Path(__file__).resolve().parents[2] / "sumo_nets"
SCENARIOS_DIR = Path(__file__).resolve().parents[2] / "scenarios"
HEADINGS = ("e", "w")  # the two headings of an aisle segment

GATE, OUTSIDE = "gate", "outside"  # junctions of the road beyond the entrance
EXIT_LINK = "exit"  # the edge from the exit node to the gate


def _unit(a, b) -> tuple[float, float]:
    """Unit vector from node ``a`` to node ``b``."""
    length = math.hypot(b.x - a.x, b.y - a.y)
    return ((b.x - a.x) / length, (b.y - a.y) / length)


def netconvert_binary() -> str:
    import sumolib

    return sumolib.checkBinary("netconvert")


@dataclass(frozen=True)
class NetFiles:
    """The files of one generated network."""

    directory: Path
    name: str

    def _file(self, suffix: str) -> Path:
        return self.directory / f"{self.name}{suffix}"

    @property
    def nodes(self) -> Path:
        return self._file(".nod.xml")

    @property
    def edges(self) -> Path:
        return self._file(".edg.xml")

    @property
    def net(self) -> Path:
        return self._file(".net.xml")

    @property
    def additional(self) -> Path:
        return self._file(".add.xml")

    @property
    def rerouter(self) -> Path:
        return self._file(".rerouter.add.xml")

    @property
    def config(self) -> Path:
        return self._file(".sumocfg")

    @property
    def manifest(self) -> Path:
        return self.directory / "layout.json"

    def all(self) -> tuple[Path, ...]:
        return (
            self.nodes,
            self.edges,
            self.net,
            self.additional,
            self.rerouter,
            self.config,
            self.manifest,
        )


@dataclass(frozen=True, eq=False)
class NetMap:
    """Graph <-> SUMO ids and SUMO geometry of one lot (pure: derived from the lot alone).

    Everything is read off the lot's aisles, junctions, connections, entrance and exit; the
    headings in edge ids (``e``/``w``/``n``/``s``) are the compass directions of the moves.
    """

    lot: Lot
    twins = True  # two parking areas per spot, one per heading
    entrance_edge = "entrance"
    leave_edge = "leave"
    exit_edges = (EXIT_LINK, "leave")  # the ways out through the gate

    def to_sumo(self, point: tuple[float, float]) -> tuple[float, float]:
        """A lot point in SUMO coordinates (the same scale as the nodes; y points up)."""
        sx, sy = self.scale
        return (point[0] * sx, -point[1] * sy)

    def passed(self, prev: str, nid: str) -> tuple[str, ...]:
        """Nodes passed between two arrivals without an edge of their own: none on a grid."""
        return ()

    def area_for(self, spot_id: str, edge: str) -> str:
        """The spot's area beside ``edge`` (the one of its heading)."""
        return f"{spot_id}.{edge.rsplit('.', 1)[1]}"

    # --- geometry ---------------------------------------------------------------------
    @cached_property
    def scale(self) -> tuple[float, float]:
        col_gap, row_gap = self._gaps
        return (max(1.0, STALL_WIDTH / col_gap), max(1.0, MIN_ROW_GAP / row_gap))

    @cached_property
    def _gaps(self) -> tuple[float, float]:
        """Node spacing along the aisles and between them, as the lot was declared."""
        layout = self.lot.layout
        return (layout.col_gap, layout.row_gap)  # type: ignore[attr-defined]

    @property
    def segment_length(self) -> float:
        """Length of an aisle segment in SUMO (the shortest edges of the net)."""
        return self._gaps[0] * self.scale[0]

    @cached_property
    def _end_of(self) -> dict[str, tuple[str, str]]:
        """Aisle end junction -> (its aisle's name, the interior node next to it)."""
        out: dict[str, tuple[str, str]] = {}
        for aisle in self.lot.aisles:
            out.setdefault(aisle.ends[0], (aisle.name, aisle.nodes[0]))
            out.setdefault(aisle.ends[1], (aisle.name, aisle.nodes[-1]))
        return out

    def xy(self, nid: str) -> tuple[float, float]:
        """SUMO coordinates of a graph node (aisle ends: their junction ``END_MARGIN`` beyond
        the aisle's outer segment; the entrance: the gate)."""
        lot = self.lot
        node = lot.nodes[nid]
        sx, sy = self.scale
        half = self.segment_length / 2
        if nid == lot.entrance.id:
            corner = self.xy(lot.entrance_corner)
            step = GATE_LENGTH if self.entrance_east else -GATE_LENGTH
            return (corner[0] + step, corner[1])
        if nid in self._end_of:
            inner = lot.nodes[self._end_of[nid][1]]
            ux, uy = _unit(inner, node)
            return (
                inner.x * sx + ux * half + ux * END_MARGIN,
                -inner.y * sy - uy * half - uy * END_MARGIN,
            )
        return (node.x * sx, -node.y * sy)

    def spot_xy(self, spot_id: str) -> tuple[float, float]:
        """Centre of a stall: beside its node, north (``u``) or south (``d``) of the aisle."""
        spot = self.spot(spot_id)
        x, y = self.xy(spot.node)
        offset = LANE_WIDTH + STALL_LENGTH / 2
        return (x, y + offset if spot.side == "u" else y - offset)

    @cached_property
    def entrance_east(self) -> bool:
        lot = self.lot
        return lot.nodes[lot.entrance.id].x > lot.nodes[lot.entrance_corner].x

    # --- ids --------------------------------------------------------------------------
    @cached_property
    def _spots(self) -> dict:
        return {s.id: s for s in self.lot.spots}

    def spot(self, spot_id: str):
        return self._spots[spot_id]

    @cached_property
    def _arrivals(self) -> dict[str, str]:
        """Edge id -> the graph node entering it arrives at."""
        out = {self.lot.entrance.id: self.lot.entrance.id}
        for a, nbrs in self.lot.neighbors.items():
            for b in nbrs:
                if self.lot.nodes[b].kind != "entrance":
                    out[self.arrival_edge(a, b)] = b
        return out

    def node_of_edge(self, edge: str) -> str | None:
        """The graph node an edge arrives at; None for transit and internal edges."""
        return self._arrivals.get(edge)

    @staticmethod
    def boundary(aisle: str, k: int) -> str:
        """Junction after the ``k``-th segment of an aisle (the ends of aisle segments)."""
        return f"{aisle}b{k}"

    def heading(self, a: str, b: str) -> str:
        """Compass heading of the move ``a`` -> ``b`` (lot y grows southward)."""
        na, nb = self.lot.nodes[a], self.lot.nodes[b]
        dx, dy = nb.x - na.x, nb.y - na.y
        if abs(dx) >= abs(dy):
            return "e" if dx > 0 else "w"
        return "s" if dy > 0 else "n"

    def arrival_edge(self, prev: str, nid: str) -> str:
        """The SUMO edge whose entry is arriving at ``nid`` from ``prev``."""
        return f"{nid}.{self.heading(prev, nid)}"

    def move_edges(self, prev: str, nid: str) -> list[str]:
        """SUMO edges driven after the arrival edge of ``prev`` to arrive at ``nid``."""
        lot = self.lot
        if lot.aisle_of(prev) is None and lot.aisle_of(nid) is not None:
            return [f"{prev}-{nid}", self.arrival_edge(prev, nid)]
        return [self.arrival_edge(prev, nid)]

    def areas_of_spot(self, spot_id: str) -> tuple[str, str]:
        return tuple(f"{spot_id}.{h}" for h in HEADINGS)  # type: ignore[return-value]

    @staticmethod
    def spot_of_area(area: str) -> str:
        return area.split(".", 1)[0]

    def lane_of_area(self, area: str) -> str:
        spot, heading = area.split(".", 1)
        return f"{self.spot(spot).node}.{heading}_0"

    def areas_on_edge(self, edge: str) -> tuple[str, ...]:
        """The parking areas beside an edge (empty unless it is an aisle segment)."""
        node = self.node_of_edge(edge)
        if node is None or self.lot.nodes[node].kind != "spot" or edge[-1] not in HEADINGS:
            return ()
        return tuple(f"{node}{side}.{edge[-1]}" for side in self.lot.nodes[node].sides)

    @cached_property
    def all_areas(self) -> tuple[str, ...]:
        return tuple(a for s in self.lot.spots for a in self.areas_of_spot(s.id))

    @cached_property
    def node_edges(self) -> tuple[str, ...]:
        """Every edge that arrives at a graph node (the ego's decision points)."""
        return tuple(e for e, *_ in self._edge_specs() if self.node_of_edge(e) is not None)

    @staticmethod
    def is_lefthand(area: str) -> bool:
        """Heading east, the north (``u``) side is on the left; heading west, the south side."""
        spot, heading = area.split(".", 1)
        return (heading == "e") == (spot[-1] == "u")

    # --- plain network ----------------------------------------------------------------
    def _junctions(self) -> list[tuple[str, float, float]]:
        lot = self.lot
        out = []
        half = self.segment_length / 2
        for aisle in lot.aisles:
            for end in aisle.ends:
                out.append((end, *self.xy(end)))
            span = aisle.span(0)
            for k in range(1, len(span)):
                x = (
                    self.xy(span[k])[0] - half
                    if k < len(span) - 2
                    else (self.xy(span[k - 1])[0] + half)
                )
                out.append((self.boundary(aisle.name, k), x, self.xy(aisle.ends[0])[1]))
        gx, gy = self.xy(lot.entrance.id)
        out.append((GATE, gx, gy))
        out.append((OUTSIDE, gx + (OUTSIDE_LENGTH if self.entrance_east else -OUTSIDE_LENGTH), gy))
        return out

    def _edge_specs(self) -> list[tuple[str, str, str]]:
        """(edge id, from junction, to junction)."""
        lot = self.lot
        entrance, corner = lot.entrance.id, lot.entrance_corner
        out: list[tuple[str, str, str]] = [(entrance, OUTSIDE, GATE)]
        out.append((self.arrival_edge(entrance, corner), GATE, corner))
        out += [(EXIT_LINK, lot.exit.node, GATE), (lot.exit.id, GATE, OUTSIDE)]
        for aisle in lot.aisles:
            span = aisle.span(0)
            for k in range(1, len(span) - 1):
                west, east = self.boundary(aisle.name, k), self.boundary(aisle.name, k + 1)
                nid = span[k]
                out += [(f"{nid}.e", west, east), (f"{nid}.w", east, west)]
            left, right = aisle.ends
            first, last = self.boundary(aisle.name, 1), self.boundary(aisle.name, len(span) - 1)
            out += [
                (self.arrival_edge(span[1], left), first, left),
                (f"{left}-{span[1]}", left, first),
                (self.arrival_edge(span[-2], right), last, right),
                (f"{right}-{span[-2]}", right, last),
            ]
            for end in aisle.ends:
                for prev in lot.predecessors[end]:
                    if lot.aisle_of(prev) is None and lot.nodes[prev].kind != "entrance":
                        out.append((self.arrival_edge(prev, end), prev, end))
        return out

    def plain_nodes(self) -> str:
        lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<nodes>"]
        for jid, x, y in self._junctions():
            lines.append(f'    <node id="{jid}" x="{x:.2f}" y="{y:.2f}" type="priority"/>')
        lines.append("</nodes>")
        return "\n".join(lines) + "\n"

    def plain_edges(self) -> str:
        lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<edges>"]
        for eid, a, b in self._edge_specs():
            lines.append(
                f'    <edge id="{eid}" from="{a}" to="{b}" numLanes="1" speed="{EDGE_SPEED}"'
                f' width="{LANE_WIDTH}"/>'
            )
        lines.append("</edges>")
        return "\n".join(lines) + "\n"


def _layout_key(lot: Lot) -> dict:
    layout = asdict(lot.layout)
    return {"format": FORMAT, "layout": json.loads(json.dumps(layout))}


def layout_digest(lot: Lot) -> str:
    return hashlib.sha256(json.dumps(_layout_key(lot), sort_keys=True).encode()).hexdigest()


def _strip_header(path: Path) -> None:
    """Drop the 'generated on <date>' comment (with absolute paths), so builds are reproducible."""
    text = path.read_text(encoding="utf-8")
    text = re.sub(r"<!-- generated on .*?-->\n*", "", text, count=1, flags=re.S)
    path.write_text(text, encoding="utf-8")


def _parking_areas(netmap: NetMap, net_path: Path) -> str:
    import sumolib

    net = sumolib.net.readNet(str(net_path))
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<additional>"]
    for spot in netmap.lot.spots:
        sx, sy = netmap.spot_xy(spot.id)
        angle = 0 if spot.side == "u" else 180
        for area in netmap.areas_of_spot(spot.id):
            lane_id = netmap.lane_of_area(area)
            lane = net.getLane(lane_id)
            lefthand = ' lefthand="true"' if netmap.is_lefthand(area) else ""
            lines.append(
                f'    <parkingArea id="{area}" lane="{lane_id}" startPos="0.00"'
                f' endPos="{lane.getLength():.2f}" roadsideCapacity="0"{lefthand}'
                f' width="{STALL_WIDTH}" length="{STALL_LENGTH}" friendlyPos="true">'
            )
            lines.append(f'        <space x="{sx:.2f}" y="{sy:.2f}" angle="{angle}"/>')
            lines.append("    </parkingArea>")
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


def rerouter_xml(netmap: NetMap, visible: bool = False) -> str:
    """The rerouter of the ``sumo-reroute`` baseline over every area; ``visible``: its
    occupancy is known from anywhere (a sign), not only once the vehicle is on its edge."""
    edges = " ".join(netmap.node_edges)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<additional>",
        f'    <rerouter id="parking" edges={quoteattr(edges)} vTypes="ego">',
        '        <interval begin="0" end="1e9">',
    ]
    for area in netmap.all_areas:
        lines.append(
            f"            <parkingAreaReroute id={quoteattr(area)}"
            f' visible="{str(visible).lower()}"/>'
        )
    lines += ["        </interval>", "    </rerouter>", "</additional>"]
    return "\n".join(lines) + "\n"


def _config(files: NetFiles) -> str:
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        "<configuration>\n"
        "    <input>\n"
        f'        <net-file value="{files.net.name}"/>\n'
        f'        <additional-files value="{files.additional.name}"/>\n'
        "    </input>\n"
        "    <processing>\n"
        '        <time-to-teleport value="-1"/>\n'
        "    </processing>\n"
        "</configuration>\n"
    )


def build_net(lot: Lot, directory: str | Path, name: str) -> NetFiles:
    """Generate every file of the lot's network into ``directory`` (created if needed)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    files = NetFiles(directory, name)
    netmap = NetMap(lot)
    files.nodes.write_text(netmap.plain_nodes(), encoding="utf-8")
    files.edges.write_text(netmap.plain_edges(), encoding="utf-8")
    cmd = [
        netconvert_binary(),
        "-n",
        files.nodes.name,
        "-e",
        files.edges.name,
        "-o",
        files.net.name,
        "--no-warnings",
        "true",
        "--default.junctions.radius",
        "4",
        "--offset.disable-normalization",
        "true",
        "--no-turnarounds",
        "true",
    ]
    done = subprocess.run(cmd, cwd=directory, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"netconvert failed for {name}: {done.stderr.strip()}")
    _strip_header(files.net)
    files.additional.write_text(_parking_areas(netmap, files.net), encoding="utf-8")
    files.rerouter.write_text(rerouter_xml(netmap), encoding="utf-8")
    files.config.write_text(_config(files), encoding="utf-8")
    key = _layout_key(lot) | {"digest": layout_digest(lot)}
    files.manifest.write_text(json.dumps(key, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    return files


def _is_current(files: NetFiles, lot: Lot) -> bool:
    if not all(p.is_file() for p in files.all()):
        return False
    try:
        return json.loads(files.manifest.read_text())["digest"] == layout_digest(lot)
    except (ValueError, KeyError):
        return False


def net_for(scenario) -> NetFiles:
    """The scenario's network: the committed one in ``sumo_nets/`` if it matches the layout,
    else one built on demand into a cache directory keyed by the layout."""
    lot = scenario.lot()
    committed = NetFiles(NETS_DIR / scenario.name, scenario.name)
    if _is_current(committed, lot):
        return committed
    cache = NetFiles(Path(tempfile.gettempdir()) / "parksim-nets" / layout_digest(lot)[:16], "lot")
    if not _is_current(cache, lot):
        staging = Path(tempfile.mkdtemp(prefix="parksim-net-"))
        build_net(lot, staging, "lot")
        cache.directory.parent.mkdir(parents=True, exist_ok=True)
        try:
            staging.rename(cache.directory)
        except OSError:  # another process built it first
            shutil.rmtree(staging, ignore_errors=True)
    return cache


def _scenario_folders(
    scenarios_dir: str | Path, out_root: str | Path
) -> list[tuple[Scenario, Path]]:
    """Every scenario of ``scenarios_dir`` with the folder its net goes to (``out_root/NAME``),
    all checked before anything is built: a folder of scenarios, plain and distinct names."""
    from parksim.safety import UnsafeInput, child_folder
    from parksim.scenario import ScenarioError, load_scenario

    folder = Path(scenarios_dir)
    if not folder.is_dir():
        raise ScenarioError(f"{folder}: no such folder of scenario files (--scenarios)")
    paths = sorted(folder.glob("*.toml"))
    if not paths:
        raise ScenarioError(f"{folder}: no scenario files (*.toml) in it (--scenarios)")
    root = Path(out_root)
    if root.exists() and not root.is_dir():
        raise ScenarioError(f"{root}: is a file, expected the output folder (--out)")
    root.mkdir(parents=True, exist_ok=True)
    out: list[tuple[Scenario, Path]] = []
    names: dict[str, Path] = {}
    for path in paths:
        scenario = load_scenario(path)
        try:
            target = child_folder(root, scenario.name)
        except UnsafeInput as err:
            raise ScenarioError(f"{path}: name: {err}") from None
        if scenario.name in names:
            raise ScenarioError(
                f"{path}: name: expected a name of its own, got {scenario.name!r} as"
                f" {names[scenario.name]} has"
            )
        names[scenario.name] = path
        out.append((scenario, target))
    return out


def build_all(
    scenarios_dir: str | Path = SCENARIOS_DIR, out_root: str | Path = NETS_DIR
) -> list[NetFiles]:
    """Regenerate the network of every scenario in ``scenarios_dir`` under ``out_root``
    (a scenario naming its own ``[network]`` has nothing to generate).

    Each net is built in a temporary folder inside ``out_root`` and renamed into place, so a
    failed build leaves the old net; nothing outside ``out_root`` is touched.
    """
    from parksim.safety import swap_into_place

    built = []
    for scenario, target in _scenario_folders(scenarios_dir, out_root):
        if scenario.network is not None:
            continue
        staging = Path(tempfile.mkdtemp(prefix=f".{scenario.name}.building-", dir=out_root))
        staging.chmod(0o755)  # mkdtemp's folders are private; a net folder is not
        try:
            build_net(scenario.lot(), staging, scenario.name)
            # something to look at in sumo-gui: the scenario's episode of seed 0 as a demand
            from parksim.sumo.export import export_episode

            export_episode(scenario, 0, staging, copy_net=False)
        except BaseException:
            shutil.rmtree(staging, ignore_errors=True)
            raise
        swap_into_place(staging, target)
        built.append(NetFiles(target, scenario.name))
    return built
