"""One episode in SUMO, recorded like a graph episode (SPEC sections 6 and 7).

The lot starts with the occupancy :func:`draw_free_spots` gives the seed (so with frozen traffic
the SUMO lot is the graph lot), background traffic runs from the same seed for every strategy,
and the record is measured in SUMO: ``drive_m`` (odometer from the gate, the end of the
``entrance`` edge, to the stop),
``search_time_s`` (from the gate to the stop starting, or the wait at a full gate), ``walk_m``
(from the stall to the door, in SUMO geometry). The cost J is computed from the driven node
path with the scenario's cost model; the oracle plans on the occupancy when the ego enters.
"""

from __future__ import annotations

import math

from parksim.episode import base_record, finish_record, oracle_cost, timed_decide
from parksim.occupancy import PLANNER_STREAM, draw_free_spots, stream
from parksim.planners import make_planner
from parksim.record import EpisodeResult
from parksim.scenario import Scenario
from parksim.sumo import sumo_version
from parksim.sumo.controller import EgoRun, Outcome, open_sumo, step_length
from parksim.sumo.netgen import NetMap, net_for
from parksim.sumo.traffic import Traffic

REROUTE = "sumo-reroute"


def door_xy(netmap: NetMap, point: tuple[float, float]) -> tuple[float, float]:
    """A lot point in SUMO coordinates (the same scale as the nodes; y points up)."""
    sx, sy = netmap.scale
    return (point[0] * sx, -point[1] * sy)


def run_sumo_episode(
    scenario: Scenario,
    strategy: str,
    seed: int = 0,
    solver: str | None = None,
    gui: bool = False,
    on_decision=None,
    on_booked=None,
    traffic: bool = True,
    use_traci: bool = False,
) -> EpisodeResult:
    """One SUMO episode; ``traffic=False`` freezes the background whatever the scenario says.

    ``gui=True`` watches the run in sumo-gui (traci; needs a display), ``use_traci=True`` runs
    headless SUMO through traci instead of libsumo (same results, slower).
    ``on_decision(run, knowledge)`` and ``on_booked(run, spot)`` are called at every decision
    and booking (for tests and instrumentation); they see the running simulation.
    """
    if not traffic:
        from dataclasses import replace

        scenario = replace(scenario, traffic=replace(scenario.traffic, arrivals_per_hour=0.0))
    ctx = scenario.context(solver)
    lot = ctx.lot
    netmap = NetMap(lot)
    files = net_for(scenario)
    dt = step_length(scenario, netmap)
    door = door_xy(netmap, ctx.costs.target_point)
    fields = base_record(scenario, strategy, seed, "sumo", ctx.settings.solver)
    fields["sumo_version"] = sumo_version()
    free_spots = draw_free_spots(lot, scenario.occupancy, seed)
    taken = [s.id for s in lot.spots if s.id not in free_spots]
    rng = stream(seed, PLANNER_STREAM)
    with open_sumo(
        files, dt, seed, gui=gui, rerouter=strategy == REROUTE, use_traci=use_traci
    ) as api:
        bg = Traffic(api, netmap, scenario.traffic, seed, door, mirror_twins=strategy == REROUTE)
        run = EgoRun(api, netmap, scenario, bg, door, on_decision=on_decision, on_booked=on_booked)
        try:  # set-up errors too become an error record; open_sumo closes SUMO either way
            bg.define_types(scenario.episode.speed_mps)
            bg.prefill(taken)
            run.settle()
            if strategy == REROUTE:
                out = run.run_reroute()
            else:
                out = run.run_planner(
                    lambda free_nodes: make_planner(strategy, ctx, free_nodes=free_nodes),
                    rng,
                    timed_decide,
                )
        except Exception as err:  # noqa: BLE001 - the record says what went wrong
            out = run.out
            out.outcome, out.error = "error", f"{type(err).__name__}: {err}"
    return _record(scenario, fields, out)


def _record(scenario: Scenario, fields: dict, out: Outcome) -> EpisodeResult:
    lot = scenario.lot()
    fields.update(
        free_at_entry=out.free_at_entry,
        occupancy=1.0 - out.free_at_entry / lot.n_spots if lot.n_spots else math.nan,
        oracle_cost=oracle_cost(scenario, set(out.free_nodes_at_entry), out.free_at_entry)
        if out.free_nodes_at_entry
        else math.nan,
        outcome=out.outcome,
        cycles=out.cycles,
        replans=out.replans,
        laps=out.laps,
        approximate=out.approximate,
        error=out.error,
    )
    parked = out.parked_node if out.outcome == "parked" else None
    record = finish_record(scenario, fields, list(out.path), parked, out.times)
    record.drive_m = out.drive_m  # measured in SUMO, not the graph's edge lengths
    record.search_time_s = out.search_time_s
    record.walk_m = out.walk_m if parked else math.nan
    return record
