"""Chapter 7's precomputed stick-slip maps (pmcalc.dynamics.maps) and the piston motors' tables
(pmcalc.dynamics.motors): current, and equal to a fresh run."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from pmcalc import Q_
from pmcalc.dynamics import drill, maps, motors


def test_the_stored_maps_are_current():
    # fails when a data file's number, a model's code or a version changed since tools/drilling_maps.py ran
    stored = maps.load()
    assert list(stored) == [name or "no motor" for name in maps.MAP_MOTORS]
    for m in stored.values():
        assert m["index"].shape == (len(maps.WEIGHTS), len(maps.SPEEDS))
        np.testing.assert_allclose(m["weight_on_bit"].m, maps.WEIGHTS, rtol=1e-12)


@pytest.mark.parametrize("name, i, j", [("axial motor, 3 modules", 2, 2), ("PDM 288-56-3", 0, 5), (None, 9, 0)])
def test_a_stored_point_is_a_fresh_run(name, i, j):
    m = maps.load()[name or "no motor"]
    sim = drill(name, flow_rate=Q_(maps.FLOW, "gpm"), weight_on_bit=Q_(maps.WEIGHTS[i], "klbf"),
                surface_speed=Q_(maps.SPEEDS[j], "rpm"), duration=Q_(maps.DURATION, "s"))
    stored = m["index"][i, j]
    assert (math.isnan(stored) and math.isnan(sim.stick_slip_index)) or stored == pytest.approx(sim.stick_slip_index,
                                                                                               rel=1e-9)
    assert m["stalled"][i, j] == sim.stalled and m["above_rating"][i, j] == sim.above_rating


def test_stale_maps_are_refused(tmp_path):
    path = tmp_path / "maps.json"
    path.write_text('{"inputs_hash": "0000", "maps": {}}')
    with pytest.raises(maps.StaleMapsError, match="is stale .* run .venv/bin/python tools/drilling_maps.py"):
        maps.load(path)
    with pytest.raises(maps.StaleMapsError, match="not found"):
        maps.load(tmp_path / "missing.json")


# -- the piston motors' tables (pmcalc.dynamics.motors: data/motor_tables.json) ------------------------------------

def test_the_stored_motor_tables_are_current():
    # fails when a data file's number, a model's code below the dynamics or a version changed since
    # tools/drilling_maps.py ran: motor() then computes every table again (the same tables, some 15 s slower)
    temperature, tables = motors.load_tables()
    assert list(tables) == list(motors.STORED_MOTORS) == list(motors.PISTON_MOTORS)
    assert temperature == motors.motor("PDM 288-56-3").rating.temperature.to("degC").m == 20.0
    for name, t in tables.items():
        assert t.torque.shape == (361, len(motors.CHAMBER_SPEEDS_RPM) + 1, len(motors.CHAMBER_PRESSURES_PSI) + 1)
        # motor() hands out the stored table (the same numbers, read in a millisecond)
        np.testing.assert_array_equal(motors.motor(name).torque, t.torque)


@pytest.mark.parametrize("name", motors.STORED_MOTORS)
def test_a_stored_table_is_a_computed_one(name):
    # number for number: the stored table is what the control-volume model and the rating compute now
    stored, computed = motors.load_tables()[1][name], motors.compute_table(name)
    for key in ("phi", "omega", "dp", "torque", "flow"):
        np.testing.assert_array_equal(getattr(stored, key), getattr(computed, key), err_msg=key)
    for key in ("name", "rotor_inertia", "relief_pressure", "displacement", "kind", "provenance", "stroke_angle"):
        assert getattr(stored, key) == getattr(computed, key), key
    assert stored.rating == computed.rating and len(stored.rating.checks) > 0
    assert [str(c) for c in stored.rating.checks] == [str(c) for c in computed.rating.checks]


def test_stale_tables_are_refused(tmp_path):
    path = tmp_path / "tables.json"
    path.write_text('{"inputs_hash": "0000", "tables": {}}')
    with pytest.raises(motors.StaleTablesError, match="is stale .* run .venv/bin/python tools/drilling_maps.py"):
        motors.load_tables(path)
    with pytest.raises(motors.StaleTablesError, match="not found"):
        motors.load_tables(tmp_path / "missing.json")
    with pytest.raises(ValueError, match="are not the stored motors"):
        motors.save_tables({"ideal motor": motors.motor("ideal motor")}, tmp_path / "t.json")


def test_the_tables_hash_covers_what_they_import():
    # the hash covers the layers below the dynamics and motors.py itself: a sibling module motors.py imported
    # would change the tables without changing their hash
    tree = ast.parse(Path(motors.__file__).read_text())
    siblings = [n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level == 1]
    assert siblings == []


def test_every_table_is_c_ordered():
    # one memory layout: the drilling step is compiled once for every motor, not once per layout
    assert all(motors.motor(name).torque.flags.c_contiguous and motors.motor(name).flow.flags.c_contiguous
               for name in motors.MOTORS)


def test_a_fortran_ordered_table_is_refused():
    import dataclasses

    table = motors.motor(next(iter(motors.MOTORS)))
    with pytest.raises(ValueError, match="torque table must be C-ordered"):
        dataclasses.replace(table, torque=np.asfortranarray(table.torque))
