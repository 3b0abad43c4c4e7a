"""Sobol' indices: the Ishigami function's known indices, quantities in and out, any Executor (a process pool, a
Dask cluster that loses a worker mid-run), a study resumed after an interruption, and bad input."""

import math
import os
import signal
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from pmcalc import Q_, uncertainty

PI = {k: (-math.pi, math.pi) for k in "abc"}
# Sobol' and Levitan (1999): the Ishigami function's indices with A = 7, B = 0.1
V = 7**2 / 8 + 0.1 * math.pi**4 / 5 + 0.1**2 * math.pi**8 / 18 + 0.5
V1 = 0.5 * (1 + 0.1 * math.pi**4 / 5) ** 2
V2 = 7**2 / 8
V13 = 0.1**2 * math.pi**8 * (1 / 18 - 1 / 50)
EXACT_FIRST = [V1 / V, V2 / V, 0.0]
EXACT_TOTAL = [(V1 + V13) / V, V2 / V, V13 / V]


def test_the_ishigami_indices():
    assert EXACT_FIRST == pytest.approx([0.3139, 0.4424, 0.0], abs=1e-4)
    assert EXACT_TOTAL == pytest.approx([0.5576, 0.4424, 0.2437], abs=1e-4)
    r = uncertainty.sobol(uncertainty.ishigami, PI, 2**13, seed=3)
    assert r.evaluations == 2**13 * 5
    for est, conf, exact in ((r.first, r.first_conf, EXACT_FIRST), (r.total, r.total_conf, EXACT_TOTAL)):
        # within the bootstrap's interval (twice it: 95 % intervals miss one time in twenty) and 0.02
        assert np.all(np.abs(est["y"] - exact) < np.maximum(2 * conf["y"], 0.005))
        assert np.all(np.abs(est["y"] - exact) < 0.02)
    assert [n for n, _ in r.ranking("y")] == ["a", "b", "c"]


def _linear(x, y):
    """y_out = 3 x + y (a quantity): indices 9 var(x) / (9 var(x) + var(y)), exactly additive."""
    return {"out": (3 * x + y).to("N"), "plain": 1.0 * x.to("N").m}


def test_quantities_in_and_out_and_an_additive_function():
    r = uncertainty.sobol(_linear, {"x": (Q_(0, "N"), Q_(1, "N")), "y": (Q_(0, "kN"), Q_(0.002, "kN"))}, 2**12)
    # var(3x) = 9/12, var(y) = 4/12 (N^2): S_x = 9/13, S_y = 4/13, first = total (no interaction)
    assert r.first["out"] == pytest.approx([9 / 13, 4 / 13], abs=0.01)
    assert r.total["out"] == pytest.approx([9 / 13, 4 / 13], abs=0.01)
    assert r.units["out"] == "newton"
    assert r.percentiles("plain", (0, 100)) == pytest.approx([0, 1], abs=1e-3)
    assert r.first["plain"] == pytest.approx([1, 0], abs=0.01)


def test_any_executor_gives_the_same_indices():
    serial = uncertainty.sobol(uncertainty.ishigami, PI, 256)
    with ProcessPoolExecutor(2) as pool:
        parallel = uncertainty.sobol(uncertainty.ishigami, PI, 256, executor=pool, chunk=100)
    np.testing.assert_array_equal(serial.outputs["y"], parallel.outputs["y"])
    np.testing.assert_array_equal(serial.total["y"], parallel.total["y"])


CALLS = {"n": 0, "fail_after": None}


def _counted(a, b, c):
    CALLS["n"] += 1
    if CALLS["fail_after"] is not None and CALLS["n"] > CALLS["fail_after"]:
        raise KeyboardInterrupt("the study is interrupted")
    return uncertainty.ishigami(a, b, c)


def test_an_interrupted_study_resumes_from_its_store(tmp_path):
    store = tmp_path / "study.json"
    CALLS.update(n=0, fail_after=700)
    with pytest.raises(KeyboardInterrupt):
        uncertainty.sobol(_counted, PI, 256, store=store, chunk=100)
    assert store.is_file()  # the chunks done before the interruption: 7 of 13
    CALLS.update(n=0, fail_after=None)
    resumed = uncertainty.sobol(_counted, PI, 256, store=store, chunk=100)
    assert CALLS["n"] == 1280 - 700  # only the missing chunks evaluated
    CALLS.update(n=0)
    fresh = uncertainty.sobol(_counted, PI, 256, chunk=100)
    np.testing.assert_array_equal(resumed.outputs["y"], fresh.outputs["y"])
    np.testing.assert_array_equal(resumed.first["y"], fresh.first["y"])
    CALLS.update(n=0)
    uncertainty.sobol(_counted, PI, 256, store=store, chunk=100)  # complete: nothing re-evaluated
    assert CALLS["n"] == 0
    # another study (other ranges) does not take the stored evaluations
    CALLS.update(n=0)
    with pytest.warns(uncertainty.StaleStoreWarning, match="made for another study"):
        uncertainty.sobol(_counted, {k: (-1.0, 1.0) for k in "abc"}, 256, store=store, chunk=100)
    assert CALLS["n"] == 1280 and (tmp_path / "study.json.stale").is_file()


def _slow(a, b, c):
    time.sleep(0.02)
    return uncertainty.ishigami(a, b, c)


def test_a_dask_cluster_that_loses_a_worker_computes_every_sample():
    distributed = pytest.importorskip("distributed")
    import cloudpickle

    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the workers cannot import the test module
    serial = uncertainty.sobol(uncertainty.ishigami, PI, 64)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  host="127.0.0.1") as cluster, distributed.Client(cluster) as client:
        pids = client.run(os.getpid)
        result = {}

        def study():
            result["r"] = uncertainty.sobol(_slow, PI, 64, executor=client.get_executor(), chunk=8)

        thread = threading.Thread(target=study)
        thread.start()
        time.sleep(1.0)  # 40 chunks of 0.16 s on two workers: about 3 s of work, a third done
        os.kill(next(iter(pids.values())), signal.SIGKILL)
        thread.join(timeout=120)
        assert not thread.is_alive()
        assert set(client.run(os.getpid).values()) != set(pids.values())  # the worker was lost and replaced
    np.testing.assert_array_equal(result["r"].outputs["y"], serial.outputs["y"])
    np.testing.assert_array_equal(result["r"].total["y"], serial.total["y"])


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="samples = 100 is outside the valid range: an integer power of 2"):
        uncertainty.sobol(uncertainty.ishigami, PI, 100)
    with pytest.raises(ValueError, match="parameters must map one or more names"):
        uncertainty.sobol(uncertainty.ishigami, {}, 64)
    with pytest.raises(TypeError, match="parameters\\['a'\\] = 3 must be a \\(low, high\\) pair"):
        uncertainty.sobol(uncertainty.ishigami, {"a": 3}, 64)
    with pytest.raises(ValueError, match="low must be below high"):
        uncertainty.Range(Q_(2, "m"), Q_(1, "m"))
    with pytest.raises(ValueError, match="distribution = 'normal' is not one of"):
        uncertainty.Range(Q_(1, "m"), Q_(2, "m"), "normal")
    with pytest.raises(ValueError, match="output 'y' is not finite at sample"):
        uncertainty.sobol(lambda a: {"y": math.nan}, {"a": (0.0, 1.0)}, 4)


# -- a store that cannot serve a wrong answer ---------------------------------------------------------------------
def _reads_data(a):
    """A study whose output depends on a data file's number (the rotary module's harmonics)."""
    from pmcalc.core.data import load_parameters

    CALLS["n"] += 1
    return {"y": a * float(load_parameters("rotary_module.toml")["harmonics"].value.m)}


def test_a_store_is_keyed_by_the_data_files_numbers(tmp_path, monkeypatch):
    # a copy of data/ with the harmonics changed from 3 to 2: the stored study of the old data is not resumed
    import shutil

    from pmcalc.core.data import data_dir

    copy = tmp_path / "data"
    shutil.copytree(data_dir(), copy)
    monkeypatch.setenv("PMCALC_DATA", str(copy))
    store = tmp_path / "study.json"
    old = uncertainty.sobol(_reads_data, {"a": (0.0, 1.0)}, 8, store=store)
    text = (copy / "rotary_module.toml").read_text()
    assert "[harmonics]\nvalues = [3]" in text
    (copy / "rotary_module.toml").write_text(text.replace("[harmonics]\nvalues = [3]", "[harmonics]\nvalues = [2]"))
    with pytest.warns(uncertainty.StaleStoreWarning):
        new = uncertainty.sobol(_reads_data, {"a": (0.0, 1.0)}, 8, store=store)
    np.testing.assert_allclose(new.outputs["y"], old.outputs["y"] * 2 / 3, rtol=1e-12)
    # a corrected citation (prose only) leaves the store valid: no warning, nothing recomputed
    CALLS.update(n=0)
    (copy / "rotary_module.toml").write_text((copy / "rotary_module.toml").read_text() + "\n# a comment\n")
    again = uncertainty.sobol(_reads_data, {"a": (0.0, 1.0)}, 8, store=store)
    np.testing.assert_array_equal(again.outputs["y"], new.outputs["y"])
    assert CALLS["n"] == 0


def test_a_resume_with_another_chunk_size_is_the_same_study(tmp_path):
    store = tmp_path / "study.json"
    CALLS.update(n=0, fail_after=300)
    with pytest.raises(KeyboardInterrupt):
        uncertainty.sobol(_counted, PI, 256, store=store, chunk=128)
    CALLS.update(n=0, fail_after=None)
    resumed = uncertainty.sobol(_counted, PI, 256, store=store, chunk=64)
    assert CALLS["n"] == 1280 - 256 and resumed.evaluations == 1280 and resumed.outputs["y"].size == 1280
    fresh = uncertainty.sobol(uncertainty.ishigami, PI, 256)
    np.testing.assert_array_equal(resumed.outputs["y"], fresh.outputs["y"])
    np.testing.assert_array_equal(resumed.total["y"], fresh.total["y"])


def test_a_write_killed_midway_loses_at_most_its_chunk(tmp_path, monkeypatch):
    store = tmp_path / "study.json"
    real = os.replace
    writes = {"n": 0}

    def dies_on_the_third(src, dst):
        writes["n"] += 1
        if writes["n"] == 3:  # killed after writing the temporary file, before the rename
            raise KeyboardInterrupt
        real(src, dst)

    monkeypatch.setattr(uncertainty.os, "replace", dies_on_the_third)
    CALLS.update(n=0, fail_after=None)
    with pytest.raises(KeyboardInterrupt):
        uncertainty.sobol(_counted, PI, 64, store=store, chunk=64)
    monkeypatch.setattr(uncertainty.os, "replace", real)
    CALLS.update(n=0)
    resumed = uncertainty.sobol(_counted, PI, 64, store=store, chunk=64)
    assert CALLS["n"] == 320 - 2 * 64  # the two chunks renamed into the store are kept, the third recomputed
    np.testing.assert_array_equal(resumed.outputs["y"], uncertainty.sobol(uncertainty.ishigami, PI, 64).outputs["y"])
    # a store file cut short or corrupted outside the rename is set aside, never read as a study
    store.write_text('{"key": "abc", "rows": {"0": ')
    with pytest.warns(uncertainty.StaleStoreWarning):
        uncertainty.sobol(uncertainty.ishigami, PI, 8, store=store)


def _resume_in_a_process(store):
    return uncertainty.sobol(_slow, PI, 8, store=store, chunk=4, progress=False).outputs["y"]


def test_two_processes_resuming_one_store(tmp_path):
    store = tmp_path / "study.json"
    with ProcessPoolExecutor(2) as pool:
        a, b = pool.map(_resume_in_a_process, [str(store), str(store)])
    fresh = uncertainty.sobol(uncertainty.ishigami, PI, 8).outputs["y"]
    np.testing.assert_array_equal(a, fresh)
    np.testing.assert_array_equal(b, fresh)
    import json

    assert len(json.loads(store.read_text())["rows"]) == 40  # the merged store holds every sample once


def test_inputs_are_checked_before_any_evaluation(tmp_path):
    CALLS.update(n=0, fail_after=None)
    r = uncertainty.sobol(_counted, PI, np.int64(8))  # any integer type
    assert r.samples == 8 and isinstance(r.samples, int)
    with pytest.raises(ValueError, match="samples = 8.0 is outside the valid range: an integer power of 2"):
        uncertainty.sobol(_counted, PI, 8.0)
    with pytest.raises(ValueError, match="must both be quantities or both be plain numbers"):
        uncertainty.sobol(_counted, {"a": (0.0, Q_(1, "m"))}, 8)
    with pytest.raises(ValueError, match="must have the same dimension"):
        uncertainty.Range(Q_(0, "m"), Q_(1, "s"))
    CALLS.update(n=0)
    with pytest.raises(ValueError, match="its folder .* does not exist"):
        uncertainty.sobol(_counted, PI, 8, store=tmp_path / "missing" / "study.json")
    with pytest.raises(ValueError, match="is a directory: it must name a file"):
        uncertainty.sobol(_counted, PI, 8, store=tmp_path)
    assert CALLS["n"] == 0  # refused before the first evaluation


def test_one_rule_for_a_wide_interval():
    record = {"names": ["a", "b", "c"], "first": {"y": [0.5, 0.03, 0.001]}, "total": {"y": [0.6, 0.05, 0.01]},
              "first_conf": {"y": [0.04, 0.004, 0.5]}, "total_conf": {"y": [0.07, 0.004, 0.5]}}
    # above the floor (0.02) only: 0.04 is 8 % of 0.5 (narrow), 0.004 is 13 % of 0.03 (wide), 0.07 is 12 % of 0.6
    assert uncertainty.wide(record) == [("y", "b", "first", 0.03, 0.004), ("y", "a", "total", 0.6, 0.07)]
    r = uncertainty.sobol(uncertainty.ishigami, PI, 64)
    assert r.wide() == uncertainty.wide(r.record()) and uncertainty.wide(r.record(), threshold=1e9) == []


def test_replicated_intervals_cover_the_exact_indices_and_the_bootstrap_is_too_wide():
    # Ten groups of four independent scrambles at N = 256: Student's t interval of each group's mean holds the
    # exact Ishigami indices at the nominal 95 % (measured: 29 of 30 first-order, 30 of 30 total), while one
    # study's bootstrap interval is wider than its actual spread (median ratio 1.4 first-order, 2.1 total) and
    # holds the replicates' mean every time: it overstates how unsure a study is.
    exact = {"first": np.array(EXACT_FIRST), "total": np.array(EXACT_TOTAL)}
    hits, ratios, coverage = {"first": 0, "total": 0}, [], []
    for g in range(10):
        r = uncertainty.replicated(uncertainty.ishigami, PI, 256, 4, seed=4 * g, progress=False, resamples=200)
        assert r.evaluations == 4 * 256 * 5 and r.samples == 256 and len(r.studies) == 4
        for kind in hits:
            hits[kind] += int(np.sum(np.abs(getattr(r, kind)["y"] - exact[kind]) <= getattr(r, kind + "_conf")["y"]))
        ratios.append([r.bootstrap_ratio(kind)["y"] for kind in ("first", "total")])
        coverage.append([r.bootstrap_coverage(kind) for kind in ("first", "total")])
    assert hits == {"first": 29, "total": 30}
    assert np.median(ratios, axis=0) == pytest.approx([1.373, 2.112], abs=1e-3)
    assert np.min(coverage) == 1.0
    # the group's mean and interval from its studies, by hand
    r = uncertainty.replicated(uncertainty.ishigami, PI, 64, 3, seed=5, progress=False)
    one = [uncertainty.sobol(uncertainty.ishigami, PI, 64, seed=s, progress=False).total["y"] for s in (5, 6, 7)]
    assert r.total["y"] == pytest.approx(np.mean(one, axis=0), rel=1e-12)
    t = 4.302652729911275  # Student's t, 2 degrees of freedom, 97.5 %
    assert r.total_conf["y"] == pytest.approx(t * np.std(one, axis=0, ddof=1) / math.sqrt(3), rel=1e-9)
    assert r.wide() == uncertainty.wide(r.record())


def test_replicated_refuses_bad_input(tmp_path):
    with pytest.raises(ValueError, match="replicates = 1 is outside the valid range: an integer >= 2"):
        uncertainty.replicated(uncertainty.ishigami, PI, 64, 1)
    with pytest.raises(ValueError, match="store = .* must be an existing folder"):
        uncertainty.replicated(uncertainty.ishigami, PI, 64, 2, store=tmp_path / "missing")
    with pytest.raises(ValueError, match="seed = -1 is outside the valid range"):
        uncertainty.replicated(uncertainty.ishigami, PI, 64, 2, seed=-1)
    r = uncertainty.replicated(uncertainty.ishigami, PI, 64, 2, store=tmp_path, progress=False)
    assert sorted(p.name for p in tmp_path.glob("*.json")) == ["replicate-0.json", "replicate-1.json"]
    again = uncertainty.replicated(uncertainty.ishigami, PI, 64, 2, store=tmp_path, progress=False)
    assert np.array_equal(again.total["y"], r.total["y"])  # resumed from the folder: the same numbers
