"""data/: the real files validate; every defect is reported with file, row and field."""

import numpy as np
import pytest

from pmcalc.core.data import DataError, load_parameters, load_rocks, requirements_design, rocks

HEADER = "key,name,ucs,ucs_low,ucs_high,unit,status,source,note\n"
GOOD = "x,Rock X,10,,,ksi,cited,Some source,\n"


def test_project_rocks_have_provenance():
    table = rocks()
    assert {"berea", "arizona", "sierra_white", "mississippi", "hard_end"} <= set(table)
    assert table["hard_end"].ucs.to("ksi").m == pytest.approx(44)
    assert table["sierra_white"].ucs.to("MPa").m == pytest.approx(150, rel=1e-3)
    for r in table.values():
        assert r.status in ("cited", "assumed")
        assert (r.source if r.status == "cited" else r.note)


def test_design_data():
    d = requirements_design()
    assert list(d["bit_diameters"].value.to("in").m) == [4, 6, 8, 10, 12]
    assert d["max_depth_of_cut"].value.to("in/rev").m == pytest.approx(0.1)
    assert d["example_rock"].value in rocks()
    for p in d.values():
        assert p.provenance


def _write(tmp_path, text, name="rocks.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("row, message", [
    ("x,Rock X,-10,,,ksi,cited,src,\n", r"row 2 \(x\): field 'ucs': -10.0 must be a positive"),
    ("x,Rock X,ten,,,ksi,cited,src,\n", r"row 2 \(x\): field 'ucs': 'ten' is not a number"),
    ("x,Rock X,10,,,kg,cited,src,\n", r"row 2 \(x\): field 'unit': 'kg' is not a \[pressure\] unit"),
    ("x,Rock X,10,,,parsec_foo,cited,src,\n", r"row 2 \(x\): field 'unit'"),
    ("x,Rock X,10,,,ksi,guessed,src,\n", r"row 2 \(x\): field 'status'"),
    ("x,Rock X,10,,,ksi,cited,,\n", r"row 2 \(x\): field 'source': a cited value needs"),
    ("x,Rock X,10,,,ksi,assumed,,\n", r"row 2 \(x\): field 'note': a assumed value needs"),
    ("x,Rock X,10,12,14,ksi,cited,src,\n", r"row 2 \(x\): field 'ucs': 10.0 outside its range"),
    ("x,Rock X,10,8,,ksi,cited,src,\n", r"give both or neither"),
])
def test_bad_rock_rows(tmp_path, row, message):
    with pytest.raises(DataError, match=message) as info:
        load_rocks(_write(tmp_path, HEADER + row))
    assert "rocks.csv" in str(info.value)


def test_duplicate_key_and_missing_column(tmp_path):
    with pytest.raises(DataError, match=r"row 3 \(x\): field 'key'"):
        load_rocks(_write(tmp_path, HEADER + GOOD + GOOD))
    with pytest.raises(DataError, match=r"missing column\(s\) \['status'\]"):
        load_rocks(_write(tmp_path, HEADER.replace(",status", "") + "x,X,10,,,ksi,src,\n"))
    with pytest.raises(DataError, match="file not found"):
        load_rocks(tmp_path / "nope.csv")


@pytest.mark.parametrize("text, message", [
    ('[a]\nvalues = [1]\nunit = "in"\nstatus = "cited"\n', r"\[a\]: field 'source'"),
    ('[a]\nvalues = [-1]\nunit = "in"\nstatus = "cited"\nsource = "s"\n', r"\[a\]: field 'values'"),
    ('[a]\nunit = "in"\nstatus = "cited"\nsource = "s"\n', r"\[a\]: field 'values'"),
    ('[a]\nvalues = [1]\nunit = "furlongz"\nstatus = "assumed"\nreason = "r"\n', r"\[a\]: field 'unit'"),
    ('[a\nvalues = 1', "not valid TOML"),
])
def test_bad_parameters(tmp_path, text, message):
    with pytest.raises(DataError, match=message) as info:
        load_parameters(_write(tmp_path, text, "p.toml"))
    assert "p.toml" in str(info.value)


def test_parameter_values(tmp_path):
    p = load_parameters(_write(tmp_path, '[a]\nvalues = [1, 2]\nunit = "in/rev"\n'
                                         'status = "assumed"\nreason = "why"\n', "p.toml"))
    assert list(p["a"].value.to("in/rev").m) == [1, 2]
    assert p["a"].shown() == "1, 2 in/rev"
    assert p["a"].provenance == "assumed: why"


A = '[a]\nvalues = [1]\nunit = "in"\nstatus = "assumed"\nreason = "r"\n'


@pytest.mark.parametrize("extra, message", [
    ('range = [2, 3]\nrange_reason = "x"\n', r"\[2, 3\] must hold the value 1"),
    ('range = [0.5]\nrange_reason = "x"\n', r"must be \[low, high\]"),
    ('range = [0.5, 2]\n', r"field 'range_reason': a range needs its reason"),
    ('range = [0.5, 2]\nrange_reason = "x"\ndistribution = "normal"\n', "'normal' is not one of"),
    ('distribution = "unif"\n', "needs its range"),
])
def test_bad_ranges(tmp_path, extra, message):
    with pytest.raises(DataError, match=message):
        load_parameters(_write(tmp_path, A + extra, "p.toml"))




def test_every_assumed_number_has_a_plausible_range(tmp_path):
    p = load_parameters(_write(tmp_path, A + 'range = [0.5, 2]\nrange_reason = "why so"\ndistribution = "triang"\n',
                               "p.toml"))["a"]
    assert p.has_range and p.low.to("in").m == 0.5 and p.high.to("in").m == 2 and p.distribution == "triang"
    assert p.range_shown() == "0.5 - 2 in (triangular)"
    # the report's data: every assumed single number has its range, except integer counts (held or searched as
    # design choices, not sampled)
    import glob
    from pathlib import Path

    from pmcalc.core.data import data_dir
    counts = {"harmonics", "swash_pistons", "blades", "max_modules", "balls_per_module", "modules", "screw_balls"}
    missing = []
    for f in sorted(glob.glob(str(data_dir() / "*.toml"))):
        for name, q in load_parameters(Path(f).name).items():
            single = not isinstance(q.value, str) and np.ndim(q.value.magnitude) == 0
            if q.status == "assumed" and single and name not in counts and not q.has_range:
                missing.append(f"{Path(f).name}: {name}")
    assert missing == []
