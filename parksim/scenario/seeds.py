"""Seed lists ('A..B', 'N' or 'a,b,c'), bounded so that a typo cannot exhaust the machine."""

from __future__ import annotations

import re

MAX_SEEDS = 100_000  # with five strategies 500,000 episodes: about a day of work on one core
MAX_SEED = 2**63 - 1  # what numpy's seed sequence takes without complaint
_MAX_DIGITS = 19


def _seed(text: str) -> int:
    if len(text) > _MAX_DIGITS or int(text) > MAX_SEED:
        raise ValueError(f"expected seeds below 2**63, got {text[:24]}{'...' * (len(text) > 24)}")
    return int(text)


def _count(n: int, shown: object) -> range:
    if n < 1:
        raise ValueError(f"expected a positive count, got {shown}")
    if n > MAX_SEEDS:
        raise ValueError(f"expected at most {MAX_SEEDS} seeds, got {shown}")
    return range(n)


def seed_range(text: str | int) -> range | list[int]:
    """The seeds of 'A..B' (inclusive), 'N' (0..N-1) or 'a,b,c', without building a list."""
    if isinstance(text, int) and not isinstance(text, bool):
        return _count(text, text)
    text = str(text).strip()
    if m := re.fullmatch(r"(\d+)\s*\.\.\s*(\d+)", text):
        a, b = _seed(m[1]), _seed(m[2])
        if b < a:
            raise ValueError(f"expected A..B with A <= B, got {text!r}")
        if b - a + 1 > MAX_SEEDS:
            raise ValueError(f"expected at most {MAX_SEEDS} seeds, got {text!r}")
        return range(a, b + 1)
    if re.fullmatch(r"\d+", text):
        if len(text) > _MAX_DIGITS:
            raise ValueError(f"expected at most {MAX_SEEDS} seeds, got {text[:24]}...")
        return _count(int(text), repr(text))
    if re.fullmatch(r"\d+(\s*,\s*\d+)*", text):
        seeds = [_seed(s.strip()) for s in text.split(",")]
        if len(seeds) > MAX_SEEDS:
            raise ValueError(f"expected at most {MAX_SEEDS} seeds, got {len(seeds)}")
        return seeds
    shown = text if len(text) <= 40 else text[:40] + "..."
    raise ValueError(f"expected 'A..B', a count 'N' or 'a,b,c', got {shown!r}")


def parse_seeds(text: str | int) -> list[int]:
    """'A..B' (inclusive), 'N' (0..N-1), or 'a,b,c'."""
    return list(seed_range(text))
