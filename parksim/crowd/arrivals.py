"""Who arrives when, with which strategy: drawn from the episode's seed, on its own streams.

Arrival times are a Poisson process (exponential gaps at ``arrivals_per_hour``) over
``duration_s`` from ``start_s``; the k-th arrival's strategy comes from one uniform draw
``u_k`` against the mix's cumulative shares, and its parking time from the traffic's stay
distribution. Each quantity has its own stream, so two mixes run with one seed have the same
arrival times, the same stays and the same ``u_k``: moving a share from one strategy to
another changes the strategy of the fewest vehicles (a paired comparison across mixes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from parksim.crowd.settings import SearcherSettings
from parksim.scenario import TrafficSettings

POPULATION_STREAM = 4  # beside parksim.occupancy's OCCUPANCY, PLANNER and TRAFFIC streams
CLOCK, STRATEGY, STAY = 0, 1, 2
VEHICLE_PREFIX = "v"  # background cars are p..., a..., s...: searchers must not be


@dataclass(frozen=True)
class Arrival:
    """One searching vehicle of a population."""

    vehicle: str
    strategy: str
    index: int  # 1, 2, ...: its planner stream
    arrival_s: float
    stay_s: float


def population_stream(seed: int, which: int) -> np.random.Generator:
    return np.random.default_rng([int(seed), POPULATION_STREAM, which])


def draw_stay(rng: np.random.Generator, traffic: TrafficSettings) -> float:
    """One parking time from the scenario's stay distribution (at least a second)."""
    if traffic.stay_distribution == "fixed":
        return max(traffic.stay_mean_s, 1.0)
    if traffic.stay_distribution == "lognormal":
        mu = math.log(max(traffic.stay_mean_s, 1e-9)) - traffic.stay_sigma**2 / 2
        return max(float(rng.lognormal(mu, traffic.stay_sigma)), 1.0)
    return max(float(rng.exponential(traffic.stay_mean_s)), 1.0)


def strategy_of(u: float, mix: tuple[tuple[str, float], ...]) -> str:
    """The strategy whose cumulative share first exceeds ``u`` (the last one otherwise)."""
    total = 0.0
    for name, share in mix:
        total += share
        if u < total:
            return name
    return mix[-1][0]


def draw_arrivals(
    settings: SearcherSettings, traffic: TrafficSettings, seed: int, start_s: float = 0.0
) -> tuple[Arrival, ...]:
    """The searching vehicles of one episode, in order of arrival."""
    if settings.arrivals_per_hour <= 0 or settings.duration_s <= 0:
        return ()
    clock = population_stream(seed, CLOCK)
    pick = population_stream(seed, STRATEGY)
    stays = population_stream(seed, STAY)
    gap = 3600.0 / settings.arrivals_per_hour
    out: list[Arrival] = []
    t = start_s + float(clock.exponential(gap))
    while t < start_s + settings.duration_s:
        k = len(out) + 1
        strategy = strategy_of(float(pick.random()), settings.mix)
        out.append(Arrival(f"{VEHICLE_PREFIX}{k}", strategy, k, t, draw_stay(stays, traffic)))
        t += float(clock.exponential(gap))
    return tuple(out)
