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
