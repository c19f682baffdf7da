"""Knowledge states given as JSON (SPEC section 9), checked, and answered by one decision."""

from __future__ import annotations

import json
import time
from collections.abc import Mapping
from typing import Any

from parksim.knowledge import Knowledge
from parksim.lot import ENTRANCE, Lot
from parksim.occupancy import PLANNER_STREAM, stream
from parksim.planners import SOLVERS, STRATEGIES, make_planner
from parksim.scenario import Scenario, ScenarioError, load_scenario, parse_scenario

STATE_KEYS = {
    "scenario",
    "layout",
    "costs",
    "planner",
    "strategy",
    "solver",
    "path",
    "seen",
    "counter",
    "seed",
}


class StateError(ValueError):
    """A decision state that cannot be used; the message names the key and the problem."""


def _fail(source: str, key: str, message: str) -> StateError:
    return StateError(f"{source}: {key}: {message}")


def check_path(lot: Lot, path: list[str], source: str = "<state>") -> None:
    """A legal drive from the entrance: admissible moves only, no aisle twice."""
    if not path or path[0] != ENTRANCE:
        raise _fail(source, "path", f"must start at {ENTRANCE!r}, got {path[:1]}")
    entered: set[int] = set()
    for i, nid in enumerate(path):
        if nid not in lot.nodes:
            raise _fail(source, "path", f"{nid!r} is not a node of the lot")
        if i == 0:
            continue
        prev = path[i - 2] if i > 1 else None
        if nid not in lot.next_nodes(prev, path[i - 1]):
            raise _fail(source, "path", f"{path[i - 1]} -> {nid} is not an admissible move")
        row = lot.aisle_of(nid)
        if row is not None and lot.aisle_of(path[i - 1]) is None:
            if row in entered:
                raise _fail(source, "path", f"drives aisle {row} twice (at {nid})")
            entered.add(row)


def knowledge_from_state(lot: Lot, state: Mapping[str, Any], source: str = "<state>") -> Knowledge:
    path = state.get("path", [ENTRANCE])
    if not isinstance(path, list) or not all(isinstance(n, str) for n in path):
        raise _fail(source, "path", f"expected a list of node ids, got {path!r}")
    check_path(lot, path, source)
    seen = state.get("seen", {})
    if not isinstance(seen, dict):
        raise _fail(source, "seen", f"expected a table of node id -> free spots, got {seen!r}")
    for nid, free in seen.items():
        if nid not in path:
            raise _fail(
                source, "seen", f"{nid!r} is not on the path (only driven nodes are sensed)"
            )
        if (
            isinstance(free, bool)
            or not isinstance(free, int)
            or not 0 <= free <= lot.capacity(nid)
        ):
            raise _fail(
                source, "seen", f"{nid}: expected 0..{lot.capacity(nid)} free spots, got {free!r}"
            )
    for nid in path:
        if lot.nodes[nid].kind == "spot" and lot.capacity(nid) > 0 and nid not in seen:
            raise _fail(source, "seen", f"no entry for {nid}, a spot node on the path")
    counter = state.get("counter")
    if isinstance(counter, bool) or not isinstance(counter, int) or counter < 0:
        raise _fail(source, "counter", f"expected a whole number >= 0, got {counter!r}")
    if counter > lot.n_spots:
        raise _fail(source, "counter", f"{counter} free spots, but the lot holds {lot.n_spots}")
    knowledge = Knowledge.at_entrance(counter)
    for nid in path[1:]:
        knowledge = knowledge.arrive(nid, int(seen.get(nid, 0)), counter)
    seen_free = knowledge.free_seen_in_lap()
    if counter < seen_free:
        raise _fail(
            source,
            "counter",
            f"{counter} contradicts the {seen_free} free spots sensed on the path",
        )
    room = seen_free + sum(lot.capacity(n) for n in knowledge.unvisited_spot_nodes(lot))
    if counter > room:
        raise _fail(
            source,
            "counter",
            f"{counter} free spots cannot fit: {seen_free} seen plus {room - seen_free} unvisited",
        )
    return knowledge


def _scenario(state: Mapping[str, Any], source: str) -> Scenario:
    if "scenario" in state and "layout" in state:
        raise _fail(source, "scenario", "give a scenario file or an inline layout, not both")
    try:
        if "scenario" in state:
            if not isinstance(state["scenario"], str):
                raise _fail(source, "scenario", f"expected a file path, got {state['scenario']!r}")
            return load_scenario(state["scenario"])
        if "layout" in state:
            inline = {k: state[k] for k in ("layout", "costs", "planner") if k in state}
            return parse_scenario(inline, f"{source} (inline)")
    except ScenarioError as err:
        raise StateError(str(err)) from None
    raise _fail(source, "scenario", "missing: name a scenario file or give a layout inline")


def decide_from_json(text: str, source: str = "<state>") -> dict:
    """Answer one decision for a JSON state; returns the JSON-ready answer."""
    try:
        state = json.loads(text)
    except json.JSONDecodeError as err:
        raise StateError(f"{source}: malformed JSON: {err}") from None
    if not isinstance(state, dict):
        raise StateError(f"{source}: expected a JSON object, got {type(state).__name__}")
    unknown = sorted(set(state) - STATE_KEYS)
    if unknown:
        raise StateError(
            f"{source}: unknown key {unknown[0]} (known: {', '.join(sorted(STATE_KEYS))})"
        )
    scenario = _scenario(state, source)
    strategy = state.get("strategy", scenario.strategy)
    if strategy == "oracle" or strategy not in STRATEGIES:
        choices = ", ".join(s for s in STRATEGIES if s != "oracle")
        raise _fail(
            source,
            "strategy",
            f"unknown or unusable strategy {strategy!r}; choose one of {choices}",
        )
    solver = state.get("solver", scenario.planner.solver)
    if solver not in SOLVERS:
        raise _fail(
            source, "solver", f"unknown solver {solver!r}; choose one of {', '.join(SOLVERS)}"
        )
    seed = state.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise _fail(source, "seed", f"expected a whole number >= 0, got {seed!r}")
    ctx = scenario.context(solver)
    knowledge = knowledge_from_state(ctx.lot, state, source)
    planner = make_planner(strategy, ctx)
    start = time.perf_counter()
    decision = planner.decide(knowledge, stream(seed, PLANNER_STREAM))
    answer = decision.to_json()
    answer["ms"] = round((time.perf_counter() - start) * 1000.0, 3)
    return answer


__all__ = ["StateError", "decide_from_json", "knowledge_from_state", "check_path"]
