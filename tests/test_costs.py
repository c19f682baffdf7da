"""Costs: J = w_r J_r + w_t J_t with unit or Euclidean edges and distance to the door."""

from __future__ import annotations

import math

import pytest

from parksim.costs import CostSettings, build_costs
from parksim.lot import Layout, build_lot


def test_unit_edges_and_door_distance_match_the_papers_iva_costs():
    lot = build_lot(Layout(rows=3, columns=8))
    costs = build_costs(lot, CostSettings(edge_cost="unit", w_running=1.0, w_terminal=10.0))
    walk = ["entrance", "r3c8", "r2c8", "r2c7", "r2c6", "r2c5", "r2c4", "r2c3"]
    assert costs.running(walk) == 7.0
    assert costs.terminal["r2c3"] == pytest.approx(math.sqrt(5))
    assert costs.total(7.0, "r2c3") == pytest.approx(7 + 10 * math.sqrt(5))  # 29.36


def test_euclidean_edges_cost_their_length():
    lot = build_lot(Layout(rows=3, columns=7, row_gap=19.0, col_gap=2.7))
    costs = build_costs(lot, CostSettings(edge_cost="euclidean"))
    assert costs.edge[("r1c2", "r1c3")] == pytest.approx(2.7)
    assert costs.edge[("r1c7", "r2c7")] == pytest.approx(19.0)
    assert costs.running(["entrance", "r3c7", "r2c7"]) == pytest.approx(2.7 + 19.0)


def test_terminal_cost_can_measure_to_another_point():
    lot = build_lot(Layout(rows=2, columns=5, points=(("charger", (4.0, 1.0)),)))
    costs = build_costs(lot, CostSettings(target="charger", w_terminal=2.0))
    assert costs.terminal["r2c4"] == pytest.approx(1.0)
    assert costs.park_cost("r2c4") == pytest.approx(2.0)


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        (CostSettings(edge_cost="manhattan"), "edge_cost must be one of unit, euclidean"),
        (CostSettings(terminal="shade"), "terminal must be one of distance"),
        (CostSettings(target="lift"), "target must be 'door' or one of the layout's points"),
    ],
)
def test_unknown_cost_terms_are_named(settings, message):
    lot = build_lot(Layout(rows=2, columns=5))
    with pytest.raises(ValueError, match=message):
        build_costs(lot, settings)


def test_the_cost_model_carries_its_target_point():
    lot = build_lot(Layout(rows=2, columns=5, points=(("charger", (4.0, 1.0)),)))
    assert build_costs(lot, CostSettings()).target_point == tuple(lot.door)
    assert build_costs(lot, CostSettings(target="charger")).target_point == (4.0, 1.0)
