"""The precomputed studies: computed from the current data (their inputs' hash), their indices where physics says
what they must be, and the studies' functions on a tiny sample."""

import importlib.util
import json
import math
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from pmcalc import Q_, sensitivity, strength
from pmcalc.control_volume.rotary import RotaryMotorModel
from pmcalc.core.data import data_dir
from pmcalc.rotary import RotaryModule

ROOT = Path(__file__).resolve().parents[1]


def _tool(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def studies():
    return json.loads((data_dir() / "sensitivity.json").read_text())["studies"]


def test_the_sensitivity_file_is_computed_from_the_current_data(studies):
    # each study's hash covers every data file its motor is built from
    assert set(sensitivity.FILES["rotary"]) >= {"rotary_module.toml", "rotary_control_volume.toml",
                                                 "control_volume.toml"}
    assert set(sensitivity.FILES["axial"]) >= {"axial_module.toml", "control_volume.toml", "rocks.csv"}
    assert {label.split(",")[0] for label in studies} == {"axial", "rotary"}
    for label, record in studies.items():
        kind = "rotary" if label.startswith("rotary") else "axial"
        assert record["inputs_hash"] == sensitivity.inputs_hash(kind, record["samples"], 0, record["replicates"]), (
            f"data/sensitivity.json's {label!r} is stale: run .venv/bin/python tools/sensitivity_study.py")
        names = list(sensitivity.axial_parameters() if kind == "axial" else sensitivity.rotary_parameters())
        assert record["names"] == names
        assert record["replicates"] >= 2  # the intervals are the replicates' (pmcalc.uncertainty.replicated)
        assert record["evaluations"] == record["replicates"] * record["samples"] * (len(names) + 2)
        # the bootstrap of one study against its replicates' spread (the report quotes the replicates'): wider on
        # the median output, and it holds the replicates' mean at least at its nominal rate
        ratios = [v for kind in ("first", "total") for v in record["bootstrap_ratio"][kind].values() if v == v]
        assert sorted(ratios)[len(ratios) // 2] > 1
        assert min(record["bootstrap_coverage"].values()) >= 0.95


def test_the_synthesis_file_is_computed_from_the_current_data():
    record = json.loads((data_dir() / "synthesis.json").read_text())
    assert record["inputs_hash"] == _tool("synthesis_study").inputs_hash(), (
        "data/synthesis.json is stale: run .venv/bin/python tools/synthesis_study.py")
    for label, case in record["cases"].items():
        for d in case["front"]:
            assert d["feasible"] and d["torque_ftlbf"] >= case["required_torque_ftlbf"] * (1 - 1e-9), label
            assert all(v <= 1 for v in d["checks"].values()), (label, d["checks"])
        lengths = [d["length_ft"] for d in case["front"]]
        effs = [d["efficiency"] for d in case["front"]]
        assert lengths == sorted(lengths) and effs == sorted(effs)  # a Pareto set: longer only if more efficient
        # and none dominated: a longer design (beyond a millimetre) is strictly more efficient
        for a, b in zip(case["front"], case["front"][1:], strict=False):
            assert b["efficiency"] > a["efficiency"] and b["length_ft"] * 0.3048 > a["length_ft"] * 0.3048 + 1e-3
    assert any(case["front"] for case in record["rotary"].values())
    for label, case in record["rotary"].items():
        for d in case["front"]:
            assert d["feasible"] and d["modules"] >= 2 and d["harmonics"] == d["blades"]
            assert d["torque_ftlbf"] >= case["required_torque_ftlbf"] * (1 - 1e-9)
        if not case["front"]:
            # no rotary motor meets it: its rotor, a solid shaft inside the hub of the data's inner radius (the
            # search keeps it), cannot carry the required mean torque at the allowable shear of its temperature
            d = 2 * RotaryModule.from_data().parameters_si["r_1"] - 2 * strength.materials()["hub_wall"].value.to("m").m
            shear = strength.allowables(Q_(float(label.rsplit(", ", 1)[1].split()[0]), "degC")).shear
            carried = Q_(shear * math.pi * d**3 / 16, "N*m").to("ft*lbf").m
            assert carried < case["required_torque_ftlbf"], (label, carried)


def test_what_physics_says_the_indices_must_be(studies):
    for label in ("axial, 20 C", "axial, 300 C"):
        s = studies[label]
        names = s["names"]
        top = lambda out, s=s, names=names: names[int(np.argmax(s["total"][out]))]  # noqa: E731
        # leakage grows as the clearance's cube: it decides the volumetric efficiency
        assert top("flow ratio") == "clearance"
        # the torque is dp times the displacement, 2 m A_p S: stroke and bore decide it, and the largest bit with it
        assert top("mean torque") in ("stroke", "liner_bore") and top("largest bit") == top("mean torque")
        # the cam's friction decides the mechanical efficiency
        assert top("torque ratio") == "friction"
        for out in s["total"]:
            first, total = np.array(s["first"][out]), np.array(s["total"][out])
            conf = np.array(s["first_conf"][out]) + np.array(s["total_conf"][out])
            assert np.all(first <= total + conf + 0.02), (label, out)  # S_i <= S_Ti to the estimates' accuracy
    r = studies["rotary, 20 C"]
    names = r["names"]
    top = lambda out: names[int(np.argmax(r["total"][out]))]  # noqa: E731
    # the leakage past the blades' tips and sides, the longest gap, grows as its clearance's cube: it decides the
    # rotary motor's volumetric efficiency
    assert top("flow ratio") == "blade_clearance"
    # at a held speed the flows are the kinematics', the ports' and the gaps': the friction coefficients and the
    # masses act on the torque alone, and their indices on the flow ratio are zero
    for name in ("friction", "screw_friction", "thrust_bearing_friction", "spline_friction", "ring_mass",
                 "hub_bore_radius", "screw_sleeve_length"):
        assert r["total"]["flow ratio"][names.index(name)] < 1e-6, name
    # the torque ratio is referred to the supply-exhaust difference, so it carries the ports' throttling: ports
    # sized for port_drop at design_speed drop port_drop (omega / design_speed)^2 at the operating speed, a factor of
    # 9 over design_speed's range and of 4 over port_drop's, against a few per cent from each friction coefficient
    # of the drive's chain: the ports' sizing decides it
    assert top("torque ratio") in ("design_speed", "port_drop")
    # the torque is the displacement (the chambers' annulus, the blades' length, the stroke the ports leave) times
    # the pressure the ports leave
    assert top("mean torque") in ("outer_radius", "inner_radius", "blade_length", "design_speed", "port_drop")
    # the overall efficiency is the product of the two: its leader leads one of them
    assert top("power ratio") in (top("flow ratio"), top("torque ratio"))
    for out in r["total"]:
        first, total = np.array(r["first"][out]), np.array(r["total"][out])
        conf = np.array(r["first_conf"][out]) + np.array(r["total_conf"][out])
        assert np.all(first <= total + conf + 0.02), out
    # the data's own motor (chapter 9's) lies inside the study's 5-95 % band of the torque and the efficiency
    run = RotaryMotorModel.from_data().simulate(Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi"))
    lo, _, hi = r["percentiles"]["mean torque"]
    assert lo < run.mean_torque.to("ft*lbf").m < hi
    lo, _, hi = r["percentiles"]["power ratio"]
    assert lo < run.efficiency < hi


def test_the_studies_functions_on_a_tiny_sample():
    out = sensitivity.axial_outputs()
    assert set(out) == set(sensitivity.AXIAL_OUTPUTS) and 0 < out["power ratio"] <= 1
    hot = sensitivity.axial_outputs(Q_(300, "degC"))
    assert hot["flow ratio"] < out["flow ratio"]  # thinner water leaks more
    rot = sensitivity.rotary_outputs()
    assert set(rot) == set(sensitivity.ROTARY_OUTPUTS) and 0 < rot["power ratio"] <= 1
    # the rotary motor's study solves chapter 9's control volume: at the data's values, the model's own run
    run = RotaryMotorModel.from_data().simulate(Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi"))
    assert rot["mean torque"] == pytest.approx(run.mean_torque.to("ft*lbf").m, rel=1e-4)
    assert rot["power ratio"] == pytest.approx(run.efficiency, rel=1e-4)
    assert rot["power ratio"] == pytest.approx(rot["flow ratio"] * rot["torque ratio"], rel=1e-9)
    assert sensitivity.rotary_outputs(friction=0.1)["flow ratio"] == rot["flow ratio"]  # friction: torque alone
    with ProcessPoolExecutor(2) as pool:
        r = sensitivity.study("rotary", 4, executor=pool)
    assert r.evaluations == 4 * (len(sensitivity.rotary_parameters()) + 2)
    with pytest.raises(ValueError, match="kind = 'turbine' is not one of"):
        sensitivity.study("turbine", 8)
