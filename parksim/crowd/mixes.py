"""Strategy mixes from the command line: a list of mixes, or one strategy's share swept.

``guarded=0.2,prudent=0.8`` is one mix. ``--penetration guarded=0..1:0.1`` sweeps guarded's
share from 0 to 1 in steps of 0.1; the rest of each mix is ``--rest`` (a strategy, or a mix the
remaining share is split over in its proportions). The rules live with the scenario's
``[searchers]`` and ``[sweep]`` keys (:mod:`parksim.scenario.searchers`).
"""

from parksim.scenario.searchers import Mix, parse_mix, penetration, share_of

__all__ = ["Mix", "parse_mix", "penetration", "share_of"]
