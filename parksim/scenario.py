"""Scenario files (TOML): every key, its type, default and meaning, in one place (:data:`SCHEMA`).

``parksim keys`` prints this table. A scenario is validated as it is read; each problem raises
:class:`ScenarioError` with one message of the form ``FILE: section.key: expected X, got Y``.
"""

from __future__ import annotations

import difflib
import hashlib
import math
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from parksim.costs import RUNNING_TERMS, TERMINAL_TERMS, CostModel, CostSettings, build_costs
from parksim.errors import InputError
from parksim.information import InformationSettings
from parksim.lot import CORNERS, Layout, LayoutError, Lot, build_lot, corner_node
from parksim.lot.grid import NODE_ID as _NODE
from parksim.lot.grid import ROW_KEY as _ROW
from parksim.planners import SOLVERS, PlannerSettings, strategy_names
from parksim.planners.base import PlanContext
from parksim.safety import UnsafeInput, bounded_seeds, check_name, decode_text, load_toml

# Bounds that keep a lot buildable in well under a second (100 x 1000 nodes takes about 0.6 s).
MAX_ROWS = 100
MAX_COLUMNS = 1000


class ScenarioError(InputError):
    """A scenario (or decision state) that cannot be used; the message says why and where."""


@dataclass(frozen=True)
class Key:
    kind: str  # int | float | str | bool | list[float] | list[str] | point | table
    default: Any
    doc: str
    choices: tuple[str, ...] = ()
    minimum: float | None = None
    maximum: float | None = None
    required: bool = False
    positive: bool = False  # the number must be > 0 (not only >= minimum)

    def expected(self) -> str:
        """What a value of this key must be, in words (for error messages)."""
        noun = {
            "int": "an integer",
            "float": "a number",
            "str": "a string",
            "bool": "true or false",
            "list[str]": "a list of strings",
            "list[float]": "a list of numbers",
            "point": "a node id, a corner or [x, y]",
            "table": "a table",
        }[self.kind]
        bounds = []
        if self.positive:
            bounds.append("> 0")
        elif self.minimum is not None:
            bounds.append(f">= {self.minimum:g}")
        if self.maximum is not None:
            bounds.append(f"<= {self.maximum:g}")
        if self.choices:
            return f"one of {', '.join(self.choices)}"
        return f"{noun} {' and '.join(bounds)}".strip()


SCHEMA: dict[str, dict[str, Key]] = {
    "": {
        "name": Key("str", None, "Scenario name (defaults to the file name)."),
        "description": Key("str", "", "Free text."),
    },
    "layout": {
        "rows": Key(
            "int",
            None,
            "Number of aisles R (the paper's horizontal lanes).",
            minimum=1,
            maximum=MAX_ROWS,
            required=True,
        ),
        "columns": Key(
            "int",
            None,
            "Nodes per aisle C: two connector columns plus C-2 spot columns.",
            minimum=3,
            maximum=MAX_COLUMNS,
            required=True,
        ),
        "row_gap": Key(
            "float", 1.0, "Distance between aisles (m or unit).", minimum=0, positive=True
        ),
        "col_gap": Key(
            "float",
            1.0,
            "Distance between nodes along an aisle (m or unit).",
            minimum=0,
            positive=True,
        ),
        "entrance": Key(
            "str", "bottom-right", "Corner of the lot where the entrance is.", choices=CORNERS
        ),
        "door": Key(
            "point",
            "r1c1",
            "The front door: a node id ('r1c1'), a corner of the lot ('top-left', ...), or [x, y].",
        ),
        "spots_per_node": Key(
            "int", 2, "Spots at each spot node (one per side).", minimum=0, maximum=2
        ),
        "sides": Key(
            "table",
            {},
            "Per node or row ('r2c3' or 'r1'): the spot sides it has,"
            " 'ud', 'u' (towards row 1), 'd' or ''.",
        ),
        "points": Key("table", {}, "Named points of interest, name = [x, y] (for costs.target)."),
    },
    "costs": {
        "edge_cost": Key("str", "unit", "Running cost of an edge.", choices=tuple(RUNNING_TERMS)),
        "terminal": Key(
            "str", "distance", "Terminal cost of a spot's node.", choices=tuple(TERMINAL_TERMS)
        ),
        "target": Key("str", "door", "What the terminal cost measures to: 'door' or a point."),
        "w_running": Key("float", 1.0, "Weight w_r of the running cost.", minimum=0),
        "w_terminal": Key("float", 10.0, "Weight w_t of the terminal cost.", minimum=0),
    },
    "occupancy": {
        "mode": Key(
            "str",
            "random",
            "'fixed' (the spots listed in free), 'random', or 'exhaustive' (seed i is the i-th"
            " set of free_count free spots: seeds 0..C(N, k)-1 run every one once).",
            choices=("fixed", "random", "exhaustive"),
        ),
        "free": Key(
            "list[str]",
            [],
            "fixed: free spots, as spot ids ('r2c3u') or node ids"
            " (one free spot there; list a node twice for two).",
        ),
        "free_count": Key("int", None, "random, exhaustive: number of free spots.", minimum=0),
        "free_fraction": Key(
            "float", None, "random: fraction of spots free.", minimum=0, maximum=1
        ),
    },
    "planner": {
        "strategy": Key("str", "guarded", "Default strategy.", choices=strategy_names()),
        "solver": Key("str", "exact", "Game solver.", choices=SOLVERS),
        "sample_actions": Key("int", 1000, "sampled: cap on |A_v|.", minimum=1),
        "sample_arrangements": Key("int", 1000, "sampled: cap on |A_p|.", minimum=1),
        "secure_max_actions": Key(
            "int",
            720,
            "exact secure lists A_v up to this size, else"
            " samples it (decision marked approximate).",
            minimum=1,
        ),
        "enumerate_max_arrangements": Key(
            "int", 2_000_000, "enumerate: refuse larger A_p.", minimum=1
        ),
        "enumerate_max_actions": Key(
            "int", 5040, "enumerate: refuse larger A_v (5040 = 7! traversals).", minimum=1
        ),
    },
    "episode": {
        "max_cycles": Key(
            "int", 5000, "Decision cycles before an episode ends as timeout.", minimum=1
        ),
        "patience_s": Key(
            "float",
            120.0,
            "How long the ego waits (at the gate or after a lap)"
            " for a spot before it gives up (no_spot).",
            minimum=0,
        ),
        "speed_mps": Key(
            "float",
            4.0,
            "Ego speed in the lot (graph backend's clock; SUMO's max speed).",
            minimum=0,
            positive=True,
        ),
        "wall_limit_s": Key(
            "float",
            600.0,
            "Sweeps: wall-clock seconds an episode may take before it is stopped and recorded"
            " as an error row (a hung planner or simulation); 0: no limit.",
            minimum=0,
        ),
    },
    "traffic": {
        "arrivals_per_hour": Key(
            "float", 0.0, "SUMO: Poisson rate of background arrivals.", minimum=0
        ),
        "stay_mean_s": Key(
            "float", 900.0, "SUMO: mean parking time of background cars.", minimum=0
        ),
        "stay_distribution": Key(
            "str",
            "exponential",
            "SUMO: parking-time distribution.",
            choices=("exponential", "lognormal", "fixed"),
        ),
        "stay_sigma": Key("float", 0.5, "SUMO: sigma of the lognormal parking time.", minimum=0),
        "spot_choice": Key(
            "str",
            "uniform",
            "SUMO: how a background car picks a free spot.",
            choices=("uniform", "door"),
        ),
        "door_scale_m": Key(
            "float",
            30.0,
            "SUMO: 'door' choice weight exp(-distance/scale).",
            minimum=0,
            positive=True,
        ),
        "warmup_s": Key("float", 60.0, "SUMO: simulated time before the ego enters.", minimum=0),
        "step_length": Key(
            "float",
            0.5,
            "SUMO: simulation step (s); halved as needed so that the shortest edge is at least"
            " 2 x speed x step long.",
            minimum=0,
            positive=True,
        ),
    },
    "sweep": {
        "strategies": Key(
            "list[str]",
            ["guarded", "secure", "prudent", "meek", "oracle"],
            "Strategies compared (same occupancy per seed).",
        ),
        "seeds": Key(
            "str",
            "0..49",
            "Seeds: 'A..B' (inclusive) or a count 'N' (0..N-1); at most 100,000 seeds, each"
            " below 2**63.",
        ),
        "occupancy": Key(
            "list[float]",
            [],
            "Occupied fractions to sweep, each as a random occupancy; empty or absent: the"
            " scenario's own [occupancy], recorded as its realised fraction 1 - free/n_spots.",
        ),
        "backend": Key("str", "graph", "graph or sumo.", choices=("graph", "sumo")),
        "workers": Key("int", 1, "Local worker processes.", minimum=1),
    },
}


@dataclass(frozen=True)
class OccupancySpec:
    mode: str = "random"
    free: tuple[str, ...] = ()
    free_count: int | None = None
    free_fraction: float | None = None


@dataclass(frozen=True)
class EpisodeSettings:
    max_cycles: int = 5000
    patience_s: float = 120.0
    speed_mps: float = 4.0
    wall_limit_s: float = 600.0  # sweeps: a longer episode becomes an error row


@dataclass(frozen=True)
class TrafficSettings:
    arrivals_per_hour: float = 0.0
    stay_mean_s: float = 900.0
    stay_distribution: str = "exponential"
    stay_sigma: float = 0.5
    spot_choice: str = "uniform"
    door_scale_m: float = 30.0
    warmup_s: float = 60.0
    step_length: float = 0.5


@dataclass(frozen=True)
class SweepSpec:
    strategies: tuple[str, ...] = ("guarded", "secure", "prudent", "meek", "oracle")
    seeds: str = "0..49"
    occupancy: tuple[float, ...] = ()  # empty: the scenario's own [occupancy]
    backend: str = "graph"
    workers: int = 1


@dataclass(frozen=True)
class Scenario:
    name: str
    source: str  # the file it came from (or "<inline>")
    layout: Layout
    costs: CostSettings
    occupancy: OccupancySpec
    strategy: str
    planner: PlannerSettings
    episode: EpisodeSettings
    traffic: TrafficSettings
    sweep: SweepSpec
    digest: str  # sha256 of the scenario's content, recorded with every result
    description: str = ""
    raw: Mapping[str, Any] = field(default_factory=dict, repr=False)
    information: InformationSettings = InformationSettings()  # the searchers' view

    def lot(self) -> Lot:
        return _lot_for(self.layout)

    def context(self, solver: str | None = None) -> PlanContext:
        lot = self.lot()
        settings = self.planner if solver is None else _replace_solver(self.planner, solver)
        return PlanContext(lot, _costs_for(lot, self.costs), settings, self.information)

    def with_information(self, information: InformationSettings) -> Scenario:
        """The same scenario, the searchers told what ``information`` says."""
        from dataclasses import replace

        return replace(self, information=information)

    def with_occupancy(self, occupied_fraction: float) -> Scenario:
        """The same scenario with a random occupancy of the given occupied fraction."""
        from dataclasses import replace

        spec = OccupancySpec(mode="random", free_fraction=round(1.0 - occupied_fraction, 12))
        return replace(self, occupancy=spec)


@lru_cache(maxsize=256)
def _lot_for(layout: Layout) -> Lot:
    """One lot per layout, so planners' per-lot caches are shared across episodes."""
    return build_lot(layout)


@lru_cache(maxsize=256)
def _costs_for(lot: Lot, settings: CostSettings) -> CostModel:
    return build_costs(lot, settings)


def _replace_solver(settings: PlannerSettings, solver: str) -> PlannerSettings:
    from dataclasses import replace

    if solver not in SOLVERS:
        raise ScenarioError(f"solver: expected one of {', '.join(SOLVERS)}, got {solver!r}")
    return replace(settings, solver=solver)


# --- reading and validation --------------------------------------------------------------
# Every message has the form "FILE: section.key: expected X, got Y".
SIDE_VALUES = ("ud", "du", "u", "d", "")


def _where(source: str, section: str, key: str) -> str:
    return f"{source}: {section + '.' if section else ''}{key}"


def _fail(source: str, section: str, key: str, expected: str, got: Any) -> ScenarioError:
    shown = got if isinstance(got, _Shown) else repr(got)
    return ScenarioError(f"{_where(source, section, key)}: expected {expected}, got {shown}")


class _Shown(str):
    """Text that an error message shows as it is (not repr'd)."""


def _check(source: str, section: str, key: str, spec: Key, value: Any) -> Any:
    def fail(expected: str | None = None) -> ScenarioError:
        return _fail(source, section, key, expected or spec.expected(), value)

    def number(v: Any, integer: bool) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise fail()
        if integer and not isinstance(v, int):
            raise fail()
        if not math.isfinite(v):
            raise fail(f"a finite {spec.expected().removeprefix('a ')}")
        if spec.minimum is not None and v < spec.minimum:
            raise fail()
        if spec.positive and v <= 0:
            raise fail()
        if spec.maximum is not None and v > spec.maximum:
            raise fail()
        return v

    kind = spec.kind
    if kind == "int":
        return int(number(value, True))
    if kind == "float":
        return float(number(value, False))
    if kind == "str":
        if not isinstance(value, str):
            choices = f" (one of {', '.join(spec.choices)})" if spec.choices else ""
            raise fail("a string" + choices)
        if spec.choices and value not in spec.choices:
            raise fail()
        return value
    if kind == "list[str]":
        if (
            isinstance(value, str)
            or not isinstance(value, list)
            or not all(isinstance(v, str) for v in value)
        ):
            raise fail()
        return tuple(value)
    if kind == "list[float]":  # may be empty (sweep.occupancy: the scenario's own)
        if not isinstance(value, list):
            raise fail()
        return tuple(float(number(v, False)) for v in value)
    if kind == "point":
        if isinstance(value, str):
            return value
        if (
            isinstance(value, list)
            and len(value) == 2
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
            and all(math.isfinite(v) for v in value)
        ):
            return (float(value[0]), float(value[1]))
        raise fail()
    if kind == "table":
        if not isinstance(value, dict):
            raise fail()
        return value
    raise AssertionError(kind)


def _unknown_key(source: str, section: str, key: str, known: set[str]) -> ScenarioError:
    close = difflib.get_close_matches(key, sorted(known), n=1)
    hint = f"; did you mean {close[0]}?" if close else ""
    table = f"[{section}]" if section else "the top level"
    return ScenarioError(
        f"{_where(source, section, key)}: expected a key of {table} ({', '.join(sorted(known))}),"
        f" got an unknown key{hint}"
    )


def _section(source: str, data: Mapping[str, Any], name: str) -> dict[str, Any]:
    schema = SCHEMA[name]
    raw = data if name == "" else data.get(name, {})
    if not isinstance(raw, dict):
        raise _fail(source, "", name, "a table", raw)
    known = set(schema) | (set(SCHEMA) - {""} if name == "" else set())
    unknown = sorted(set(raw) - known, key=str)
    if unknown:
        raise _unknown_key(source, name, str(unknown[0]), known)
    out = {}
    for key, spec in schema.items():
        if key in raw:
            out[key] = _check(source, name, key, spec, raw[key])
        elif spec.required:
            raise ScenarioError(
                f"{_where(source, name, key)}: expected {spec.expected()} ({spec.doc.rstrip('.')}),"
                f" got nothing (the key is missing)"
            )
        else:
            out[key] = spec.default
    return out


def _layout(source: str, raw: dict[str, Any]) -> Layout:
    rows, cols = raw["rows"], raw["columns"]
    door = raw["door"]
    if isinstance(door, str):
        if door in CORNERS:
            door = corner_node(door, rows, cols)
        m = _NODE.match(door)
        if not m or not (1 <= int(m[1]) <= rows and 1 <= int(m[2]) <= cols):
            raise _fail(
                source,
                "layout",
                "door",
                f"a node id of the {rows}x{cols} lot (r1c1..r{rows}c{cols}), a corner"
                f" ({', '.join(CORNERS)}) or [x, y]",
                raw["door"],
            )
        door = ((int(m[2]) - 1) * raw["col_gap"], (int(m[1]) - 1) * raw["row_gap"])
    else:
        width, depth = (cols - 1) * raw["col_gap"], (rows - 1) * raw["row_gap"]
        margin = max(raw["col_gap"], raw["row_gap"]) * 10
        if not (-margin <= door[0] <= width + margin and -margin <= door[1] <= depth + margin):
            raise _fail(
                source,
                "layout",
                "door",
                f"a point near the lot (x in [{-margin:g}, {width + margin:g}],"
                f" y in [{-margin:g}, {depth + margin:g}])",
                _Shown(list(door)),
            )
    sides = {}
    for key, value in raw["sides"].items():
        where = f"sides.{key}"
        m_node, m_row = _NODE.match(key), _ROW.match(key)
        if not (
            (m_node and 1 <= int(m_node[1]) <= rows and 2 <= int(m_node[2]) <= cols - 1)
            or (m_row and 1 <= int(m_row[1]) <= rows)
        ):
            raise _fail(
                source,
                "layout",
                where,
                f"a spot node (r1c2..r{rows}c{cols - 1}) or a row (r1..r{rows}) of the"
                f" {rows}x{cols} lot as the key",
                _Shown(repr(key)),
            )
        if isinstance(value, int) and not isinstance(value, bool) and value in (0, 1, 2):
            value = {0: "", 1: "u", 2: "ud"}[value]
        if not isinstance(value, str) or value not in SIDE_VALUES:
            raise _fail(source, "layout", where, "'ud', 'u', 'd', '' or a count 0..2", value)
        sides[key] = value
    points = {}
    for name, value in raw["points"].items():
        point = _check(source, "layout.points", name, Key("point", None, ""), value)
        if isinstance(point, str):
            raise _fail(source, "layout.points", name, "[x, y]", value)
        points[name] = point
    try:
        layout = Layout(
            rows=rows,
            columns=cols,
            row_gap=raw["row_gap"],
            col_gap=raw["col_gap"],
            entrance=raw["entrance"],
            door=door,
            spots_per_node=raw["spots_per_node"],
            sides=tuple(sorted(sides.items())),
            points=tuple(sorted(points.items())),
        )
        lot = _lot_for(layout)
    except LayoutError as err:  # the checks above should leave nothing for these
        raise ScenarioError(f"{source}: {err}") from None
    if lot.n_spots == 0:
        raise ScenarioError(
            f"{source}: layout: expected a lot with at least one spot, got none"
            f" (spots_per_node = {raw['spots_per_node']}"
            + (", and layout.sides adds none)" if sides else ")")
        )
    return layout


def _occupancy(source: str, raw: dict[str, Any], lot: Lot) -> OccupancySpec:
    spec = OccupancySpec(raw["mode"], raw["free"], raw["free_count"], raw["free_fraction"])
    if spec.mode == "fixed":
        for key in ("free_count", "free_fraction"):
            if raw[key] is not None:
                raise _fail(
                    source,
                    "occupancy",
                    key,
                    "no free_count or free_fraction with mode = 'fixed' (list the spots in"
                    " occupancy.free)",
                    raw[key],
                )
        resolve_free_spots(lot, spec.free, source)
    else:
        if spec.free:
            raise _fail(
                source,
                "occupancy",
                "free",
                f"no list with mode = {spec.mode!r} (set mode = 'fixed' to list the free spots)",
                list(spec.free),
            )
        if spec.free_count is not None and spec.free_fraction is not None:
            raise ScenarioError(
                f"{source}: occupancy: expected free_count or free_fraction, got both"
                f" ({spec.free_count} and {spec.free_fraction})"
            )
        if spec.free_count is not None and spec.free_count > lot.n_spots:
            raise _fail(
                source,
                "occupancy",
                "free_count",
                f"at most {lot.n_spots} (the spots the lot holds)",
                spec.free_count,
            )
        if spec.mode == "exhaustive":
            _check_exhaustive(source, spec, lot)
        elif spec.free_count is None and spec.free_fraction is None:
            spec = OccupancySpec("random", (), None, 0.2)
    return spec


def _check_exhaustive(source: str, spec: OccupancySpec, lot: Lot) -> None:
    """Exhaustive mode: a free_count, and no more arrangements than the stated limit."""
    import math

    from parksim.occupancy import MAX_ARRANGEMENTS

    if spec.free_count is None:
        raise _fail(
            source,
            "occupancy",
            "free_count",
            "a count with mode = 'exhaustive' (free_fraction is for mode = 'random')",
            _Shown("nothing"),
        )
    count = math.comb(lot.n_spots, spec.free_count)
    if count > MAX_ARRANGEMENTS:
        raise _fail(
            source,
            "occupancy",
            "free_count",
            f"at most {MAX_ARRANGEMENTS:,} arrangements with mode = 'exhaustive'"
            f" (C({lot.n_spots}, {spec.free_count}) = {count:,})",
            spec.free_count,
        )


def resolve_free_spots(
    lot: Lot, free: tuple[str, ...], source: str = "<occupancy>"
) -> frozenset[str]:
    """Spot ids of a fixed occupancy; a node id names its next spot not yet listed."""
    spots = {s.id for s in lot.spots}
    chosen: dict[str, None] = {}  # insertion-ordered set: O(1) membership, O(n) load
    listed: dict[str, int] = {}
    for item in free:
        listed[item] = listed.get(item, 0) + 1
        if item in spots:
            if item in chosen:
                raise _fail(
                    source,
                    "occupancy",
                    "free",
                    f"spot {item} at most once",
                    _Shown(
                        f"it {listed[item]} times" if listed[item] > 1 else "it again via its node"
                    ),
                )
            chosen[item] = None
        elif item in lot.nodes and lot.nodes[item].kind == "spot" and lot.capacity(item) > 0:
            left = [f"{item}{s}" for s in lot.nodes[item].sides if f"{item}{s}" not in chosen]
            if not left:
                raise _fail(
                    source,
                    "occupancy",
                    "free",
                    f"node {item} at most {lot.capacity(item)} time(s) (the spots it holds,"
                    " with its spot ids listed)",
                    _Shown(f"it {listed[item]} times"),
                )
            chosen[left[0]] = None
        else:
            first = lot.spot_nodes[0]
            raise _fail(
                source,
                "occupancy",
                "free",
                f"spot ids or spot nodes of the lot (e.g. {lot.spots[0].id} or {first})",
                item,
            )
    return frozenset(chosen)


def parse_scenario(data: Mapping[str, Any], source: str = "<inline>", digest: str = "") -> Scenario:
    """Build a scenario from parsed TOML (or JSON) data, validating every key."""
    if not isinstance(data, Mapping):
        raise ScenarioError(f"{source}: expected a table of sections, got {type(data).__name__}")
    top = _section(source, data, "")
    if "layout" not in data:
        raise ScenarioError(
            f"{source}: layout: expected a [layout] table (with rows and columns), got nothing"
            " (the table is missing)"
        )
    for name in SCHEMA:
        if name:
            _section(source, data, name)  # unknown keys and types, before anything is built
    layout = _layout(source, _section(source, data, "layout"))
    lot = _lot_for(layout)
    costs_raw = _section(source, data, "costs")
    points = dict(layout.points)
    if costs_raw["target"] != "door" and costs_raw["target"] not in points:
        raise _fail(
            source,
            "costs",
            "target",
            "'door' or one of the layout's points ("
            + (", ".join(points) if points else "none declared in [layout.points]")
            + ")",
            costs_raw["target"],
        )
    costs = CostSettings(**costs_raw)
    try:
        build_costs(lot, costs)
    except ValueError as err:
        raise ScenarioError(f"{source}: {err}") from None
    planner_raw = _section(source, data, "planner")
    strategy = planner_raw.pop("strategy")
    sweep_raw = _section(source, data, "sweep")
    known_strategies = strategy_names()
    for s in sweep_raw["strategies"]:
        if s not in known_strategies:
            expected = f"strategies from {', '.join(known_strategies)}"
            raise _fail(source, "sweep", "strategies", expected, s)
    for occ in sweep_raw["occupancy"]:
        if not 0 <= occ <= 1:
            raise _fail(source, "sweep", "occupancy", "occupied fractions in [0, 1]", occ)
    try:
        parse_seeds(sweep_raw["seeds"])
    except ValueError as err:
        raise ScenarioError(f"{source}: sweep.seeds: {err}") from None
    if not digest:
        digest = hashlib.sha256(repr(sorted(_flatten(data))).encode()).hexdigest()
    if top["name"] is not None:  # it becomes a folder name (sumo_nets/NAME): a plain name
        try:
            check_name(top["name"])
        except UnsafeInput as err:
            raise ScenarioError(f"{source}: name: {err}") from None
    return Scenario(
        name=top["name"] or Path(source).stem,
        source=source,
        layout=layout,
        costs=costs,
        occupancy=_occupancy(source, _section(source, data, "occupancy"), lot),
        strategy=strategy,
        planner=PlannerSettings(**planner_raw),
        episode=EpisodeSettings(**_section(source, data, "episode")),
        traffic=TrafficSettings(**_section(source, data, "traffic")),
        sweep=SweepSpec(
            strategies=sweep_raw["strategies"],
            seeds=sweep_raw["seeds"],
            occupancy=sweep_raw["occupancy"],
            backend=sweep_raw["backend"],
            workers=sweep_raw["workers"],
        ),
        digest=digest,
        description=top["description"],
        raw=data,
    )


def _flatten(data: Any, prefix: str = "") -> list[tuple[str, str]]:
    if isinstance(data, Mapping):
        out = []
        for k, v in data.items():
            out.extend(_flatten(v, f"{prefix}.{k}" if prefix else str(k)))
        return out
    return [(prefix, repr(data))]


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file."""
    path = Path(path)
    if not path.exists():
        raise ScenarioError(f"{path}: no such scenario file")
    if path.is_dir():
        raise ScenarioError(f"{path}: is a directory, expected a scenario file (.toml)")
    try:
        content = path.read_bytes()
    except OSError as err:
        raise ScenarioError(f"{path}: cannot read the scenario file ({err.strerror})") from None
    try:
        data = load_toml(decode_text(content, str(path)), str(path))
    except UnsafeInput as err:  # not UTF-8, malformed, nested too deeply, huge integers
        raise ScenarioError(str(err)) from None
    return parse_scenario(data, str(path), hashlib.sha256(content).hexdigest())


def parse_seeds(text: str | int) -> Sequence[int]:
    """'A..B' (inclusive), 'N' (0..N-1), or 'a,b,c': a lazy range, bounded (see
    :func:`parksim.safety.bounded_seeds`), so a huge range costs nothing to check."""
    if isinstance(text, int) and not isinstance(text, bool):
        if text < 1:
            raise ValueError(f"expected a positive count, got {text}")
        return bounded_seeds(range(text), text)
    text = str(text).strip()
    if m := re.fullmatch(r"(\d{1,40})\s*\.\.\s*(\d{1,40})", text):
        a, b = int(m[1]), int(m[2])
        if b < a:
            raise ValueError(f"expected A..B with A <= B, got {text!r}")
        return bounded_seeds(range(a, b + 1), text)
    if re.fullmatch(r"\d{1,40}", text):
        n = int(text)
        if n < 1:
            raise ValueError(f"expected a positive count, got {text!r}")
        return bounded_seeds(range(n), text)
    if re.fullmatch(r"\d{1,40}(\s*,\s*\d{1,40})*", text):
        return bounded_seeds([int(s) for s in text.split(",")], text)
    raise ValueError(f"expected 'A..B', a count 'N' or 'a,b,c', got {text!r}")


def keys_table() -> str:
    """The schema as a readable table (``parksim keys``)."""
    lines = []
    for section, keys in SCHEMA.items():
        lines.append(f"[{section}]" if section else "(top level)")
        for key, spec in keys.items():
            default = "required" if spec.required else f"default {spec.default!r}"
            ruled = spec.kind in ("int", "float") or spec.choices
            rule = f" Must be {spec.expected()}." if ruled else ""
            lines.append(f"  {key:<28} {spec.kind:<11} {default}. {spec.doc}{rule}")
        lines.append("")
    return "\n".join(lines)


Validator = Callable[[Any], Any]
