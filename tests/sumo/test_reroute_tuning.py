"""The ``[reroute]`` keys reach SUMO: tuning its parking search changes where the ego parks."""

from __future__ import annotations

import pytest

from parksim.episodes import run_episode
from parksim.sumo.reroute import vehicle_params

pytestmark = pytest.mark.sumo

LAYOUT = {"rows": 3, "columns": 6, "row_gap": 19.0, "col_gap": 2.7}
OCCUPANCY = {"mode": "random", "free_count": 3}


def _run(inline, seed: int, **reroute):
    sc = inline(LAYOUT, OCCUPANCY, reroute=reroute) if reroute else inline(LAYOUT, OCCUPANCY)
    return run_episode(sc, "sumo-reroute", seed, "sumo")


def test_at_sumos_defaults_nothing_is_set(inline):
    assert vehicle_params(inline(LAYOUT, OCCUPANCY).reroute) == {}
    tuned = inline(LAYOUT, OCCUPANCY, reroute={"distancefrom_weight": 1.0, "anywhere": 2})
    assert vehicle_params(tuned.reroute) == {
        "parking.distancefrom.weight": "1.0",
        "parking.anywhere": "2",
    }


@pytest.mark.parametrize("seed", [0, 7])
def test_a_changed_weight_changes_the_chosen_area(inline, seed: int):
    """Visible areas, scored by distance to (SUMO's default) or by distance from the area to
    the end of the route (the exit): another free area wins (on seeds whose free areas are not
    both nearest and nearest the exit)."""
    near = _run(inline, seed, visible=True)
    toward_exit = _run(inline, seed, visible=True, distanceto_weight=0.0, distancefrom_weight=1.0)
    assert near.outcome == toward_exit.outcome == "parked"
    assert near.parked_node != toward_exit.parked_node


def test_visible_areas_send_the_ego_straight_to_a_free_one(inline):
    """Invisible areas count as free until the ego reaches them, so it is rerouted again and
    again; once their occupancy is shown, one reroute takes it to a free area."""
    blind = _run(inline, 1)
    shown = _run(inline, 1, visible=True)
    assert blind.outcome == shown.outcome == "parked"
    assert shown.replans == 1 < blind.replans
    assert shown.drive_m < blind.drive_m


def test_parksim_keys_lists_sumos_parameters_with_sumos_defaults(capsys):
    from parksim.cli import main

    assert main(["keys"]) == 0
    out = capsys.readouterr().out
    section = out[out.index("[reroute]") :].split("\n\n")[0]
    for key, param, default in [
        ("memory_s", "parking.memory", "600"),
        ("anywhere", "parking.anywhere", "-1"),
        ("frustration", "parking.frustration", "100"),
        ("knowledge", "parking.knowledge", "0"),
        ("distanceto_weight", "parking.distanceto.weight", "1"),
        ("timefrom_weight", "parking.timefrom.weight", "0"),
    ]:
        line = next(li for li in section.splitlines() if li.split()[0] == key)
        assert param in line and f"(SUMO: {default})" in line, line
    assert "visible" in section and "default False" in section
