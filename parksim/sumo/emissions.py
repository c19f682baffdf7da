"""SUMO's emission classes, as SUMO itself lists them (``emissionsMap --iterate``).

The scenario key ``[episode] emission_class`` is checked against
:data:`parksim.emission_classes.EMISSION_CLASSES`, a list written by
``scripts/list_emission_classes.py`` from :func:`listed_by_sumo`; a test compares the two, so the
list is SUMO's, not a guess.
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from sumolib import checkBinary

MAX_FOLDERS = 32  # emissionsMap writes one folder per model; it names the next one it needs


def listed_by_sumo() -> tuple[str, ...]:
    """Every emission class the installed SUMO knows, ``MODEL/CLASS``, sorted."""
    binary = checkBinary("emissionsMap")
    with tempfile.TemporaryDirectory(prefix="parksim-emissions-") as tmp:
        root = Path(tmp)
        for _ in range(MAX_FOLDERS):
            done = subprocess.run(
                [binary, "--iterate", "--output", f"{root}/", "--v-max", "1", "--v-step", "1"]
                + ["--a-min", "0", "--a-max", "0", "--s-min", "0", "--s-max", "0"],
                capture_output=True,
                text=True,
                check=False,
            )
            if done.returncode == 0:
                break
            # "Could not open file 'ROOT/MODEL/CLASS.csv' for writing": make MODEL's folder
            missing = done.stderr.split("'")[1] if "'" in done.stderr else ""
            if not missing.startswith(str(root)):
                raise RuntimeError(f"emissionsMap failed: {done.stderr.strip()}")
            Path(missing).parent.mkdir(parents=True, exist_ok=True)
        else:
            raise RuntimeError("emissionsMap: more emission models than expected")
        return tuple(sorted(str(p.relative_to(root).with_suffix("")) for p in root.rglob("*.csv")))
