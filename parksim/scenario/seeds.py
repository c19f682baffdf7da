"""Seed lists ('A..B', 'N' or 'a,b,c'), lazy and bounded so that a typo cannot exhaust the
machine (the bounds: :data:`parksim.safety.MAX_SEEDS` seeds, each at most
:data:`parksim.safety.MAX_SEED`)."""

from __future__ import annotations

import re
from collections.abc import Sequence

from parksim.safety import bounded_seeds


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
    shown = text if len(text) <= 40 else text[:40] + "..."
    raise ValueError(f"expected 'A..B', a count 'N' or 'a,b,c', got {shown!r}")
