"""Hypothesis strategies: random small lots and states reached by legal driving."""

from __future__ import annotations

from dataclasses import dataclass, replace

from hypothesis import assume
from hypothesis import strategies as st

from parksim.costs import CostModel, CostSettings, build_costs
from parksim.knowledge import Knowledge
from parksim.lot import CORNERS, Layout, Lot, build_lot
from parksim.planners import PlanContext, PlannerSettings
from parksim.planners.base import directions
from parksim.scenario import Scenario, parse_scenario


@dataclass(frozen=True)
class LotState:
    """A random lot, its true free spots, and the ego's knowledge after some legal driving."""

    lot: Lot
    costs: CostModel
    free_spots: frozenset[str]
    free_at: dict[str, int]
    knowledge: Knowledge

    def context(self, solver: str = "exact") -> PlanContext:
        return PlanContext(self.lot, self.costs, PlannerSettings(solver=solver))


@st.composite
def lots(draw, max_rows: int = 4, max_columns: int = 8) -> tuple[Lot, CostModel]:
    rows = draw(st.integers(1, max_rows))
    columns = draw(st.integers(3, max_columns))
    spot_nodes = [f"r{r}c{c}" for r in range(1, rows + 1) for c in range(2, columns)]
    sides = draw(
        st.dictionaries(
            st.sampled_from(spot_nodes),
            st.sampled_from(["u", "d", "", "ud"]),
            max_size=len(spot_nodes),
        )
    )
    layout = Layout(
        rows=rows,
        columns=columns,
        row_gap=draw(st.sampled_from([1.0, 5.0, 19.0])),
        col_gap=draw(st.sampled_from([1.0, 2.5, 2.7])),
        entrance=draw(st.sampled_from(CORNERS)),
        door=(draw(st.floats(-0.2, 1.2)), draw(st.floats(-0.2, 1.2))),
        sides=tuple(sorted(sides.items())),
    )
    width, depth = (columns - 1) * layout.col_gap, max(1, rows - 1) * layout.row_gap
    layout = replace(layout, door=(layout.door[0] * width, layout.door[1] * depth))
    lot = build_lot(layout)
    settings = CostSettings(
        edge_cost=draw(st.sampled_from(["unit", "euclidean"])),
        w_running=draw(st.sampled_from([1.0, 0.5, 2.0])),
        w_terminal=draw(st.sampled_from([10.0, 1.0, 0.2])),
    )
    return lot, build_costs(lot, settings)


@st.composite
def lot_states(
    draw,
    max_rows: int = 4,
    max_columns: int = 8,
    max_free: int | None = None,
    min_free: int = 0,
    drift: bool = False,
    laps: bool = False,
) -> LotState:
    """A state reached by legal driving (random completable moves) on a random lot.

    ``drift``: the counter may differ from the true free count by up to 3 (n_a is clipped);
    ``laps``: the car may start a new lap when a traversal is complete.
    """
    lot, costs = draw(lots(max_rows, max_columns))
    spot_ids = [s.id for s in lot.spots]
    high = len(spot_ids) if max_free is None else min(max_free, len(spot_ids))
    assume(high >= min_free)
    count = draw(st.integers(min_free, high))
    free = frozenset(draw(st.permutations(spot_ids))[:count]) if spot_ids else frozenset()
    spot_node = {s.id: s.node for s in lot.spots}
    free_at: dict[str, int] = {}
    for spot in free:
        free_at[spot_node[spot]] = free_at.get(spot_node[spot], 0) + 1
    # The counter may disagree with the truth (the lot changed under the car): n_a is clipped.
    counter = max(0, len(free) + (draw(st.integers(-3, 3)) if drift else 0))
    knowledge = Knowledge.at_entrance(counter)
    for choice in draw(st.lists(st.integers(0, 1), max_size=40)):
        moves = directions(lot, knowledge)
        if not moves:
            if not (laps and draw(st.booleans())):
                break
            knowledge = knowledge.new_lap()  # a second lap, as under background traffic
            moves = directions(lot, knowledge)
            if not moves:
                break
        move = moves[choice % len(moves)]
        knowledge = knowledge.arrive(move, free_at.get(move, 0), counter)
    return LotState(lot, costs, free, free_at, knowledge)


def scenario_of(state: LotState) -> Scenario:
    """The state's lot and free spots as a fixed-occupancy scenario."""
    lot = state.lot
    lay = lot.layout
    data = {
        "layout": {
            "rows": lay.rows,
            "columns": lay.columns,
            "row_gap": lay.row_gap,
            "col_gap": lay.col_gap,
            "entrance": lay.entrance,
            "door": list(lot.door),
            "sides": dict(lay.sides),
        },
        "costs": {
            "edge_cost": state.costs.settings.edge_cost,
            "w_running": state.costs.w_running,
            "w_terminal": state.costs.w_terminal,
        },
        "occupancy": {"mode": "fixed", "free": sorted(state.free_spots)},
    }
    return parse_scenario(data, "<generated>")
