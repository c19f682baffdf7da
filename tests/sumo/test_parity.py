"""With the background frozen, SUMO and the graph agree: same occupancy, same decisions."""

from __future__ import annotations

import pytest

from parksim.episode import run_episode

pytestmark = pytest.mark.sumo

STRATEGIES = [
    "guarded",
    "secure",
    "expected",
    "prudent",
    "meek",
    "oracle",
    "optimistic",
    "pick-a-row",
]
CASES = [("paper_iva", 0), ("paper_ivb", 0), ("paper_ivc", 0), ("paper_ivc", 1), ("paper_ivc", 2)]


@pytest.mark.parametrize("name,seed", CASES)
@pytest.mark.parametrize("strategy", STRATEGIES)
def test_frozen_sumo_parks_where_the_graph_parks(name, seed, strategy, scenario):
    sc = scenario(name)
    graph = run_episode(sc, strategy, seed, "graph")
    sumo = run_episode(sc, strategy, seed, "sumo", traffic=False)
    assert sumo.error == ""
    assert sumo.outcome == graph.outcome == "parked"
    assert sumo.parked_node == graph.parked_node
    assert sumo.path == graph.path
    assert sumo.cost == pytest.approx(graph.cost)
    assert sumo.free_at_entry == graph.free_at_entry
    assert sumo.oracle_cost == pytest.approx(graph.oracle_cost)
    assert sumo.cycles == graph.cycles
    assert sumo.replans == 0
    assert sumo.backend == "sumo" and sumo.sumo_version
    assert sumo.drive_m > 0 and sumo.search_time_s > 0 and sumo.walk_m > 0
