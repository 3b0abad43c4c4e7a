"""Precompute the report's sensitivity studies into data/sensitivity.json (the book reads it; a test checks that the
file was computed from the current data files, by their hash).

    .venv/bin/python tools/sensitivity_study.py [--samples N] [--rotary-samples N] [--replicates R] [--only KIND]
        [--workers W] [--dask]

The axial motor at 20 C and at 300 C and the two-module rotary motor at 20 C, each by its control volume: R
replicates (independent scrambles, default 4) of N (D + 2) solves each, D its ranged assumed values, N = 256 (the
replicates' spread gives the intervals: :func:`pmcalc.uncertainty.replicated`); on a process pool of W workers
(default 2), or a local Dask cluster of W workers with ``--dask``. ``--only axial`` or ``--only rotary`` recomputes
that kind's studies and keeps the others of data/sensitivity.json as they are. Evaluations are kept in
_build/sensitivity/ while the study runs, so that an interrupted run resumes.
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from pmcalc import sensitivity
from pmcalc.core.units import Q_

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "data" / "sensitivity.json"
CASES = (("axial, 20 C", "axial", None), ("axial, 300 C", "axial", Q_(300, "degC")), ("rotary, 20 C", "rotary", None))


def _record(result, seconds):
    """A replicated study as data/sensitivity.json keeps it: the replicates' mean indices and their t intervals, and
    the bootstrap's intervals of one study measured against the replicates' spread."""
    boot = {kind: {o: np.mean([getattr(s, kind + "_conf")[o] for s in result.studies], axis=0).tolist()
                   for o in result.first} for kind in ("first", "total")}
    return {"names": list(result.names), "samples": result.samples, "replicates": len(result.studies),
            "evaluations": result.evaluations,
            "seconds": round(seconds, 1), "confidence": result.confidence, "units": result.units,
            "first": {o: v.tolist() for o, v in result.first.items()},
            "total": {o: v.tolist() for o, v in result.total.items()},
            "first_conf": {o: v.tolist() for o, v in result.first_conf.items()},
            "total_conf": {o: v.tolist() for o, v in result.total_conf.items()},
            "bootstrap_first_conf": boot["first"], "bootstrap_total_conf": boot["total"],
            "bootstrap_ratio": {kind: result.bootstrap_ratio(kind) for kind in ("first", "total")},
            "bootstrap_coverage": {kind: result.bootstrap_coverage(kind) for kind in ("first", "total")},
            "percentiles": {o: np.nanpercentile(v, [5, 50, 95]).tolist() for o, v in result.outputs.items()},
            # the samples where a ratio is not an efficiency (above 1, or at or below 0)
            "outside_unit_interval": {o: int(np.sum((v > 1) | (v <= 0))) for o, v in result.outputs.items()
                                      if o.endswith("ratio")}}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=256, help="each replicate's base sample (axial)")
    parser.add_argument("--rotary-samples", type=int, default=256, help="each replicate's base sample (rotary)")
    parser.add_argument("--replicates", type=int, default=4, help="independent scrambles per study")
    parser.add_argument("--only", choices=("axial", "rotary"), default=None,
                        help="recompute only this kind's studies; keep the others of data/sensitivity.json")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--dask", action="store_true")
    args = parser.parse_args()
    kept = {}
    if args.only is not None:  # the other kind's studies as the file has them (with the executor they ran on)
        old = json.loads(OUT.read_text())
        kept = {label: {"workers": old.get("workers"), "executor": old.get("executor"), **record}
                for label, record in old["studies"].items()
                if any(label == c[0] for c in CASES if c[1] != args.only)}
    store = ROOT / "_build" / "sensitivity"
    store.mkdir(parents=True, exist_ok=True)
    if args.dask:
        import distributed
        cluster = distributed.LocalCluster(n_workers=args.workers, threads_per_worker=1, dashboard_address=None)
        client = distributed.Client(cluster)
        executor = client.get_executor()
    else:
        executor = ProcessPoolExecutor(args.workers)
    executor_name = "dask" if args.dask else "process pool"
    out = {"script": "tools/sensitivity_study.py", "seed": 0, "studies": {}}
    for label, kind, temperature in CASES:
        if label in kept:
            out["studies"][label] = kept[label]
            continue
        n = args.samples if kind == "axial" else args.rotary_samples
        t0 = time.perf_counter()
        folder = store / label.replace(" ", "_").replace(",", "")
        folder.mkdir(exist_ok=True)
        result = sensitivity.study(kind, n, temperature=temperature, executor=executor, seed=0, progress=True,
                                   store=folder, replicates=args.replicates)
        record = _record(result, time.perf_counter() - t0)
        record["inputs_hash"] = sensitivity.inputs_hash(kind, n, 0, args.replicates)
        record["workers"], record["executor"] = args.workers, executor_name
        out["studies"][label] = record
        print(f"{label}: {result.evaluations} evaluations in {record['seconds']} s; wide intervals: "
              f"{len(result.wide())}")
    OUT.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
