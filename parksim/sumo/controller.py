"""Driving the ego through SUMO, one edge at a time, on a planner's decisions (SPEC section 6).

Each time the ego enters the edge of a graph node it senses that node's spots, reads the lot's
counter (the free spots left by SUMO's parking occupancy), and asks the planner, which gets
nothing else from SUMO. The controller then books the stop (``setParkingAreaStop`` on a free
area of this edge) or extends the route to the next node. A target taken before the ego gets
there leads to a new decision at once (a *replan*), never to a car waiting in the aisle.

The ``sumo-reroute`` baseline instead leaves the ego to SUMO's own ``parkingAreaReroute``,
and is measured by the same rules: a cycle per node entered, the cycle limit, and giving up
(``no_spot``) a patience after a lap of every aisle without parking.

SUMO runs in-process through libsumo; ``gui=True`` runs sumo-gui through traci instead. Either
way the simulation is closed in ``finally``: a second libsumo ``start()`` would silently restart.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from parksim.errors import InputError
from parksim.knowledge import Knowledge
from parksim.lot import ENTRANCE
from parksim.planners import Planner, observe_truth, strategy
from parksim.scenario import Scenario
from parksim.sumo.netgen import NetFiles, NetMap
from parksim.sumo.traffic import Traffic, sumo_errors

EGO = "ego"
EGO_TYPE = "ego"
PARK_DURATION_S = 1e6
SETTLE_LIMIT_S = 60.0  # at most this long to get the pre-filled cars into their stalls
SEARCH_LIMIT_S = 3600.0  # simulated search time before an episode ends as timeout
DECISION_LIMIT = 1000  # decisions at one instant without a move: only a livelock gets there


class SumoUnavailable(InputError):
    """SUMO cannot be started as asked (e.g. the GUI without a display): bad input to the CLI."""


def step_length(scenario: Scenario, netmap: NetMap) -> float:
    """The scenario's step, halved until the shortest edge is at least 2 x speed x step long,
    so that the ego can never skip a whole edge between two steps (SUMO_NOTES gotcha 2)."""
    dt = scenario.traffic.step_length
    speed = scenario.episode.speed_mps
    while 2 * speed * dt > netmap.segment_length + 1e-9 and dt > 0.01:
        dt /= 2
    return dt


@contextmanager
def open_sumo(
    files: NetFiles,
    dt: float,
    seed: int,
    gui: bool = False,
    rerouter: bool = False,
    use_traci: bool = False,
) -> Iterator[object]:
    """Start SUMO on a generated net; yields the API module: libsumo, or traci (over a socket)
    for sumo-gui or when ``use_traci`` asks for it; the rest of the code does not care which."""
    additional = str(files.additional) + (f",{files.rerouter}" if rerouter else "")
    args = [
        "-n",
        str(files.net),
        "-a",
        additional,
        "--step-length",
        f"{dt:g}",
        "--seed",
        str(int(seed) % 2**31),
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
        "--duration-log.disable",
        "true",
        "--time-to-teleport",
        "-1",
        "--collision.action",
        "warn",
    ]
    if gui:
        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise SumoUnavailable(
                "--gui needs a display (DISPLAY is not set): run without --gui, or under xvfb-run"
            )
        import sumolib
        import traci as api

        api.start(
            [
                sumolib.checkBinary("sumo-gui"),
                *args,
                "--start",
                "true",
                "--quit-on-end",
                "true",
                "--delay",
                "50",
            ]
        )
    elif use_traci:
        import sumolib
        import traci as api

        api.start([sumolib.checkBinary("sumo"), *args])
    else:
        import libsumo as api

        api.start(["sumo", *args])
    try:
        yield api
    finally:
        api.close()


@dataclass
class Outcome:
    """What one SUMO run measured; :mod:`parksim.sumo.episode` turns it into the record."""

    outcome: str = "timeout"
    path: list[str] = field(default_factory=lambda: [ENTRANCE])
    parked_node: str | None = None
    parked_spot: str | None = None
    free_at_entry: int = 0
    free_nodes_at_entry: frozenset[str] = frozenset()
    drive_m: float = 0.0
    search_time_s: float = 0.0
    walk_m: float = math.nan
    cycles: int = 0
    replans: int = 0
    laps: int = 1
    times: list[float] = field(default_factory=list)
    approximate: bool = False
    error: str = ""


DecisionHook = Callable[["EgoRun", Knowledge], None]


@dataclass
class EgoRun:
    """One ego in one running simulation (with its background traffic)."""

    api: Any  # libsumo or traci: the same API
    netmap: NetMap
    scenario: Scenario
    traffic: Traffic
    door_xy: tuple[float, float]
    # called at every decision, after sensing (sumo-reroute: at every node the ego enters)
    on_decision: DecisionHook | None = None
    on_booked: Callable[[EgoRun, str], None] | None = None  # called when a stop is booked

    def __post_init__(self) -> None:
        self.errors = sumo_errors(self.api)
        self.lot = self.netmap.lot
        self.out = Outcome()
        self.target: str | None = None  # the spot booked
        self.target_area: str | None = None

    # --- lot state, as the ego may know it --------------------------------------------
    def counter(self) -> int:
        """The lot's free-spot counter: the spots with a car in neither of their two areas
        (SUMO's parking occupancy counted per stall, so a sumo-reroute shadow in a held spot's
        twin area does not count twice)."""
        return sum(not self.traffic.spot_taken(s.id) for s in self.lot.spots)

    def free_spots_at(self, node: str) -> list[str]:
        return [
            f"{node}{side}"
            for side in self.lot.nodes[node].sides
            if not self.traffic.spot_taken(f"{node}{side}")
        ]

    def free_nodes(self) -> frozenset[str]:
        return frozenset(n for n in self.lot.spot_nodes if self.free_spots_at(n))

    # --- simulation -------------------------------------------------------------------
    def step(self) -> float:
        now = self.api.simulation.getTime()
        self.traffic.before_step(now, self.target)
        self.api.simulationStep()
        self.traffic.after_step(EGO)
        return self.api.simulation.getTime()

    def settle(self) -> None:
        """Step until the pre-filled cars are in their stalls, then warm up the traffic."""
        start = self.api.simulation.getTime()
        while self.traffic.unsettled:
            if self.step() - start > SETTLE_LIMIT_S:
                raise RuntimeError("the pre-filled cars did not all get into their stalls")
        if not self.traffic.frozen:
            end = self.api.simulation.getTime() + self.scenario.traffic.warmup_s
            while self.api.simulation.getTime() < end:
                self.step()

    def wait_at_gate(self) -> bool:
        """Hold the ego at the gate while the lot shows full; False if the patience ran out."""
        patience = self.scenario.episode.patience_s
        start = self.api.simulation.getTime()
        while self.counter() <= 0:
            if self.traffic.frozen or self.api.simulation.getTime() - start >= patience:
                self.out.search_time_s = patience
                self.out.outcome = "no_spot"
                return False
            self.step()
        return True

    def insert_ego(self, speed: float) -> None:
        vt = self.api.vehicletype
        vt.copy("DEFAULT_VEHTYPE", EGO_TYPE)
        vt.setMaxSpeed(EGO_TYPE, speed)
        vt.setSpeedDeviation(EGO_TYPE, 0.0)
        self.api.route.add("ego_start", ["entrance"])
        self.api.vehicle.add(EGO, "ego_start", typeID=EGO_TYPE, departSpeed="max")
        self.api.vehicle.setSpeedFactor(EGO, 1.0)
        start = self.api.simulation.getTime()
        while EGO not in self.api.vehicle.getIDList():
            if self.step() - start > SETTLE_LIMIT_S:
                raise RuntimeError("the ego could not be inserted at the entrance")

    def _gate_odometer(self) -> float:
        """The ego's odometer reading at the gate (the end of the ``entrance`` edge), read while
        the ego is still on that edge: ``drive_m`` counts from there, as the graph's path does
        from the entrance node."""
        veh = self.api.vehicle
        rest = self.api.lane.getLength(veh.getLaneID(EGO)) - veh.getLanePosition(EGO)
        return veh.getDistance(EGO) + rest

    def _through_gate(self, gate: list[float | None]) -> bool:
        """Track the gate: ``gate`` holds [odometer at the gate]; set to None once passed.
        True in the first step the ego is past the gate (the search starts then)."""
        if gate[0] is None:
            return False
        if self.api.vehicle.getRoadID(EGO) == "entrance":
            gate[0] = self._gate_odometer()
            return False
        return True

    def _finish_parked(self, start_time: float, odo0: float) -> None:
        veh = self.api.vehicle
        area = veh.getStops(EGO, 1)[0].stoppingPlaceID if veh.getStops(EGO, 1) else self.target_area
        spot = self.netmap.spot_of_area(area)
        self.out.parked_spot = spot
        self.out.parked_node = self.netmap.spot(spot).node
        self.out.outcome = "parked"
        self.out.search_time_s = self.api.simulation.getTime() - start_time
        self.out.drive_m = veh.getDistance(EGO) - odo0
        x, y = veh.getPosition(EGO)
        self.out.walk_m = math.dist((x, y), self.door_xy)

    def _finish_timeout(self, elapsed: float, odo0: float) -> Outcome:
        self.out.outcome = "timeout"
        self.out.search_time_s = elapsed
        self.out.drive_m = self.api.vehicle.getDistance(EGO) - odo0
        return self.out

    # --- the planner-driven ego -------------------------------------------------------
    def run_planner(
        self, make: Callable[[frozenset[str]], Planner], rng: np.random.Generator, timed_decide
    ) -> Outcome:
        out = self.out
        episode = self.scenario.episode
        if not self.wait_at_gate():
            return out
        self.insert_ego(episode.speed_mps)
        veh = self.api.vehicle
        start_time = self.api.simulation.getTime()
        odo0 = self._gate_odometer()
        gate: list[float | None] = [odo0]
        counter = self.counter()
        out.free_at_entry = counter
        out.free_nodes_at_entry = self.free_nodes()
        planner = make(out.free_nodes_at_entry)
        sees_truth = strategy(planner.name).needs_truth
        truth = out.free_nodes_at_entry
        knowledge = Knowledge.at_entrance(counter)
        expected: str | None = None
        lap_done_at: float | None = None
        edge = "entrance"

        def decide(knowledge: Knowledge, edge: str) -> tuple[Knowledge, str | None, bool]:
            """Ask the planner until it gives a move, a park that books, or the lap gives out.

            Returns (knowledge, the next node or None, whether the lap gave out). A park that
            cannot be booked (the spots were taken, or the ego can no longer stop for them) is a
            replan: the ego senses again what it can still book here, reads the counter again,
            and the planner decides once more. A complete lap starts a new one (the patience
            clock runs from the first); only a planner that never moves is an error.
            """
            nonlocal lap_done_at, truth
            unbookable: set[str] = set()  # where a park failed at this instant
            for _ in range(DECISION_LIMIT):
                if self.on_decision is not None:
                    self.on_decision(self, knowledge)
                decision = timed_decide(planner, knowledge, rng, out.times)
                out.approximate |= decision.approximate
                if decision.park:
                    if self.book(knowledge.here, edge):
                        return knowledge, None, False
                    out.replans += 1
                    unbookable.add(knowledge.here)
                    if sees_truth:
                        # the oracle's truth (taken at entry) is out of date here: it sees so
                        truth = truth - {knowledge.here}
                        observe_truth(planner, truth)
                    # book() tried every free spot here: none is left that the ego can stop for
                    knowledge = knowledge.sense_again(
                        0, self.api.simulation.getTime() - start_time
                    ).with_counter(self.counter())
                    continue
                if decision.next is not None:
                    veh.setRoute(
                        EGO, [edge, *self.netmap.move_edges(knowledge.here, decision.next)]
                    )
                    return knowledge, decision.next, False
                # the lap is complete without parking
                if self.traffic.frozen:
                    return knowledge, None, True
                if lap_done_at is None:
                    lap_done_at = self.api.simulation.getTime()
                out.laps += 1
                knowledge = knowledge.new_lap().with_counter(self.counter())
                if sees_truth:  # the oracle looks again, as at the entry
                    truth = self.free_nodes() - unbookable
                    observe_truth(planner, truth)
            raise RuntimeError(
                f"the planner gave no move in {DECISION_LIMIT} decisions at {knowledge.here}"
                " (a livelock)"
            )

        out.cycles += 1  # the entrance: the first node where the ego decides
        knowledge, expected, gave_out = decide(knowledge, edge)
        last_edge = edge
        while True:
            if gave_out:
                out.outcome = "no_spot"
                out.search_time_s = self.api.simulation.getTime() - start_time + episode.patience_s
                out.drive_m = veh.getDistance(EGO) - odo0
                return out
            now = self.step()
            if EGO not in self.api.vehicle.getIDList():
                raise RuntimeError(f"the ego left the network on {last_edge}")
            if self._through_gate(gate):  # the search starts
                start_time, odo0, gate[0] = now, gate[0], None
            if self.target is not None:
                if veh.isStoppedParking(EGO):
                    self._finish_parked(start_time, odo0)
                    return out
                if self._target_taken():
                    out.replans += 1
                    veh.replaceStop(EGO, 0, "")
                    self.target = self.target_area = None
                    free = len(self.free_spots_at(knowledge.here))
                    knowledge = knowledge.sense_again(free, now - start_time).with_counter(
                        self.counter()
                    )
                    knowledge, expected, gave_out = decide(knowledge, last_edge)
                    continue
            elapsed = now - start_time
            if elapsed > SEARCH_LIMIT_S:
                return self._finish_timeout(elapsed, odo0)
            if lap_done_at is not None and now - lap_done_at > episode.patience_s:
                out.outcome = "no_spot"
                out.search_time_s = elapsed
                out.drive_m = veh.getDistance(EGO) - odo0
                return out
            edge = veh.getRoadID(EGO)
            if edge == last_edge or edge.startswith(":"):
                continue
            last_edge = edge
            node = self.netmap.node_of_edge(edge)
            if node is None:
                continue
            if node != expected:
                raise RuntimeError(f"the ego arrived at {node}, expected {expected}")
            out.path.append(node)
            if out.cycles >= episode.max_cycles:  # a decision is due here, and none is left
                return self._finish_timeout(elapsed, odo0)
            out.cycles += 1
            knowledge = knowledge.arrive(
                node, len(self.free_spots_at(node)), self.counter(), elapsed
            )
            knowledge, expected, gave_out = decide(knowledge, edge)

    def book(self, node: str, edge: str) -> bool:
        """Book a stop at a free spot of ``node`` beside ``edge``; False if none can be reached."""
        heading = edge.rsplit(".", 1)[1]
        for spot in self.free_spots_at(node):
            area = f"{spot}.{heading}"
            try:
                self.api.vehicle.setParkingAreaStop(EGO, area, duration=PARK_DURATION_S)
            except self.errors:
                continue
            self.target, self.target_area = spot, area
            if self.on_booked is not None:
                self.on_booked(self, spot)
            return True
        return False

    def _target_taken(self) -> bool:
        pa = self.api.parkingarea
        return any(pa.getVehicleCount(a) > 0 for a in self.netmap.areas_of_spot(self.target))

    # --- SUMO's own search ------------------------------------------------------------
    def run_reroute(self) -> Outcome:
        """The ego heads for the area nearest the gate; SUMO's rerouter does the rest.

        Measured as the planners are: a cycle at the entrance and at each node entered, the
        cycle limit checked on entering a node, and the lap rule. A lap is complete when the
        ego reaches a connector having driven every aisle since the lap began; with frozen
        traffic that ends the search (``no_spot``, the patience added, as for the planners),
        otherwise the ego drives on and gives up ``patience_s`` after the first complete lap.
        An ego that SUMO sends out through the gate (or off the net) gives up there, with the
        patience added.
        """
        out = self.out
        episode = self.scenario.episode
        if not self.wait_at_gate():
            return out
        sim = self.api.simulation
        best = None
        for area in self.netmap.all_areas:
            edge = self.netmap.lane_of_area(area).rsplit("_", 1)[0]
            route = sim.findRoute("entrance", edge)
            if route.edges and (best is None or route.length < best[0] - 1e-9):
                best = (route.length, area, tuple(route.edges))
        _, area, edges = best
        self.insert_ego(episode.speed_mps)
        veh = self.api.vehicle
        veh.setRoute(EGO, list(edges))
        veh.setParkingAreaStop(EGO, area, duration=PARK_DURATION_S)
        self.target_area = area
        start_time = sim.getTime()
        odo0 = self._gate_odometer()
        odometer = veh.getDistance(EGO)
        gate: list[float | None] = [odo0]
        counter = self.counter()
        out.free_at_entry = counter
        out.free_nodes_at_entry = self.free_nodes()
        knowledge = Knowledge.at_entrance(counter)
        out.cycles += 1  # the entrance
        if self.on_decision is not None:
            self.on_decision(self, knowledge)
        lap_done_at: float | None = None
        last_edge = "entrance"
        reroutes = 0

        def give_up(elapsed: float, waited: float) -> Outcome:
            out.outcome, out.replans = "no_spot", reroutes
            out.search_time_s = elapsed + waited
            out.drive_m = odometer - odo0
            return out

        while True:
            now = self.step()
            elapsed = now - start_time
            if EGO not in self.api.vehicle.getIDList():  # SUMO took it off the net
                return give_up(elapsed, episode.patience_s)
            odometer = veh.getDistance(EGO)
            if self._through_gate(gate):  # the search starts
                start_time, odo0, gate[0] = now, gate[0], None
                elapsed = 0.0
            if veh.isStoppedParking(EGO):
                out.replans = reroutes
                self._finish_parked(start_time, odo0)
                return out
            reroutes = max(reroutes, int(veh.getParameter(EGO, "parking.rerouteCount") or 0))
            if elapsed > SEARCH_LIMIT_S:
                out.replans = reroutes
                return self._finish_timeout(elapsed, odo0)
            if lap_done_at is not None and now - lap_done_at > episode.patience_s:
                return give_up(elapsed, 0.0)
            edge = veh.getRoadID(EGO)
            if edge == last_edge or edge.startswith(":"):
                continue
            last_edge = edge
            if edge in ("exit", "leave"):  # sent out through the gate
                return give_up(elapsed, episode.patience_s)
            node = self.netmap.node_of_edge(edge)
            if node is None:
                continue
            out.path.append(node)
            if out.cycles >= episode.max_cycles:
                out.replans = reroutes
                return self._finish_timeout(elapsed, odo0)
            out.cycles += 1
            knowledge = knowledge.arrive(
                node, len(self.free_spots_at(node)), self.counter(), elapsed
            )
            if self.on_decision is not None:
                self.on_decision(self, knowledge)
            if self.lot.aisle_of(node) is None and not knowledge.unvisited_aisles(self.lot):
                # every aisle driven in this lap without parking
                if self.traffic.frozen:
                    return give_up(elapsed, episode.patience_s)
                if lap_done_at is None:
                    lap_done_at = now
                out.laps += 1
                knowledge = knowledge.new_lap()
