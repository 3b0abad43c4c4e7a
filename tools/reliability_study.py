"""Record how the report's machinery holds up under stress into data/reliability.json (chapter 5 reads it; a test
checks that it covers the current fuzz registry and that every fault was survived).

    .venv/bin/python tools/reliability_study.py [--profile long|ci] [--skip-fuzz]

Two parts:

- **The fuzzing** of the whole public API (``tests/test_fuzz.py``) under a hypothesis profile ("long" by default, as
  ``make fuzz``): the public callables covered and excluded with a reason, the examples tried per property, the tests
  passed and failed.
- **Faults injected** into a resumable study (:func:`pmcalc.uncertainty.sobol` of the Ishigami function, 256 base
  samples: 1280 evaluations in chunks of 64, with a store): an interruption, a worker process killed on a process
  pool and on a Dask cluster, a write killed between its temporary file and the rename, a store cut short, a store of
  another study, a resume with another chunk size, two processes resuming one store. For each: whether the study
  finished, whether its evaluations and indices are identical (bit for bit) to an undisturbed study's, and how many
  evaluations were lost (computed twice) or set aside.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
import warnings
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

import numpy as np

from pmcalc import __version__, uncertainty

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "data" / "reliability.json"
PI = {k: (-math.pi, math.pi) for k in "abc"}
N, CHUNK = 256, 64
EVALUATIONS = N * (len(PI) + 2)
CALLS = {"n": 0, "fail_after": None, "die_at": None}


def counted(a, b, c):
    """The Ishigami function, counting its calls; raises KeyboardInterrupt past ``fail_after`` calls."""
    CALLS["n"] += 1
    if CALLS["fail_after"] is not None and CALLS["n"] > CALLS["fail_after"]:
        raise KeyboardInterrupt("the study is interrupted")
    return uncertainty.ishigami(a, b, c)


def dies(a, b, c):
    """The Ishigami function in a pool worker that kills itself (SIGKILL) when it meets the marked sample."""
    if os.environ.get("RELIABILITY_DIE") == "1" and abs(a - float(os.environ["RELIABILITY_AT"])) < 1e-15:
        os.kill(os.getpid(), signal.SIGKILL)
    return uncertainty.ishigami(a, b, c)


def slow(a, b, c):
    time.sleep(0.02)
    return uncertainty.ishigami(a, b, c)


def _fresh():
    return uncertainty.sobol(uncertainty.ishigami, PI, N, chunk=CHUNK, progress=False)


def _identical(r, ref) -> bool:
    return bool(np.array_equal(r.outputs["y"], ref.outputs["y"]) and np.array_equal(r.first["y"], ref.first["y"])
                and np.array_equal(r.total["y"], ref.total["y"]))


def _row(fault, finished, identical, lost, note):
    """One fault's outcome; ``lost`` the evaluations made twice (None where the workers made them, uncounted)."""
    return {"fault": fault, "finished": bool(finished), "identical": bool(identical),
            "lost": None if lost is None else int(lost), "note": note}


def interrupted(folder, ref):
    store = folder / "interrupted.json"
    CALLS.update(n=0, fail_after=700)
    try:
        uncertainty.sobol(counted, PI, N, store=store, chunk=CHUNK, progress=False)
    except KeyboardInterrupt:
        pass
    CALLS.update(n=0, fail_after=None)
    r = uncertainty.sobol(counted, PI, N, store=store, chunk=CHUNK, progress=False)
    lost = 700 + CALLS["n"] - EVALUATIONS  # evaluated twice: those of the chunk cut short
    return _row("interrupted (KeyboardInterrupt) after 700 of 1280 evaluations", True, _identical(r, ref), lost,
                f"the resume evaluated {CALLS['n']}")


def killed_pool_worker(folder, ref):
    store = folder / "pool.json"
    from SALib.sample import sobol as sample

    problem = {"num_vars": 3, "names": list(PI), "bounds": [list(v) for v in PI.values()]}
    X = sample.sample(problem, N, calc_second_order=False, scramble=True, seed=0)
    os.environ.update(RELIABILITY_DIE="1", RELIABILITY_AT=repr(float(X[900, 0])))  # in the 15th chunk
    try:
        with ProcessPoolExecutor(2) as pool:
            uncertainty.sobol(dies, PI, N, store=store, chunk=CHUNK, executor=pool, progress=False)
        broke = False
    except BrokenProcessPool:
        broke = True
    os.environ["RELIABILITY_DIE"] = "0"
    kept = len(json.loads(store.read_text())["rows"])
    with ProcessPoolExecutor(2) as pool:
        r = uncertainty.sobol(dies, PI, N, store=store, chunk=CHUNK, executor=pool, progress=False)
    return _row("a worker process killed (SIGKILL) at sample 900 of a process pool", broke, _identical(r, ref),
                None, f"the pool broke; {kept} evaluations were in the store, the resume on a new pool computed "
                   f"{EVALUATIONS - kept}")


def killed_dask_worker(folder, ref):
    import cloudpickle
    import distributed

    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  host="127.0.0.1") as cluster, distributed.Client(cluster) as client:
        pids = client.run(os.getpid)
        result = {}

        def study():
            result["r"] = uncertainty.sobol(slow, PI, N, executor=client.get_executor(), chunk=CHUNK // 4,
                                            progress=False)

        thread = threading.Thread(target=study)
        thread.start()
        time.sleep(4.0)  # 80 chunks of 0.32 s on two workers: about 13 s of work, a third done
        os.kill(next(iter(pids.values())), signal.SIGKILL)
        thread.join(timeout=300)
        replaced = set(client.run(os.getpid).values()) != set(pids.values())
    r = result.get("r")
    return _row("a Dask worker killed (SIGKILL) a third into the study", r is not None and replaced,
                r is not None and _identical(r, ref), None,
                "the scheduler reran the lost worker's tasks on a replacement" if replaced else "not replaced")


def killed_write(folder, ref):
    store = folder / "write.json"
    real, writes = os.replace, {"n": 0}

    def dies_on_the_third(src, dst):
        writes["n"] += 1
        if writes["n"] == 3:  # killed after writing the temporary file, before the rename
            raise KeyboardInterrupt
        real(src, dst)

    uncertainty.os.replace = dies_on_the_third
    CALLS.update(n=0, fail_after=None)
    try:
        uncertainty.sobol(counted, PI, N, store=store, chunk=CHUNK, progress=False)
    except KeyboardInterrupt:
        pass
    finally:
        uncertainty.os.replace = real
    CALLS.update(n=0)
    r = uncertainty.sobol(counted, PI, N, store=store, chunk=CHUNK, progress=False)
    lost = 3 * CHUNK + CALLS["n"] - EVALUATIONS
    return _row("a write killed between its temporary file and the rename (the third chunk)", True,
                _identical(r, ref), lost, "the store kept the two chunks renamed into it; the third was recomputed")


def _stale(store, run):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = run()
    warned = any(issubclass(w.category, uncertainty.StaleStoreWarning) for w in caught)
    return r, warned and store.with_suffix(store.suffix + ".stale").is_file()


def corrupted(folder, ref):
    store = folder / "corrupted.json"
    uncertainty.sobol(uncertainty.ishigami, PI, N, store=store, chunk=CHUNK, progress=False)
    text = store.read_text()
    store.write_text(text[: len(text) // 2])  # cut short, as by a crash of something outside the rename
    r, set_aside = _stale(store, lambda: uncertainty.sobol(uncertainty.ishigami, PI, N, store=store, chunk=CHUNK,
                                                           progress=False))
    return _row("a store cut short (half its bytes)", set_aside, _identical(r, ref), 0,
                "set aside as .stale with a StaleStoreWarning and recomputed, never read as a study")


def mismatched(folder, ref):
    store = folder / "mismatched.json"
    uncertainty.sobol(uncertainty.ishigami, {k: (-1.0, 1.0) for k in "abc"}, N, store=store, chunk=CHUNK,
                      progress=False)
    r, set_aside = _stale(store, lambda: uncertainty.sobol(uncertainty.ishigami, PI, N, store=store, chunk=CHUNK,
                                                           progress=False))
    return _row("a store of another study (other ranges)", set_aside, _identical(r, ref), 0,
                "set aside as .stale with a StaleStoreWarning and recomputed")


def other_chunk(folder, ref):
    store = folder / "chunk.json"
    CALLS.update(n=0, fail_after=300)
    try:
        uncertainty.sobol(counted, PI, N, store=store, chunk=128, progress=False)
    except KeyboardInterrupt:
        pass
    CALLS.update(n=0, fail_after=None)
    r = uncertainty.sobol(counted, PI, N, store=store, chunk=CHUNK, progress=False)
    lost = 300 + CALLS["n"] - EVALUATIONS
    return _row("resumed with chunks of 64 after an interruption in chunks of 128", r.outputs["y"].size == EVALUATIONS,
                _identical(r, ref), lost, f"{r.outputs['y'].size} outputs for {EVALUATIONS} samples")


def _resume_in_a_process(store):
    r = uncertainty.sobol(slow, PI, 64, store=store, chunk=16, progress=False)
    return r.outputs["y"].tolist()


def two_processes(folder, ref):
    store = folder / "shared.json"
    with ProcessPoolExecutor(2) as pool:
        a, b = pool.map(_resume_in_a_process, [str(store), str(store)])
    small = uncertainty.sobol(uncertainty.ishigami, PI, 64, progress=False).outputs["y"].tolist()
    rows = len(json.loads(store.read_text())["rows"])
    return _row("two processes resuming one store at once", rows == 64 * 5, a == small and b == small, 0,
                f"the merged store holds {rows} of 320 samples, each once")


FAULTS = (interrupted, killed_pool_worker, killed_dask_worker, killed_write, corrupted, mismatched, other_chunk,
          two_processes)


def faults() -> list[dict]:
    ref = _fresh()
    with tempfile.TemporaryDirectory() as tmp:
        return [fault(Path(tmp), ref) for fault in FAULTS]


def fuzz(profile: str) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "fuzz.json"
        env = {**os.environ, "HYPOTHESIS_PROFILE": profile, "PMCALC_FUZZ_REPORT": str(report)}
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "pytest", "tests/test_fuzz.py", "-q", "-p", "no:cacheprovider"],
                       cwd=ROOT, env=env, check=False)
        record = json.loads(report.read_text())
    record["seconds"] = round(time.perf_counter() - t0, 1)
    return record


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--profile", default="long", choices=("long", "ci"))
    parser.add_argument("--skip-fuzz", action="store_true", help="keep the stored fuzzing's record")
    args = parser.parse_args()
    old = json.loads(OUT.read_text()) if OUT.is_file() else {}
    out = {"script": "tools/reliability_study.py", "pmcalc": __version__}
    out["fuzz"] = old["fuzz"] if args.skip_fuzz else fuzz(args.profile)
    out["faults"] = faults()
    OUT.write_text(json.dumps(out, indent=1) + "\n")
    for row in out["faults"]:
        print(f"{row['fault']}: finished {row['finished']}, identical {row['identical']}, lost {row['lost']}: "
              f"{row['note']}")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
