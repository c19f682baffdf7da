"""Background traffic on the graph backend (populations only): the SUMO traffic's draws, with
no driving.

The pre-filled cars and the arrivals draw their parking times, arrival clock and spot choices
from the same three streams as :class:`parksim.sumo.traffic.Traffic` (``ARRIVALS``, ``STAYS``,
``SPOTS``) with the same rules (uniform, or weighted ``exp(-walk / door_scale_m)`` toward the
door). What differs: a background car *takes* its spot the moment it arrives (it knows where
it parks; it never drives on the graph), and leaves it when its stay ends. An arrival with no
free spot is turned away. ``arrivals_per_hour = 0`` keeps the pre-filled cars forever.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from parksim.scenario import TrafficSettings
from parksim.streams import ARRIVALS, SPOTS, STAYS, traffic_stream

Schedule = Callable[[float, Callable[[], None]], None]


class GraphTraffic:
    """Cars that know where they park: they take a spot, stay, and free it."""

    def __init__(
        self,
        settings: TrafficSettings,
        seed: int,
        spot_ids: Sequence[str],
        walk_m: Sequence[float],
        is_free: Callable[[str], bool],
        take: Callable[[str], None],
        release: Callable[[str], None],
        schedule: Schedule,
    ) -> None:
        self.settings = settings
        self.spot_ids = list(spot_ids)
        self.is_free, self.take, self.release, self.schedule = is_free, take, release, schedule
        self._clock = traffic_stream(seed, ARRIVALS)
        self._stays = traffic_stream(seed, STAYS)
        self._choice = traffic_stream(seed, SPOTS)
        if settings.spot_choice == "door":
            walk = np.asarray(walk_m, dtype=float)
            self._weights = np.exp(-walk / max(settings.door_scale_m, 1e-9))
        else:
            self._weights = np.ones(len(self.spot_ids))
        self.turned_away = 0

    @property
    def frozen(self) -> bool:
        return self.settings.arrivals_per_hour <= 0

    def stay(self) -> float:
        s = self.settings
        if s.stay_distribution == "fixed":
            return s.stay_mean_s
        if s.stay_distribution == "lognormal":
            mu = math.log(max(s.stay_mean_s, 1e-9)) - s.stay_sigma**2 / 2
            return float(self._stays.lognormal(mu, s.stay_sigma))
        return float(self._stays.exponential(s.stay_mean_s))

    def start(self, now: float, taken_spots: Sequence[str]) -> None:
        """The pre-filled cars' departures (part of a stay already over), the first arrival."""
        if self.frozen:
            return
        for spot in taken_spots:
            remaining = self.stay()
            if self.settings.stay_distribution != "exponential":
                remaining *= float(self._stays.uniform())
            self._leave_at(now + max(remaining, 1.0), spot)
        self._next_arrival(now)

    def _leave_at(self, t: float, spot: str) -> None:
        self.schedule(t, lambda: self.release(spot))

    def _next_arrival(self, after: float) -> None:
        due = after + float(self._clock.exponential(3600.0 / self.settings.arrivals_per_hour))
        self.schedule(due, lambda: self._arrive(due))

    def _arrive(self, now: float) -> None:
        stay = self.stay()  # drawn for every arrival, so the k-th arrival's stay is fixed
        free = [i for i, s in enumerate(self.spot_ids) if self.is_free(s)]
        if free:
            w = self._weights[free]
            spot = self.spot_ids[free[int(self._choice.choice(len(free), p=w / w.sum()))]]
            self.take(spot)
            self._leave_at(now + stay, spot)
        else:
            self.turned_away += 1
        self._next_arrival(now)
