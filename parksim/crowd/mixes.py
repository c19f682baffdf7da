"""Strategy mixes from the command line: a list of mixes, or one strategy's share swept.

``guarded=0.2,prudent=0.8`` is one mix. ``--penetration guarded=0..1:0.1`` sweeps guarded's
share from 0 to 1 in steps of 0.1; the rest of each mix is ``--rest`` (a strategy, or a mix the
remaining share is split over in its proportions).
"""

from __future__ import annotations

import math
import re

from parksim.crowd.settings import normal_mix
from parksim.errors import InputError
from parksim.planners import strategy_names

Mix = tuple[tuple[str, float], ...]
_RANGE = re.compile(r"^\s*([\w-]+)\s*=\s*([0-9.]+)\s*\.\.\s*([0-9.]+)\s*:\s*([0-9.]+)\s*$")


def _known(name: str, where: str) -> str:
    if name not in strategy_names():
        raise InputError(f"{where}: unknown strategy {name!r}")
    return name


def parse_mix(text: str, where: str = "--mix") -> Mix:
    """``a=0.2,b=0.8`` (or one name alone: a share of 1)."""
    shares: dict[str, float] = {}
    for part in text.split(","):
        name, eq, share = part.partition("=")
        name = _known(name.strip(), where)
        try:
            value = float(share) if eq else 1.0
        except ValueError:
            raise InputError(f"{where}: {part.strip()!r} is not NAME=SHARE") from None
        shares[name] = shares.get(name, 0.0) + value
    return normal_mix(shares)


def penetration(text: str, rest: str) -> list[Mix]:
    """The mixes of ``NAME=A..B:STEP``: NAME's share from A to B, the rest split over ``rest``."""
    m = _RANGE.match(text)
    if not m:
        raise InputError(f"--penetration: {text!r} is not NAME=A..B:STEP (e.g. guarded=0..1:0.1)")
    name = _known(m.group(1), "--penetration")
    lo, hi, step = (float(g) for g in m.groups()[1:])
    if not (0 <= lo <= hi <= 1) or step <= 0:
        raise InputError("--penetration: need 0 <= A <= B <= 1 and STEP > 0")
    others = parse_mix(rest, "--rest")
    if name in dict(others):
        raise InputError(f"--rest: {name} is the strategy whose share is swept")
    count = int(math.floor((hi - lo) / step + 1e-9)) + 1
    mixes = []
    for k in range(count):
        share = round(lo + k * step, 10)
        mix = {name: share}
        for other, part in others:
            mix[other] = mix.get(other, 0.0) + (1.0 - share) * part
        mixes.append(normal_mix(mix))
    return mixes


def share_of(mix: Mix, name: str) -> float:
    return dict(mix).get(name, 0.0)
