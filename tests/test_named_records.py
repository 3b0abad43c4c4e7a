"""The compiled kernels' parameters by name (issue 26): every slot of the control volume's parameter array and of the
drilling kernel's records, statistics and state has one name, defined once next to its packer; the readers take
the names, never a number; and the named records reach the compiled kernel and come back (its final state is the
Python function's)."""

import inspect
import math
import re

import numpy as np
import pytest

from pmcalc import Q_
from pmcalc.control_volume import MotorModel, compiled
from pmcalc.drillstring import Drillstring
from pmcalc.dynamics import drill_si, kernel, motor, mudline
from pmcalc.dynamics.bit import BitTorques, bit
from pmcalc.dynamics.simulate import mud_line

N, PS, PE = Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")


# -- the control volume's parameter array ----------------------------------------------------------------------
def test_every_slot_of_the_layout_has_its_constant():
    gaps = {prefix + name for prefix in compiled.GAPS for name in compiled.GAP_FIELDS}
    for name in compiled.LAYOUT:
        if name not in gaps:
            assert getattr(compiled, "I_" + name.upper()) == compiled.LAYOUT.index(name), name
    blocks = {"p_": compiled.I_PISTON_GAP, "g_": compiled.I_GLAND, "b_": compiled.I_SECOND_GAP}
    for prefix, start in blocks.items():
        for name in compiled.GAP_FIELDS:
            offset = getattr(compiled, "GAP_" + name.upper())
            assert start + offset == compiled.LAYOUT.index(prefix + name), prefix + name
    assert len(compiled.LAYOUT) == 50 and len(set(compiled.LAYOUT)) == 50
    assert [compiled.LAW_HARMONIC, compiled.LAW_CYCLOIDAL, compiled.LAW_POLYNOMIAL345] == [
        compiled.LAWS.index(n) for n in ("harmonic", "cycloidal", "polynomial345")]
    with pytest.raises(KeyError, match="'Q' is not one of LAYOUT"):
        compiled.slot("Q")


def test_the_model_packs_its_values_at_their_names():
    m = MotorModel.from_data()
    op = m.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    p, _ = m.compiled_si(op)
    assert p[compiled.I_OMEGA] == op.omega == pytest.approx(200 * 2 * math.pi / 60, rel=1e-15)
    assert p[compiled.I_P_S] == op.P_s == pytest.approx(2600 * 6894.757293168361, rel=1e-15)
    assert p[compiled.I_P_E] == op.P_e and p[compiled.I_FLOOR] == op.fluid.floor
    assert p[compiled.I_S] == m.module.cam.stroke_si and p[compiled.I_M] == m.module.cam.harmonics
    assert p[compiled.I_LAW] == compiled.LAWS.index(m.module.cam.law)
    gland, _, _ = m.gaps()["gland"].packed(op.rho, op.mu, op.yield_stress)
    block = p[compiled.I_GLAND:compiled.I_GLAND + len(compiled.GAP_FIELDS)]
    assert np.array_equal(block, gland)
    assert np.array_equal(compiled.pack_gap(dict(zip(compiled.GAP_FIELDS, gland, strict=True))), gland)
    # with only one gap across the piston the second is shut
    assert p[compiled.I_SECOND_GAP + compiled.GAP_MODE] == compiled.GAP_SHUT


def test_pack_names_what_is_missing_or_unknown():
    values = {name: 1.0 for name in compiled.LAYOUT}
    assert np.array_equal(compiled.pack(values), np.ones(50))
    with pytest.raises(KeyError, match=r"missing compiled parameters \['omega'\]"):
        compiled.pack({k: v for k, v in values.items() if k != "omega"})
    with pytest.raises(KeyError, match=r"compiled parameters \['omega_2'\] are not in LAYOUT"):
        compiled.pack(values | {"omega_2": 1.0})
    with pytest.raises(KeyError, match="must be exactly GAP_FIELDS'"):
        compiled.pack_gap({"kx": 1.0})


def test_the_kernels_read_no_slot_by_number():
    src = inspect.getsource(compiled)
    assert not re.findall(r"\bp\[\s*\d", src) and not re.findall(r"\bp\[o \+ \d", src)
    for name in ("_beta", "rhs_jac", "gap"):
        assert "I_" in inspect.getsource(getattr(compiled, name).py_func) or name == "gap"
    assert "p[o + GAP_MODE]" in inspect.getsource(compiled.gap.py_func)


# -- the mud line's arrays ---------------------------------------------------------------------------------------
def test_the_line_arrays_are_a_named_record():
    line = mud_line(Drillstring.from_data())
    a = line.arrays()
    assert isinstance(a, mudline.LineArrays) and len(a) == 13
    for law in mudline.FRICTION_LAWS:
        row = getattr(mudline, "LAW_" + law.upper())
        assert np.array_equal(a.per_length[row], getattr(line, law) / line.lengths)
    assert a.c_s == line.standpipe_compliance and a.inv_h == (mudline.TABLE_POINTS - 1) / mudline.TABLE_FLOW
    assert np.array_equal(a.compress, line.areas / line.effective_moduli)
    for name in mudline.LINE_COLUMNS:
        const = {"standpipe_pressure": "LC_STANDPIPE_PRESSURE", "bottom_pressure": "LC_BOTTOM_PRESSURE",
                 "bottom_flow": "LC_BOTTOM_FLOW"}.get(name, "LC_" + name.upper())
        assert getattr(mudline, const) == mudline.LINE_COLUMNS.index(name)
    # the line alone, a held flow at its bottom from rest: the record's columns by name
    q = Q_(50, "gpm").to("m**3/s").m
    out, _ = mudline.run_line(line, 0.5, (np.array([0.0]), np.array([q])), (np.array([0.0]), np.array([q])))
    assert out.shape[1] == len(mudline.LINE_COLUMNS)
    assert out[-1, mudline.LC_TIME] == pytest.approx(0.5, rel=1e-12)
    assert np.all(out[1:, mudline.LC_BOTTOM_FLOW] == q)
    assert out[-1, mudline.LC_PUMPED] == pytest.approx(q * 0.5, rel=1e-12)


# -- the drilling kernel's records -------------------------------------------------------------------------------
def test_the_columns_statistics_and_state_have_their_constants():
    for name in kernel.COLUMNS:
        assert getattr(kernel, "COL_" + name.upper()) == kernel.COLUMNS.index(name)
    for name in kernel.STATS:
        assert getattr(kernel, "ST_" + name.upper()) == kernel.STATS.index(name)
    for name in kernel.STATE:
        assert getattr(kernel, "X_" + name.upper()) == kernel.STATE.index(name)
    assert (kernel.LS_P, kernel.LS_Q) == (0, 1) and kernel.LINE_STATE[kernel.LS_Y:kernel.LS_Y + 3] == (
        "y_1", "y_2", "y_3")
    src = inspect.getsource(kernel.run.py_func)
    assert not re.findall(r"(stats|state|line)\[\d", src) and not re.findall(r"out\[row, \d", src)
    assert list(inspect.signature(kernel.run.py_func).parameters) == ["clock", "chain", "top", "motor", "pumps",
                                                                      "mud", "bit", "state"]


def test_the_near_index_is_the_index():
    assert "_index(grid, x)" in inspect.getsource(kernel._index_near.py_func)
    grid = np.array([0.0, 1.0, 2.5, 4.0])
    for x in (-1.0, 0.0, 0.3, 1.0, 2.4999, 2.5, 3.9, 4.0, 7.0):
        for j in range(3):
            assert kernel._index_near(grid, x, j) == kernel._index(grid, x)
    j, f = kernel._index_near(grid, math.nan, 1)
    assert j == 0 and math.isnan(f)


def test_the_bit_law_is_a_named_record():
    b = bit()
    W = Q_(3, "klbf").to("N").m
    t = b.constants_si(W)
    assert isinstance(t, BitTorques) and tuple(t) == (t.cutting, t.static, t.kinetic, t.depth)
    assert t.static > t.kinetic > 0 and t.cutting > 0 and t.depth > 0
    assert b.torque_si(0.0, W) == pytest.approx(t.cutting + t.static, rel=1e-15)


def test_the_final_state_comes_back_as_the_python_functions():
    # the compiled kernel moves the state's arrays on in place, as its Python source does (a write to an array the
    # compiler did not see come from the argument would be lost: the rotor's and the line's state at the end)
    FLOW, W, w = Q_(50, "gpm").to("m**3/s").m, Q_(3, "klbf").to("N").m, Q_(30, "rpm").to("rad/s").m
    string, table, b = Drillstring.from_data(), motor("ideal motor"), bit()

    def one(v):
        return np.array([0.0]), np.array([v])

    nodes = string.elements_si(10.0)[2].size
    start = (np.zeros(nodes), np.zeros(nodes), np.array([1.0, 20.0, 0.0, 0.0]))  # the rotor turning at 20 rad/s

    def run():
        state = tuple(np.array(x, copy=True) for x in start)
        return drill_si(table, string, b, FLOW, one(W), one(w), 0.04, settle=0.0, ramp=0.0, start=state)

    out, stats, _, fin = run()
    assert isinstance(fin, kernel.State)
    original = kernel.run
    kernel.run = original.py_func
    try:
        out_py, stats_py, _, fin_py = run()
    finally:
        kernel.run = original
    assert fin.motor[kernel.X_STANDPIPE_PRESSURE] == fin.line[kernel.LS_P, 0] > 1e4  # Pa: the pumps' flow at full
    assert fin.motor[kernel.X_ROTOR_ANGLE] > 1.0 and np.any(fin.line[kernel.LS_Q] != 0)
    for a, a_py in zip(fin, fin_py, strict=True):
        assert a == pytest.approx(a_py, rel=1e-9, abs=1e-9 * np.max(np.abs(a_py)))
    assert out[-1, kernel.COL_STANDPIPE_PRESSURE] == pytest.approx(out_py[-1, kernel.COL_STANDPIPE_PRESSURE],
                                                                  rel=1e-9)
    assert stats["steps"] == stats_py["steps"] > 0
