"""What the ego knows (SPEC section 2): the lot's counter and what it sensed where it drove.

The knowledge is immutable: every update returns a new :class:`Knowledge`. Everything else the
planners use (visited nodes and aisles, ``n_a(k)``, ``n_u(k)``) is derived from it and the lot.

A *lap* is one admissible traversal. When the car has driven every aisle without parking (only
possible when the lot changes under it) it starts a new lap: what it sensed stays on record,
but the nodes count as unvisited again, since their spots may have freed up.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType

from parksim.lot import ENTRANCE, Lot


def _frozen(mapping: Mapping[str, float] | None = None) -> Mapping:
    return MappingProxyType(dict(mapping or {}))


@dataclass(frozen=True)
class Knowledge:
    counter: int  # the lot's free-spot counter, now
    path: tuple[str, ...] = (ENTRANCE,)  # nodes driven, in order; the last one is "here"
    seen: Mapping[str, int] = field(default_factory=_frozen)  # free spots sensed per node
    seen_at: Mapping[str, float] = field(default_factory=_frozen)  # when it was sensed (s)
    lap_start: int = 0  # index in ``path`` where the current lap began

    # --- updates ----------------------------------------------------------------------
    @classmethod
    def at_entrance(cls, counter: int, entrance: str = ENTRANCE) -> Knowledge:
        """Knowledge on arrival (``entrance``: the lot's entrance node, the grid's by default)."""
        return cls(counter=counter, path=(entrance,))

    def arrive(self, node: str, free_seen: int, counter: int, time: float = 0.0) -> Knowledge:
        """The car reached ``node``, sensed ``free_seen`` free spots there and read the counter."""
        seen = dict(self.seen)
        seen[node] = free_seen
        seen_at = dict(self.seen_at)
        seen_at[node] = time
        return replace(
            self,
            counter=counter,
            path=(*self.path, node),
            seen=_frozen(seen),
            seen_at=_frozen(seen_at),
        )

    def with_counter(self, counter: int) -> Knowledge:
        return replace(self, counter=counter)

    def sense_again(self, free_seen: int, time: float = 0.0) -> Knowledge:
        """Re-read the spots of the current node (e.g. the target was taken meanwhile)."""
        seen = dict(self.seen)
        seen[self.here] = free_seen
        seen_at = dict(self.seen_at)
        seen_at[self.here] = time
        return replace(self, seen=_frozen(seen), seen_at=_frozen(seen_at))

    def glimpse(self, free_ahead: Mapping[str, int], time: float = 0.0) -> Knowledge:
        """Record the free spots sensed at nodes ahead, not driven yet (range or aisle sensing).

        Only visited nodes count in ``n_a``/``n_u``, so these entries change nothing for a
        strategy that does not read them; arriving at such a node senses it again.
        """
        if not free_ahead:
            return self
        seen = {**self.seen, **free_ahead}
        seen_at = {**self.seen_at, **{n: time for n in free_ahead}}
        return replace(self, seen=_frozen(seen), seen_at=_frozen(seen_at))

    def new_lap(self) -> Knowledge:
        return replace(self, lap_start=len(self.path) - 1)

    # --- derived ----------------------------------------------------------------------
    @property
    def here(self) -> str:
        return self.path[-1]

    @property
    def prev(self) -> str | None:
        return self.path[-2] if len(self.path) > 1 else None

    @property
    def lap_path(self) -> tuple[str, ...]:
        return self.path[self.lap_start :]

    @property
    def visited_nodes(self) -> frozenset[str]:
        return frozenset(self.lap_path)

    def visited_aisles(self, lot: Lot) -> frozenset[int]:
        """Aisles entered in this lap, the current one included."""
        return frozenset(a for n in self.lap_path if (a := lot.aisle_of(n)) is not None)

    def unvisited_aisles(self, lot: Lot) -> frozenset[int]:
        """Aisles with spots not yet driven in this lap: what a traversal must still cover."""
        return frozenset(lot.searched_aisles) - self.visited_aisles(lot)

    def blocked_aisles(self, lot: Lot) -> frozenset[int]:
        """Aisles a walk may not turn into: driven in this lap (this one too), or spotless."""
        return frozenset(lot.aisle_ids) - self.unvisited_aisles(lot)

    def unvisited_spot_nodes(self, lot: Lot) -> tuple[str, ...]:
        visited = self.visited_nodes
        return tuple(n for n in lot.spot_nodes if n not in visited)

    def free_here(self) -> int:
        return int(self.seen.get(self.here, 0)) if self.here in self.visited_nodes else 0

    def free_seen_in_lap(self) -> int:
        return sum(int(self.seen.get(n, 0)) for n in self.visited_nodes)

    def unvisited_capacity(self, lot: Lot) -> int:
        return lot.n_spots - sum(lot.capacity(n) for n in self.visited_nodes)

    def n_available(self, lot: Lot) -> int:
        """``n_a(k)``: free spots the counter leaves for the unvisited nodes, clipped (SPEC 2)."""
        capacity = self.unvisited_capacity(lot)
        return max(0, min(capacity, self.counter - self.free_seen_in_lap()))

    def n_unavailable(self, lot: Lot) -> int:
        """``n_u(k)``: the rest of the unvisited capacity."""
        return self.unvisited_capacity(lot) - self.n_available(lot)
