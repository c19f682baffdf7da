"""With the background frozen, SUMO and the graph agree: same occupancy, same decisions."""

from __future__ import annotations

import dataclasses

import pytest

from parksim.episode import run_episode
from parksim.planners import strategy_names

pytestmark = pytest.mark.sumo

STRATEGIES = [s for s in strategy_names("graph") if s != "random"]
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
    assert sumo.laps == graph.laps == 1
    assert sumo.backend == "sumo" and sumo.sumo_version
    assert sumo.drive_m > 0 and sumo.search_time_s > 0 and sumo.walk_m > 0


@pytest.mark.parametrize("max_cycles", [13, 14])
def test_the_cycle_limit_ends_sumo_where_it_ends_the_graph(max_cycles, scenario):
    """prudent parks at its 14th decision on paper_iva seed 0: with 14 cycles allowed both
    backends park (the limit is not checked while the ego brakes into the spot it booked),
    with 13 both time out on arriving where the 14th decision would be due."""
    sc = scenario("paper_iva")
    sc = dataclasses.replace(sc, episode=dataclasses.replace(sc.episode, max_cycles=max_cycles))
    graph = run_episode(sc, "prudent", 0, "graph")
    sumo = run_episode(sc, "prudent", 0, "sumo", traffic=False)
    assert sumo.error == ""
    assert graph.outcome == ("parked" if max_cycles == 14 else "timeout")
    assert sumo.outcome == graph.outcome
    assert sumo.path == graph.path and sumo.cycles == graph.cycles == max_cycles
    assert sumo.parked_node == graph.parked_node
