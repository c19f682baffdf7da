"""Many searching vehicles in one lot: who arrives when with which strategy, and the lot's
time series.

``settings`` declares a population (arrival rate, strategy mix, duration, the background
drivers' knowledge), ``arrivals`` draws it from the episode's seed, ``timeline`` samples the lot
at a fixed interval while the episode runs.
"""

from parksim.crowd.arrivals import Arrival, draw_arrivals
from parksim.crowd.settings import SearcherSettings, mix_label
from parksim.crowd.timeline import TIMELINE_COLUMNS, Timeline

__all__ = [
    "TIMELINE_COLUMNS",
    "Arrival",
    "SearcherSettings",
    "Timeline",
    "draw_arrivals",
    "mix_label",
]
