"""With background traffic: the counter, taken targets, a full lot, determinism, the baseline."""

from __future__ import annotations

import dataclasses
import math

import pytest

from parksim.episode import run_episode
from parksim.sumo.controller import SumoUnavailable
from parksim.sumo.episode import run_sumo_episode

pytestmark = pytest.mark.sumo

WALL_CLOCK_FIELDS = {"planner_ms_mean", "planner_ms_max"}


def sumo_occupancy(api, netmap) -> int:
    """Cars parked in the lot, as SUMO reports it."""
    return sum(
        int(api.simulation.getParameter(a, "parkingArea.occupancy")) for a in netmap.all_areas
    )


def busy(scenario, **traffic):
    """paper_ivc with a lively lot: many arrivals and short stays."""
    sc = scenario("paper_ivc")
    settings = dataclasses.replace(
        sc.traffic, arrivals_per_hour=900.0, stay_mean_s=120.0, **traffic
    )
    return dataclasses.replace(sc, traffic=settings)


@pytest.mark.parametrize("strategy,seed", [("guarded", 0), ("prudent", 1), ("meek", 2)])
def test_counter_is_sumo_occupancy_at_every_decision(strategy, seed, scenario):
    sc = busy(scenario)
    seen: list[tuple[int, int]] = []
    spots_ok: list[bool] = []

    def check(run, knowledge):
        seen.append((knowledge.counter, run.lot.n_spots - sumo_occupancy(run.api, run.netmap)))
        # never two cars in one spot (its two areas)
        pa = run.api.parkingarea
        spots_ok.append(
            all(
                sum(pa.getVehicleCount(a) for a in run.netmap.areas_of_spot(s.id)) <= 1
                for s in run.lot.spots
            )
        )

    record = run_sumo_episode(sc, strategy, seed, solver="exact", on_decision=check)
    assert record.error == "" and record.outcome == "parked"
    assert len(seen) == record.cycles > 1
    assert all(counter == truth for counter, truth in seen)
    assert all(spots_ok)
    assert len({c for c, _ in seen}) > 1, "the traffic should move the counter during the search"


def test_a_taken_target_triggers_a_replan(scenario):
    """A car takes the ego's target (from the aisle's other lane) after the ego booked it."""
    sc = scenario("paper_ivb")
    taken: list[str] = []

    def take(run, spot):
        if taken:
            return
        taken.append(spot)
        other = next(a for a in run.netmap.areas_of_spot(spot) if a != run.target_area)
        edge = run.netmap.lane_of_area(other).rsplit("_", 1)[0]
        api = run.api
        api.route.add("thief_route", list(api.simulation.findRoute(edge, "leave").edges))
        api.vehicle.add("thief", "thief_route", departPos="stop")
        api.vehicle.setParkingAreaStop("thief", other, duration=1e5)

    record = run_sumo_episode(sc, "guarded", 0, traffic=False, on_booked=take)
    graph = run_episode(sc, "guarded", 0, "graph")
    assert record.error == ""
    assert taken and record.replans >= 1
    assert record.outcome == "parked"
    assert record.parked_node != graph.parked_node or record.path != graph.path
    assert record.cycles > graph.cycles - 1


def full_lot(inline, **traffic):
    return inline(
        {"rows": 2, "columns": 5, "row_gap": 19.0, "col_gap": 2.7},
        {"mode": "fixed", "free": []},
        episode={"patience_s": 15.0},
        traffic=traffic,
    )


def test_a_full_lot_ends_as_no_spot_after_the_patience(inline):
    sc = full_lot(inline, arrivals_per_hour=60.0, stay_distribution="fixed", stay_mean_s=1e6)
    record = run_episode(sc, "guarded", 0, "sumo")
    assert record.outcome == "no_spot" and record.error == ""
    assert record.search_time_s == pytest.approx(15.0, abs=0.5)
    assert record.free_at_entry == 0 and math.isnan(record.cost)
    assert record.row()["outcome"] == "no_spot"  # the record is still written


def test_a_full_frozen_lot_ends_as_no_spot(inline):
    record = run_episode(full_lot(inline), "meek", 0, "sumo")
    assert record.outcome == "no_spot"
    assert record.search_time_s == pytest.approx(15.0)


def test_a_spot_freed_while_waiting_at_the_gate_is_taken(inline):
    sc = full_lot(
        inline, arrivals_per_hour=1.0, stay_distribution="fixed", stay_mean_s=10.0, warmup_s=0.0
    )
    record = run_episode(sc, "meek", 0, "sumo")
    assert record.outcome == "parked" and record.error == ""


@pytest.mark.parametrize("strategy", ["guarded", "sumo-reroute"])
def test_same_scenario_and_seed_give_the_same_record(strategy, scenario):
    sc = busy(scenario)
    a = run_sumo_episode(sc, strategy, 7, solver="exact").to_json()
    b = run_sumo_episode(sc, strategy, 7, solver="exact").to_json()
    for key in WALL_CLOCK_FIELDS:
        a.pop(key), b.pop(key)
    assert a == b
    assert a["outcome"] == "parked"


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_sumo_reroute_baseline_parks_and_is_measured(seed, scenario):
    record = run_episode(busy(scenario), "sumo-reroute", seed, "sumo")
    assert record.error == "" and record.outcome == "parked"
    assert record.drive_m > 0 and record.search_time_s > 0 and not math.isnan(record.cost)
    assert record.path[0] == "entrance" and record.parked_node == record.path[-1]
    assert not math.isnan(record.oracle_cost)


def test_gui_without_a_display_is_a_clear_error(scenario, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.raises(SumoUnavailable, match="display"):
        run_episode(scenario("paper_iva"), "guarded", 0, "sumo", gui=True)


def test_traci_gives_the_libsumo_record(scenario):
    """The traci path (the one sumo-gui uses) drives the same episode as libsumo."""
    sc = busy(scenario)
    a = run_sumo_episode(sc, "prudent", 3).to_json()
    b = run_sumo_episode(sc, "prudent", 3, use_traci=True).to_json()
    for key in WALL_CLOCK_FIELDS:
        a.pop(key), b.pop(key)
    assert a == b and a["outcome"] == "parked"


def test_a_lap_without_parking_starts_a_new_lap_then_gives_up(inline):
    """The only free spot is taken as the ego enters: it drives a lap, a second, then no_spot."""
    sc = inline(
        {"rows": 2, "columns": 5, "row_gap": 19.0, "col_gap": 2.7},
        {"mode": "fixed", "free": ["r1c3u"]},
        episode={"patience_s": 30.0},
        traffic={"arrivals_per_hour": 0.001, "warmup_s": 0.0},
    )
    laps: list[int] = []

    def take_at_entry(run, knowledge):
        laps.append(knowledge.lap_start)
        if len(laps) == 1:
            api = run.api
            api.route.add("thief_route", list(api.simulation.findRoute("r1c3.e", "leave").edges))
            api.vehicle.add("thief", "thief_route", departPos="stop")
            api.vehicle.setParkingAreaStop("thief", "r1c3u.e", duration=1e5)

    record = run_sumo_episode(sc, "meek", 0, on_decision=take_at_entry)
    assert record.error == "" and record.outcome == "no_spot"
    assert record.free_at_entry == 1
    assert len(set(laps)) >= 2, "a new lap should have started"
    assert record.laps == len(set(laps)) and record.row()["laps"] == record.laps
    assert record.search_time_s > 30.0
    assert record.row()["outcome"] == "no_spot"
