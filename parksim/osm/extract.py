"""What the import needs from the OSM XML itself: lots, parking aisles, entrances, buildings.

Geometry is not read here (polyconvert and netconvert project it); only ids and tags.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from parksim.osm.errors import OsmImportError


@dataclass(frozen=True)
class ParkingLot:
    """An ``amenity=parking`` way; ``capacity`` is the tagged number of places, if any."""

    way_id: str
    capacity: int | None
    name: str


@dataclass(frozen=True)
class OsmExtract:
    lots: tuple[ParkingLot, ...]
    aisle_way_ids: frozenset[str]
    entrance_node_ids: frozenset[str]
    building_way_ids: frozenset[str]


def _tags(element: ET.Element) -> dict[str, str]:
    return {tag.get("k", ""): tag.get("v", "") for tag in element.iter("tag")}


def _capacity(value: str | None) -> int | None:
    """The tagged capacity as a whole number; anything else (``"ca 40"``, ``"yes"``) is unknown."""
    if value is None or not value.strip().isdigit():
        return None
    return int(value.strip())


def _is_building_entrance(tags: dict[str, str]) -> bool:
    """An ``entrance=*`` node that is not a station's (``railway=subway_entrance`` and kin)."""
    return "entrance" in tags and "railway" not in tags and "public_transport" not in tags


def read_extract(path: Path) -> OsmExtract:
    """Read the ids and tags the import needs; refuse files that are not OSM XML or hold no lot."""
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as err:
        raise OsmImportError(f"{path}: not OSM XML ({err})") from None
    except OSError as err:
        raise OsmImportError(f"{path}: cannot read ({err.strerror})") from None
    if root.tag != "osm":
        raise OsmImportError(f"{path}: not OSM XML (root element <{root.tag}>, expected <osm>)")
    lots: list[ParkingLot] = []
    aisles: set[str] = set()
    buildings: set[str] = set()
    for way in root.iter("way"):
        tags = _tags(way)
        way_id = way.get("id", "")
        if tags.get("amenity") == "parking":
            lots.append(ParkingLot(way_id, _capacity(tags.get("capacity")), tags.get("name", "")))
        if tags.get("highway") == "service" and tags.get("service") == "parking_aisle":
            aisles.add(way_id)
        if "building" in tags:
            buildings.add(way_id)
    entrances = frozenset(
        node.get("id", "") for node in root.iter("node") if _is_building_entrance(_tags(node))
    )
    if not lots:
        raise OsmImportError(f"{path}: no amenity=parking area (closed way) in the extract")
    if not aisles:
        raise OsmImportError(f"{path}: no parking aisle (highway=service + service=parking_aisle)")
    return OsmExtract(tuple(lots), frozenset(aisles), entrances, frozenset(buildings))
