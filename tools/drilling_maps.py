"""Precompute what chapter 7 (and every other drilling run) would otherwise compute for minutes:

- the piston motors' tables (pmcalc.dynamics.motors.STORED_MOTORS: 468 control-volume solves and a rating each) into
  data/motor_tables.json, stamped with pmcalc.dynamics.motors.tables_hash (motor() reads them while it is current);
- chapter 7's stick-slip maps into data/drilling_maps.json, stamped with pmcalc.dynamics.maps.inputs_hash (the
  chapter reads them).

A test fails when either file was computed from other data, code or versions than the current ones (by their hash),
and compares stored tables and map points with fresh computations (tests/test_drilling_maps.py).

    .venv/bin/python tools/drilling_maps.py [--workers W] [--tables-only]

Every motor of pmcalc.dynamics.MOTORS and none, 10 weights on bit x 10 surface speeds, 20 s of drilling at each
point, on a process pool of W workers (default 2).
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ProcessPoolExecutor

from pmcalc.dynamics import maps, motors


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--tables-only", action="store_true", help="write data/motor_tables.json only")
    args = parser.parse_args()
    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.workers) as pool:
        # the tables first, computed (never read from a file that may be stale), then the maps, whose runs read them
        tables = {name: motors.compute_table(name, pool) for name in motors.STORED_MOTORS}
        path = motors.save_tables(tables)
        print(f"{path}: {len(tables)} motor tables in {time.perf_counter() - t0:.0f} s "
              f"(inputs hash {motors.tables_hash()})", flush=True)
        if args.tables_only:
            return
        # a worker forked before the file was written has read nothing yet: its motor() reads the file written
        t1 = time.perf_counter()
        result = maps.compute(pool)
    path = maps.save(result)
    print(f"{path}: {len(result)} maps of {len(maps.WEIGHTS)} x {len(maps.SPEEDS)} points in "
          f"{time.perf_counter() - t1:.0f} s (inputs hash {maps.inputs_hash()})")


if __name__ == "__main__":
    main()
