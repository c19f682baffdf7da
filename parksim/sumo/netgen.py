"""SUMO networks generated from a lot's layout (SPEC section 6).

Plain ``.nod.xml``/``.edg.xml`` go through ``netconvert`` to a ``.net.xml``; the parking areas
(``.add.xml``), the rerouter of the ``sumo-reroute`` baseline (``.rerouter.add.xml``) and a
``.sumocfg`` are written next to it, in ``sumo_nets/<scenario name>/``.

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
import re
import shutil
import subprocess
import tempfile
from dataclasses import asdict, dataclass
from functools import cached_property
from pathlib import Path
from xml.sax.saxutils import quoteattr

from parksim.lot import ENTRANCE, Lot, node_id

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

_NODE_EDGE = re.compile(r"^(r\d+c\d+)\.[nsew]$")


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
    """Graph <-> SUMO ids and SUMO geometry of one lot (pure: derived from the lot alone)."""

    lot: Lot

    # --- geometry ---------------------------------------------------------------------
    @cached_property
    def scale(self) -> tuple[float, float]:
        layout = self.lot.layout
        return (max(1.0, STALL_WIDTH / layout.col_gap), max(1.0, MIN_ROW_GAP / layout.row_gap))

    @property
    def segment_length(self) -> float:
        """Length of an aisle segment in SUMO (the shortest edges of the net)."""
        return self.lot.layout.col_gap * self.scale[0]

    def xy(self, nid: str) -> tuple[float, float]:
        """SUMO coordinates of a graph node (connectors: their junction on the connector lane)."""
        node = self.lot.nodes[nid]
        sx, sy = self.scale
        half = self.segment_length / 2
        cols = self.lot.columns
        y = -node.y * sy
        if nid == ENTRANCE:
            corner = self.xy(self.lot.entrance_corner)
            step = GATE_LENGTH if self.entrance_east else -GATE_LENGTH
            return (corner[0] + step, corner[1])
        if node.col == 1:
            return (self.lot.nodes[node_id(node.row, 2)].x * sx - half - END_MARGIN, y)
        if node.col == cols:
            return (self.lot.nodes[node_id(node.row, cols - 1)].x * sx + half + END_MARGIN, y)
        return (node.x * sx, y)

    def spot_xy(self, spot_id: str) -> tuple[float, float]:
        """Centre of a stall: beside its node, north (``u``) or south (``d``) of the aisle."""
        spot = self.spot(spot_id)
        x, y = self.xy(spot.node)
        offset = LANE_WIDTH + STALL_LENGTH / 2
        return (x, y + offset if spot.side == "u" else y - offset)

    @cached_property
    def entrance_east(self) -> bool:
        return self.lot.layout.entrance.endswith("right")

    # --- ids --------------------------------------------------------------------------
    @cached_property
    def _spots(self) -> dict:
        return {s.id: s for s in self.lot.spots}

    def spot(self, spot_id: str):
        return self._spots[spot_id]

    @staticmethod
    def node_of_edge(edge: str) -> str | None:
        """The graph node an edge arrives at; None for transit and internal edges."""
        if edge == "entrance":
            return ENTRANCE
        m = _NODE_EDGE.match(edge)
        return m[1] if m else None

    @staticmethod
    def boundary(row: int, k: int) -> str:
        """Junction between columns ``k`` and ``k+1`` of a row (the ends of aisle segments)."""
        return f"r{row}b{k}"

    def arrival_edge(self, prev: str, nid: str) -> str:
        """The SUMO edge whose entry is arriving at ``nid`` from ``prev``."""
        if prev == ENTRANCE:
            return f"{nid}.{'w' if self.entrance_east else 'e'}"
        a, b = self.lot.nodes[prev], self.lot.nodes[nid]
        if a.row == b.row:
            return f"{nid}.{'e' if b.col > a.col else 'w'}"
        return f"{nid}.{'s' if b.row > a.row else 'n'}"

    def move_edges(self, prev: str, nid: str) -> list[str]:
        """SUMO edges driven after the arrival edge of ``prev`` to arrive at ``nid``."""
        a = self.lot.nodes[prev]
        if a.kind == "connector" and self.lot.nodes[nid].row == a.row:
            return [f"{prev}-{nid}", self.arrival_edge(prev, nid)]
        return [self.arrival_edge(prev, nid)]

    def areas_of_spot(self, spot_id: str) -> tuple[str, str]:
        return tuple(f"{spot_id}.{h}" for h in HEADINGS)  # type: ignore[return-value]

    @staticmethod
    def spot_of_area(area: str) -> str:
        return area.split(".", 1)[0]

    @staticmethod
    def lane_of_area(area: str) -> str:
        spot, heading = area.split(".", 1)
        return f"{spot[:-1]}.{heading}_0"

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
        for r in range(1, lot.rows + 1):
            for c in (1, lot.columns):
                out.append((node_id(r, c), *self.xy(node_id(r, c))))
            for k in range(1, lot.columns):
                x = (
                    self.xy(node_id(r, k + 1))[0] - half
                    if k < lot.columns - 1
                    else (self.xy(node_id(r, k))[0] + half)
                )
                out.append((self.boundary(r, k), x, self.xy(node_id(r, 1))[1]))
        gx, gy = self.xy(ENTRANCE)
        out.append(("gate", gx, gy))
        out.append(
            ("outside", gx + (OUTSIDE_LENGTH if self.entrance_east else -OUTSIDE_LENGTH), gy)
        )
        return out

    def _edge_specs(self) -> list[tuple[str, str, str]]:
        """(edge id, from junction, to junction)."""
        lot = self.lot
        cols = lot.columns
        out: list[tuple[str, str, str]] = [("entrance", "outside", "gate")]
        corner = lot.entrance_corner
        out.append((self.arrival_edge(ENTRANCE, corner), "gate", corner))
        out += [("exit", corner, "gate"), ("leave", "gate", "outside")]
        for r in range(1, lot.rows + 1):
            for c in range(2, cols):
                west, east = self.boundary(r, c - 1), self.boundary(r, c)
                nid = node_id(r, c)
                out += [(f"{nid}.e", west, east), (f"{nid}.w", east, west)]
            left, right = node_id(r, 1), node_id(r, cols)
            first, last = self.boundary(r, 1), self.boundary(r, cols - 1)
            out += [
                (f"{left}.w", first, left),
                (f"{left}-{node_id(r, 2)}", left, first),
                (f"{right}.e", last, right),
                (f"{right}-{node_id(r, cols - 1)}", right, last),
            ]
            for c in (1, cols):
                nid = node_id(r, c)
                if r > 1:
                    out.append((f"{nid}.s", node_id(r - 1, c), nid))
                if r < lot.rows:
                    out.append((f"{nid}.n", node_id(r + 1, c), nid))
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


def _rerouter(netmap: NetMap) -> str:
    edges = " ".join(netmap.node_edges)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<additional>",
        f'    <rerouter id="parking" edges={quoteattr(edges)} vTypes="ego">',
        '        <interval begin="0" end="1e9">',
    ]
    for area in netmap.all_areas:
        lines.append(f'            <parkingAreaReroute id="{area}" visible="false"/>')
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
    files.rerouter.write_text(_rerouter(netmap), encoding="utf-8")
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


def build_all(
    scenarios_dir: str | Path = SCENARIOS_DIR, out_root: str | Path = NETS_DIR
) -> list[NetFiles]:
    """Regenerate the network of every scenario in ``scenarios_dir`` under ``out_root``.

    Each net is built in a temporary folder inside ``out_root`` and renamed into place, so a
    failed build leaves the old net; nothing outside ``out_root`` is touched.
    """
    from parksim.safety import scenario_folders, swap_into_place

    built = []
    for scenario, target in scenario_folders(scenarios_dir, out_root):
        staging = Path(tempfile.mkdtemp(prefix=f".{scenario.name}.building-", dir=out_root))
        staging.chmod(0o755)  # mkdtemp's folders are private; a net folder is not
        try:
            build_net(scenario.lot(), staging, scenario.name)
        except BaseException:
            shutil.rmtree(staging, ignore_errors=True)
            raise
        swap_into_place(staging, target)
        built.append(NetFiles(target, scenario.name))
    return built
