"""Write parksim/emission_classes.py: the emission classes the installed SUMO lists.

Run after a SUMO upgrade: ``python scripts/list_emission_classes.py``; the test
``tests/sumo/test_emission_class.py`` fails while the file and SUMO disagree.
"""

from __future__ import annotations

from pathlib import Path

from parksim.sumo import sumo_version
from parksim.sumo.emissions import listed_by_sumo

TARGET = Path(__file__).resolve().parents[1] / "parksim" / "emission_classes.py"


def module_text(classes: tuple[str, ...], version: str) -> str:
    names = "\n".join(f'    "{name}",' for name in classes)
    return f'''"""The emission classes SUMO {version} knows.

Written by scripts/list_emission_classes.py: ``MODEL/CLASS`` as SUMO's ``emissionClass``
attribute takes it, as SUMO's own ``emissionsMap --iterate`` lists them (a test compares the
list with the installed SUMO).
"""

DEFAULT_EMISSION_CLASS = "HBEFA4/PC_petrol_Euro-4"  # SUMO's default passenger car

EMISSION_CLASSES: tuple[str, ...] = (
{names}
)
'''


if __name__ == "__main__":
    TARGET.write_text(module_text(listed_by_sumo(), sumo_version()), encoding="utf-8")
    print(f"wrote {TARGET}")
