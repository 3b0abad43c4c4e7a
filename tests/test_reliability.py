"""data/reliability.json (chapter 5's reliability section): it covers the current fuzz registry, every fault it
records was survived with identical numbers, and one fault rerun here gives what it records."""

import importlib.util
import json
import sys
from pathlib import Path

import pytest

from pmcalc.core.data import data_dir

ROOT = Path(__file__).resolve().parents[1]


def _load(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def record():
    return json.loads((data_dir() / "reliability.json").read_text())


def test_the_record_covers_the_current_fuzzing(record):
    fuzz = _load(ROOT / "tests" / "test_fuzz.py", "fuzz_registry")
    assert record["fuzz"]["covered"] == sorted(fuzz.COVERED), (
        "tests/test_fuzz.py covers other callables than data/reliability.json records: run "
        ".venv/bin/python tools/reliability_study.py")
    assert record["fuzz"]["excluded"] == len(fuzz.EXCLUDED)
    assert record["fuzz"]["failed"] == 0 and record["fuzz"]["passed"] >= len(record["fuzz"]["examples"])
    assert all(n > 0 for n in record["fuzz"]["examples"].values())


def test_every_fault_was_survived(record):
    tool = _load(ROOT / "tools" / "reliability_study.py", "reliability_study")
    assert [row["fault"] for row in record["faults"]] == [
        "interrupted (KeyboardInterrupt) after 700 of 1280 evaluations",
        "a worker process killed (SIGKILL) at sample 900 of a process pool",
        "a Dask worker killed (SIGKILL) a third into the study",
        "a write killed between its temporary file and the rename (the third chunk)",
        "a store cut short (half its bytes)", "a store of another study (other ranges)",
        "resumed with chunks of 64 after an interruption in chunks of 128", "two processes resuming one store at once"]
    assert len(record["faults"]) == len(tool.FAULTS)
    for row in record["faults"]:
        assert row["finished"] and row["identical"], row
        assert row["lost"] is None or 0 <= row["lost"] <= 128, row  # at most the chunk cut short


def test_a_killed_write_rerun_gives_the_record(record, tmp_path):
    tool = _load(ROOT / "tools" / "reliability_study.py", "reliability_study")
    row = tool.killed_write(tmp_path, tool._fresh())
    assert row == next(r for r in record["faults"] if r["fault"] == row["fault"])
    assert row["lost"] == tool.CHUNK  # the chunk whose rename was killed, computed again
