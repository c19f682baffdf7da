"""The declared rectangular layout of the paper (SPEC sections 1 and 9) and its checks.

:mod:`parksim.lot.grid` builds a :class:`Layout` into a :class:`parksim.lot.model.Lot`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from parksim.errors import InputError

CORNERS = ("bottom-right", "bottom-left", "top-right", "top-left")


class LayoutError(InputError):
    """A layout that cannot be built into a lot (the message names the problem)."""


@dataclass(frozen=True)
class Layout:
    """Everything needed to build a lot; distances in metres (or unit lengths)."""

    rows: int
    columns: int
    row_gap: float = 1.0
    col_gap: float = 1.0
    entrance: str = "bottom-right"
    door: tuple[float, float] | None = None  # None: at r1c1 (top left)
    spots_per_node: int = 2
    # Overrides: key is a node id ("r2c3") or a row ("r1"); value is the spot sides it has:
    # "ud" (two), "u" or "d" (one, against a wall), "" (none).
    sides: tuple[tuple[str, str], ...] = ()
    points: tuple[tuple[str, tuple[float, float]], ...] = ()  # extra points of interest

    def __post_init__(self) -> None:
        if self.rows < 1:
            raise LayoutError(f"layout.rows must be at least 1 (got {self.rows})")
        if self.columns < 3:
            raise LayoutError(
                f"layout.columns must be at least 3: two connector columns and one of spots"
                f" (got {self.columns})"
            )
        for name in ("row_gap", "col_gap"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise LayoutError(f"layout.{name} must be a positive number (got {value!r})")
        if self.entrance not in CORNERS:
            raise LayoutError(
                f"layout.entrance must be one of {', '.join(CORNERS)} (got {self.entrance!r})"
            )
        if self.spots_per_node not in (0, 1, 2):
            raise LayoutError(
                f"layout.spots_per_node must be 0, 1 or 2 (got {self.spots_per_node})"
            )
        for key, value in self.sides:
            if value not in ("ud", "du", "u", "d", ""):
                raise LayoutError(
                    f"layout.sides.{key} must be one of 'ud', 'u', 'd', '' (got {value!r})"
                )
