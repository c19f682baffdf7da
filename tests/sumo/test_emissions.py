"""The ego's CO2 and fuel from SUMO's emission model, from the gate to the stop."""

from __future__ import annotations

import math

import pytest

from parksim.episodes import run_episode

pytestmark = pytest.mark.sumo


def test_the_search_emits_more_the_longer_it_drives(scenario):
    iva = scenario("paper_iva")
    guarded = run_episode(iva, "guarded", 0, "sumo", traffic=False)
    prudent = run_episode(iva, "prudent", 0, "sumo", traffic=False)
    assert guarded.outcome == prudent.outcome == "parked"
    assert 0 < guarded.co2_g and 0 < guarded.fuel_g < guarded.co2_g  # petrol: ~3.2 g CO2 per g
    assert prudent.drive_m > guarded.drive_m and prudent.co2_g > guarded.co2_g
    # a petrol car at walking pace: of the order of 1 g of CO2 per second of search
    assert 0.3 < guarded.co2_g / guarded.search_time_s < 5


def test_the_emission_class_is_selectable(scenario):
    iva = scenario("paper_iva")
    petrol = run_episode(iva, "guarded", 0, "sumo", traffic=False)
    electric = run_episode(iva, "guarded", 0, "sumo", traffic=False, emission_class="HBEFA4/PC_BEV")
    assert electric.path == petrol.path and electric.co2_g == 0.0 < petrol.co2_g


def test_the_graph_backend_has_no_emissions(scenario):
    record = run_episode(scenario("paper_iva"), "guarded", 0, "graph")
    assert math.isnan(record.co2_g) and math.isnan(record.fuel_g)


def test_the_scenario_key_sets_the_class_in_sumo(scenario):
    """``[episode] emission_class`` reaches SUMO: a diesel drives the same path, emits other
    CO2 and burns less fuel per gram of CO2 than the default petrol car."""
    from dataclasses import replace

    iva = scenario("paper_iva")
    diesel = replace(iva, episode=replace(iva.episode, emission_class="HBEFA4/PC_diesel_Euro-6d"))
    petrol = run_episode(iva, "guarded", 0, "sumo", traffic=False)
    burnt = run_episode(diesel, "guarded", 0, "sumo", traffic=False)
    assert burnt.path == petrol.path and burnt.drive_m == petrol.drive_m
    assert burnt.co2_g != petrol.co2_g and burnt.co2_g > 0
    assert burnt.fuel_g / burnt.co2_g < petrol.fuel_g / petrol.co2_g


def test_the_known_classes_are_those_sumo_lists():
    from parksim.emission_classes import DEFAULT_EMISSION_CLASS, EMISSION_CLASSES
    from parksim.sumo.emissions import listed_by_sumo

    assert EMISSION_CLASSES == listed_by_sumo(), "run scripts/list_emission_classes.py"
    assert DEFAULT_EMISSION_CLASS in EMISSION_CLASSES


def test_an_unknown_class_is_one_line_and_exit_2(tmp_path, capsys):
    from parksim.cli import main

    path = tmp_path / "bad.toml"
    path.write_text(
        '[layout]\nrows = 2\ncolumns = 4\n[episode]\nemission_class = "HBEFA4/PC_petrol_Euro4"\n'
    )
    assert main(["run", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "episode.emission_class" in err[0], err
    assert "did you mean HBEFA4/PC_petrol_Euro-4?" in err[0], err
