"""The one error the import raises for input it cannot use (the CLI prints it as one line)."""

from parksim.errors import InputError


class OsmImportError(InputError):
    """An OSM extract, an option or an output folder the import cannot use."""
