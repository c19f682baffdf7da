"""A population of searching vehicles, as a scenario declares it (``[searchers]``)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from parksim.errors import InputError

MIX_TOLERANCE = 1e-6  # shares must sum to 1 within this
BACKGROUND_HEURISTICS = ("meek",)  # how background drivers that are not informed search


def mix_label(mix: tuple[tuple[str, float], ...]) -> str:
    """The mix as one stable text, e.g. ``guarded=0.2 prudent=0.8`` (the episode key)."""
    return " ".join(f"{name}={share:g}" for name, share in mix)


def normal_mix(
    mix: dict[str, float] | tuple[tuple[str, float], ...],
) -> tuple[tuple[str, float], ...]:
    """The mix as (strategy, share) pairs in a fixed order (by name), zero shares dropped;
    an :class:`InputError` when a share is negative or the shares do not sum to 1."""
    pairs = dict(mix).items()
    for name, share in pairs:
        if not isinstance(share, int | float) or not math.isfinite(share) or share < 0:
            raise InputError(f"searchers.mix: the share of {name!r} must be a number >= 0")
    total = sum(share for _, share in pairs)
    if abs(total - 1.0) > MIX_TOLERANCE:
        raise InputError(f"searchers.mix: the shares sum to {total:g}, not 1")
    return tuple(sorted((name, float(share)) for name, share in pairs if share > 0))


@dataclass(frozen=True)
class SearcherSettings:
    """Searching vehicles entering the lot, each with a strategy drawn from ``mix``.

    ``arrivals_per_hour``: the Poisson rate of searching arrivals over ``duration_s`` (after
    the warm-up); ``mix``: (strategy, share) pairs summing to 1; ``informed_share``: the share
    of *background* arrivals that know where a free spot is (a reservation or an app), the rest
    search as ``background`` says (``meek``: take the first free spot met).
    """

    arrivals_per_hour: float
    mix: tuple[tuple[str, float], ...]
    duration_s: float = 3600.0
    informed_share: float = 0.0
    background: str = "meek"

    @property
    def label(self) -> str:
        return mix_label(self.mix)

    @property
    def strategies(self) -> tuple[str, ...]:
        return tuple(name for name, _ in self.mix)
