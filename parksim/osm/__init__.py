"""Real lots from OpenStreetMap: ``parksim import-osm`` turns an OSM XML extract into a SUMO lot.

The network comes from netconvert, the lot outline, buildings and entrances from polyconvert
(both project with the same net, so every coordinate is a network coordinate), the stalls from
:mod:`parksim.osm.stalls`, the gates and the door from :mod:`parksim.osm.gates`.
"""

from parksim.osm.errors import OsmImportError
from parksim.osm.importer import ImportResult, import_osm

__all__ = ["ImportResult", "OsmImportError", "import_osm"]
