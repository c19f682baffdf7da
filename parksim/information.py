"""What the searcher is told, given the truth: its counter reading and the spots it senses.

The truth (the lot's occupancy, its true counter) is never touched here; these models only
shape the searcher's view of it, at the one place each backend reads the counter and senses
spots for a searcher.

Counter models (``counter``):

- ``exact`` (the paper): the true free-spot count, as read.
- ``off``: no counter; the reading is the lot's capacity (the one thing the car knows), so a
  strategy that takes the reading as exact sees the vacuous bound "every unseen spot may be free".
- ``noisy``: each reading is the truth plus a fresh error, normal with sd ``noise_spots``,
  rounded; drawn from the searcher's own information stream (seeded, reproducible).
- ``delayed``: the display refreshes every ``period_s`` seconds of the searcher's time; a read
  shows the value of the last refresh (a refresh takes the counter at the first read after each
  ``period_s`` boundary). On the graph backend a searcher's time is the metres it drove over the
  scenario's speed, as everywhere on that backend.
- ``biased``: a drifting counter, the truth plus ``bias_spots`` plus ``drift_per_hour`` spots per
  hour of the searcher's time (real barrier counts drift, and exceed capacity).

Every reading but ``exact`` is clipped to [the free spots sensed in this lap, the capacity]
before a planner gets it (``exact`` is the truth as today, unclipped).

Sensing models (``sensing``): ``adjacent`` (the paper: the spots of the node the car is at),
``range`` (also the ``range_nodes`` nodes ahead along the aisle), ``aisle`` (the whole aisle,
on entering it). What is sensed ahead goes into the knowledge's ``seen`` for nodes not yet
visited; the counter bookkeeping (``n_a``, ``n_u``) counts visited nodes only, so a strategy that
does not look at those entries plans as with ``adjacent`` sensing.

A *level* names one model in a word: ``exact``, ``off``, ``noisy:SD``, ``delayed:T``,
``biased:B`` (or ``biased:B/H``, B spots plus H per hour), ``range:K``, ``aisle``, and a counter
and a sensing level joined by ``+`` (``noisy:5+aisle``); the part not named is the default.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from parksim.errors import InputError
from parksim.knobs import check_fields, knob
from parksim.streams import INFORMATION_STREAM

COUNTER_MODES = ("exact", "off", "noisy", "delayed", "biased")
SENSING_MODES = ("adjacent", "range", "aisle")
# Every level's number stays within this (spots, seconds, nodes): far beyond any lot, and small
# enough to print without an exponent, so a level's label reads back as the same level.
MAX_LEVEL_VALUE = 1_000_000
MIN_PERIOD_S = 1e-6  # the finest period a level names (its label keeps six decimals)
DEFAULT_LEVEL = "exact"


class InformationError(InputError):
    """An information level or setting that cannot be used (the message says which)."""


@dataclass(frozen=True)
class InformationSettings:
    """The searchers' view: a counter model and a sensing model (defaults: the paper).

    The scenario's ``[information]`` section. Each key applies to its own model only
    (``noise_spots`` to ``noisy``, ``period_s`` to ``delayed``, ``bias_spots`` and
    ``drift_per_hour`` to ``biased``, ``range_nodes`` to ``range``); the others ignore it.
    """

    counter: str = knob(
        "str",
        "exact",
        "What the lot's counter shows a searcher: exact (the paper), off (no counter: the"
        " capacity), noisy, delayed or biased.",
        choices=COUNTER_MODES,
    )
    noise_spots: float = knob(
        "float",
        0.0,
        "noisy: sd of each reading's normal error, in spots (rounded; the searcher's own stream).",
        minimum=0,
        maximum=MAX_LEVEL_VALUE,
    )
    period_s: float = knob(
        "float",
        60.0,
        "delayed: seconds of the searcher's time between refreshes of the display.",
        minimum=MIN_PERIOD_S,
        maximum=MAX_LEVEL_VALUE,
    )
    bias_spots: float = knob(
        "float",
        0.0,
        "biased: the reading's offset at entry, in spots (rounded).",
        minimum=-MAX_LEVEL_VALUE,
        maximum=MAX_LEVEL_VALUE,
    )
    drift_per_hour: float = knob(
        "float",
        0.0,
        "biased: how much the offset grows per hour of the searcher's time, in spots.",
        minimum=-MAX_LEVEL_VALUE,
        maximum=MAX_LEVEL_VALUE,
    )
    sensing: str = knob(
        "str",
        "adjacent",
        "Which spots a searcher senses: adjacent (the node it is at: the paper), range (also"
        " range_nodes nodes ahead along the aisle) or aisle (the whole aisle on entering it).",
        choices=SENSING_MODES,
    )
    range_nodes: int = knob(
        "int",
        1,
        "range: nodes sensed ahead along the aisle.",
        minimum=1,
        maximum=MAX_LEVEL_VALUE,
    )

    def __post_init__(self) -> None:
        check_fields(self, "information", InformationError)

    @property
    def counter_known(self) -> bool:
        return self.counter != "off"

    @property
    def level(self) -> str:
        """The level's name (``exact`` for the defaults): what a sweep keys and records."""
        parts = []
        if self.counter == "noisy":
            parts.append(f"noisy:{_plain(self.noise_spots)}")
        elif self.counter == "delayed":
            parts.append(f"delayed:{_plain(self.period_s)}")
        elif self.counter == "biased":
            drift = f"/{_plain(self.drift_per_hour)}" if self.drift_per_hour else ""
            parts.append(f"biased:{_plain(self.bias_spots)}{drift}")
        elif self.counter == "off":
            parts.append("off")
        if self.sensing == "range":
            parts.append(f"range:{self.range_nodes}")
        elif self.sensing == "aisle":
            parts.append("aisle")
        return "+".join(parts) or DEFAULT_LEVEL


def _plain(value: float) -> str:
    """A number as a label writes it: no exponent (its '+' would split the level)."""
    return f"{value:.6f}".rstrip("0").rstrip(".")


def _number(level: str, text: str, what: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InformationError(f"--information: {level!r}: expected {what}, got {text!r}") from None
    if not math.isfinite(value):
        raise InformationError(f"--information: {level!r}: expected {what}, got {text!r}")
    return value


def parse_level(text: str) -> InformationSettings:
    """``noisy:5+aisle`` -> its settings; one line naming the problem otherwise."""
    if not isinstance(text, str) or not text.strip():
        raise InformationError(
            f"--information: expected a level like exact, off, noisy:5, aisle; got {text!r}"
        )
    fields: dict[str, object] = {}
    for part in text.strip().split("+"):
        name, _, arg = part.strip().partition(":")
        if name in ("exact", "off", "adjacent", "aisle") and arg:
            raise InformationError(f"--information: {part!r}: {name} takes no value")
        if name in ("noisy", "delayed", "biased", "range") and not arg:
            raise InformationError(f"--information: {part!r}: expected {name}:VALUE")
        if name in COUNTER_MODES:
            if "counter" in fields:
                raise InformationError(f"--information: {text!r}: expected one counter model")
            fields["counter"] = name
        elif name in SENSING_MODES:
            if "sensing" in fields:
                raise InformationError(f"--information: {text!r}: expected one sensing model")
            fields["sensing"] = name
        else:
            choices = "exact, off, noisy:SD, delayed:T, biased:B, range:K, aisle"
            raise InformationError(f"--information: expected levels from {choices}; got {part!r}")
        if name == "noisy":
            fields["noise_spots"] = _number(part, arg, "a spread in spots >= 0")
        elif name == "delayed":
            fields["period_s"] = _number(part, arg, f"a period in seconds >= {MIN_PERIOD_S:g}")
        elif name == "biased":
            bias, slash, drift = arg.partition("/")
            fields["bias_spots"] = _number(part, bias, "a bias in spots")
            if slash:  # "biased:5/" names a drift and gives none
                fields["drift_per_hour"] = _number(part, drift, "a drift in spots per hour")
        elif name == "range":
            k = _number(part, arg, "a whole number of nodes >= 1")
            if k != int(k):
                raise InformationError(
                    f"--information: {part!r}: expected a whole number of nodes >= 1, got {arg!r}"
                )
            fields["range_nodes"] = int(k)
    try:
        return InformationSettings(**fields)  # type: ignore[arg-type]
    except InformationError as err:
        raise InformationError(f"--information: {text!r}: {str(err).split(': ', 1)[1]}") from None


def parse_levels(text: str) -> tuple[InformationSettings, ...]:
    """A comma-separated list of levels, each once, in the order given."""
    parts = [p.strip() for p in str(text).split(",") if p.strip()]
    if not parts:
        raise InformationError("--information: expected at least one level")
    out: dict[str, InformationSettings] = {}
    for part in parts:
        settings = parse_level(part)
        out.setdefault(settings.level, settings)
    return tuple(out.values())


def information_rng(seed: int, index: int) -> np.random.Generator:
    """The k-th searcher's own stream for its counter's noise."""
    return np.random.default_rng([int(seed), INFORMATION_STREAM, int(index)])


class CounterReader:
    """One searcher's counter display: the truth in, the reading it shows out."""

    def __init__(
        self, settings: InformationSettings, capacity: int, rng: np.random.Generator | None
    ) -> None:
        self.settings, self.capacity, self.rng = settings, capacity, rng
        self._shown: int | None = None
        self._refreshed_at = 0.0

    def read(self, truth: int, now_s: float, seen_free: int = 0) -> int:
        """The reading at the searcher's time ``now_s`` (s), given the true counter."""
        s = self.settings
        if s.counter == "exact":
            return truth
        if s.counter == "off":
            value = self.capacity
        elif s.counter == "noisy":
            if self.rng is None:
                raise ValueError("a noisy counter needs the searcher's information stream")
            value = truth + round(float(self.rng.normal(0.0, s.noise_spots)))
        elif s.counter == "delayed":
            due = self._shown is None or math.floor(now_s / s.period_s) > math.floor(
                self._refreshed_at / s.period_s
            )
            if due:
                self._shown, self._refreshed_at = truth, now_s
            value = int(self._shown)  # type: ignore[arg-type]
        else:  # biased
            value = truth + round(s.bias_spots + s.drift_per_hour * now_s / 3600.0)
        return int(min(self.capacity, max(seen_free, value, 0)))


def sensed_ahead(
    lot, prev: str | None, node: str, settings: InformationSettings
) -> tuple[str, ...]:
    """The aisle nodes beyond ``node`` (reached from ``prev``) the car senses too, nearest first."""
    if settings.sensing == "adjacent" or prev is None:
        return ()
    aisle_id = lot.aisle_of(node)
    if aisle_id is None:
        return ()
    if settings.sensing == "aisle" and lot.aisle_of(prev) == aisle_id:
        return ()  # sensed on entering the aisle already
    aisle = lot.aisle(aisle_id)
    walk = aisle.span(0)
    if walk[walk.index(node) - 1] != prev:
        walk = aisle.span(1)
    ahead = walk[walk.index(node) + 1 : -1]
    return tuple(ahead if settings.sensing == "aisle" else ahead[: settings.range_nodes])


__all__ = [
    "COUNTER_MODES",
    "DEFAULT_LEVEL",
    "SENSING_MODES",
    "CounterReader",
    "InformationError",
    "InformationSettings",
    "information_rng",
    "parse_level",
    "parse_levels",
    "sensed_ahead",
]
