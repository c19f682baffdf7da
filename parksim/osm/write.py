"""The files an import writes: the parking-area additional file and the scenario TOML."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

from parksim.osm.stalls import Point, Stall, StallSize

ATTRIBUTION = "Map data (c) OpenStreetMap contributors, ODbL 1.0 (openstreetmap.org/copyright)"


def additional_xml(stalls: Sequence[Stall], size: StallSize) -> str:
    """One ``parkingArea`` of capacity 1 per stall, its place an explicit ``<space>``."""
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f"<!-- {ATTRIBUTION} -->",
        "<additional>",
    ]
    for s in stalls:
        lefthand = ' lefthand="true"' if s.lefthand else ""
        lines += [
            f"    <parkingArea id={quoteattr(s.place_id)} lane={quoteattr(s.lane_id)}"
            f' startPos="{s.start_pos:.2f}" endPos="{s.end_pos:.2f}" roadsideCapacity="0"'
            f' width="{size.width:g}" length="{size.depth:g}"{lefthand}>',
            f'        <space x="{s.x:.2f}" y="{s.y:.2f}" angle="{s.angle:.1f}"/>',
            '        <param key="osm.lot" value=' + quoteattr(s.lot_way_id) + "/>",
            "    </parkingArea>",
        ]
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class ScenarioFacts:
    name: str
    source: str
    n_places: int
    entrance: str
    exit: str
    door: Point


def _toml_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def scenario_toml(facts: ScenarioFacts) -> str:
    """A scenario in the style of ``scenarios/default.toml``, its lot the imported network.

    Traffic scales with the lot: 0.6 arrivals per place and hour, as the default lot's 180 for
    300 places.
    """
    arrivals = max(6.0, round(0.6 * facts.n_places, 1))
    x, y = facts.door
    return f"""# Imported from OpenStreetMap ({facts.source}) by `parksim import-osm`.
# {ATTRIBUTION}
# {facts.n_places} places, one parkingArea with one <space> each, in {facts.name}.add.xml.
name = {_toml_string(facts.name)}
description = {_toml_string(f"OpenStreetMap lot from {facts.source}, {facts.n_places} places")}

[network]
net = {_toml_string(f"{facts.name}.net.xml")}
additional = [{_toml_string(f"{facts.name}.add.xml")}]
entrance = {_toml_string(facts.entrance)}
exit = {_toml_string(facts.exit)}
door = [{x:.2f}, {y:.2f}]

[costs]
edge_cost = "euclidean"
w_running = 1.0
w_terminal = 10.0

[occupancy]
mode = "random"
free_fraction = 0.15

[planner]
strategy = "guarded"
solver = "exact"

[episode]
patience_s = 120.0
speed_mps = 4.0

[traffic]
arrivals_per_hour = {arrivals}
stay_mean_s = 1200.0
spot_choice = "door"
door_scale_m = 40.0
warmup_s = 60.0
"""
