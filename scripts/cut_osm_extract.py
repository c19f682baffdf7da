"""Cut a small OSM XML extract around one ``amenity=parking`` area of a larger OSM file.

The extract keeps the lot polygon, every car road, footway-free building outline and
``entrance=*`` node that has a node within ``--margin`` metres of the lot's bounding box, and
complete ways (all their nodes), so netconvert sees the public road the lot's aisles meet.
Development tool only: it needs pyosmium (``pip install parksim[osm]``); importing a committed
extract with ``parksim import-osm`` does not.

    python scripts/cut_osm_extract.py Helsinki.osm.pbf 27558514 scenarios/osm/helsinki_27558514.osm
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import osmium

KEPT_WAY_KEYS = ("highway", "building", "amenity")
DROPPED_HIGHWAYS = {"footway", "path", "steps", "cycleway", "pedestrian", "bridleway", "corridor"}


def _lot_bbox(source: Path, way_id: int) -> tuple[float, float, float, float]:
    found: list[tuple[float, float]] = []

    class LotWay(osmium.SimpleHandler):
        def way(self, way):
            if way.id == way_id:
                found.extend((n.lon, n.lat) for n in way.nodes if n.location.valid())

    LotWay().apply_file(str(source), locations=True)
    if not found:
        raise SystemExit(f"{source}: no way {way_id}")
    lons, lats = zip(*found, strict=True)
    return min(lons), min(lats), max(lons), max(lats)


def _kept(tags) -> bool:
    if tags.get("amenity") == "parking" or "building" in tags:
        return True
    return "highway" in tags and tags.get("highway") not in DROPPED_HIGHWAYS


def cut(source: Path, way_id: int, target: Path, margin_m: float) -> None:
    """Write the extract around way ``way_id`` to ``target``."""
    west, south, east, north = _lot_bbox(source, way_id)
    dlat = margin_m / 111_320.0
    dlon = dlat / math.cos(math.radians((south + north) / 2))
    box = (west - dlon, south - dlat, east + dlon, north + dlat)

    def inside(loc) -> bool:
        return loc.valid() and box[0] <= loc.lon <= box[2] and box[1] <= loc.lat <= box[3]

    way_ids: set[int] = set()
    node_ids: set[int] = set()

    class Select(osmium.SimpleHandler):
        def node(self, node):
            if "entrance" in node.tags and inside(node.location):
                node_ids.add(node.id)

        def way(self, way):
            if _kept(way.tags) and any(inside(n.location) for n in way.nodes):
                way_ids.add(way.id)
                node_ids.update(n.ref for n in way.nodes)

    Select().apply_file(str(source), locations=True)

    class Write(osmium.SimpleHandler):
        def __init__(self, writer):
            super().__init__()
            self.writer = writer

        def node(self, node):
            if node.id in node_ids:
                self.writer.add_node(node)

        def way(self, way):
            if way.id in way_ids:
                self.writer.add_way(way)

    target.unlink(missing_ok=True)
    writer = osmium.SimpleWriter(str(target))
    try:
        Write(writer).apply_file(str(source))
    finally:
        writer.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source", type=Path, help="OSM file (.osm.pbf or .osm)")
    parser.add_argument("way", type=int, help="id of the amenity=parking way")
    parser.add_argument("target", type=Path, help="OSM XML file to write")
    parser.add_argument("--margin", type=float, default=60.0, help="metres around the lot")
    args = parser.parse_args()
    cut(args.source, args.way, args.target, args.margin)


if __name__ == "__main__":
    main()
