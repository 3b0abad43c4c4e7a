"""Execute the book's notebooks in parallel, into the notebook cache that ``jupyter-book build`` then reads.

Usage: ``python tools/execute_book.py`` (``make book`` runs it first).

Jupyter Book 1.x executes the notebooks one after another; on two cores half the machine waits. This tool empties
``_build/.jupyter_cache``, executes every notebook of ``_toc.yml`` on a process pool of one worker per core (each in
its own kernel, in the notebook's folder, as the book does: ``_config.yml``'s timeout, errors fatal) and stores the
outputs in the cache (jupyter-cache's own worker); ``_config.yml``'s ``execute_notebooks: cache`` makes the build take
them from there. Every build executes every notebook afresh (the cache is emptied first), so a change in pmcalc, which
the cache cannot see, is never served stale. A notebook that fails is reported with its traceback and the tool exits
with 1 (the book's build would fail on it too). The executed notebooks are also written whole to
``_build/executed/`` (tools/downloads.py reads them).
"""

from __future__ import annotations

import os
import shutil
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
CACHE = ROOT / "_build" / ".jupyter_cache"
#: Where the executed notebooks are written whole (tools/downloads.py reads their figures' data and font audits).
EXECUTED = ROOT / "_build" / "executed"
#: The longest first (their execution times on two cores: chapter 3 about 55 s, chapter 7 about 50 s, ...), so that
#: the pool does not end waiting on one long notebook; a notebook not named here is started after these.
LONGEST_FIRST = ("03_", "07_", "04_", "10_", "09_", "11_", "08_", "06_", "05_", "02_", "01_")


def notebooks() -> list[Path]:
    """The notebooks of ``_toc.yml``, the longest first."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    docs = [toc["root"], *(c["file"] for part in toc["parts"] for c in part["chapters"])]
    found = [ROOT / f"{doc}.ipynb" for doc in docs if (ROOT / f"{doc}.ipynb").is_file()]

    def rank(path: Path) -> int:
        return next((i for i, prefix in enumerate(LONGEST_FIRST) if path.name.startswith(prefix)), len(LONGEST_FIRST))

    return sorted(found, key=rank)


def _execute(pk: int, uri: str, cache_path: str, timeout: int) -> tuple[str, int, float]:
    from jupyter_cache import get_cache
    from jupyter_cache.executors.basic import ExecutionWorkerLocalMProc, ProcessData

    start = time.perf_counter()
    status, _ = ExecutionWorkerLocalMProc()(ProcessData(pk, uri, get_cache(cache_path), timeout, False))
    return uri, status, time.perf_counter() - start


def main() -> int:
    from jupyter_cache import get_cache

    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    timeout = int(config["execute"]["timeout"])
    cache = get_cache(str(CACHE))
    cache.clear_cache()
    shutil.rmtree(EXECUTED, ignore_errors=True)
    records = [cache.add_nb_to_project(str(path)) for path in notebooks()]
    workers = min(len(records), os.cpu_count() or 1)
    start, failed = time.perf_counter(), []
    with ProcessPoolExecutor(max_workers=workers) as pool:
        jobs = [pool.submit(_execute, r.pk, r.uri, str(CACHE), timeout) for r in records]
        for job in as_completed(jobs):
            uri, status, seconds = job.result()
            name = Path(uri).relative_to(ROOT)
            print(f"{name}: {'executed' if status == 0 else 'FAILED'} in {seconds:.1f} s", flush=True)
            if status != 0:
                failed.append(uri)
    # The executed notebooks themselves, whole, for tools/downloads.py: the build's own copies
    # (_build/jupyter_execute) are the notebooks as read, without the cached outputs, in myst-nb's cache mode.
    import nbformat

    for path in notebooks():
        if str(path) in failed:
            continue
        record = cache.match_cache_notebook(nbformat.read(path, as_version=4))
        out = EXECUTED / path.relative_to(ROOT)
        out.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(cache.get_cache_bundle(record.pk).nb, out)
    for uri in failed:
        record = next(r for r in cache.list_project_records() if r.uri == uri)
        print(f"\n{Path(uri).relative_to(ROOT)} failed:\n{record.traceback}", file=sys.stderr)
    print(f"{len(records) - len(failed)} of {len(records)} notebooks executed on {workers} processes in "
          f"{time.perf_counter() - start:.0f} s into {CACHE.relative_to(ROOT)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
