"""Loading and validating the files in ``data/``: the one door data comes in by.

Tables are CSV with a ``unit`` column; design parameters are TOML tables with
``values``, ``unit`` and a ``status`` that is either ``cited`` (with a
``source``) or ``assumed`` (with a ``reason``). Any defect raises
:class:`DataError` naming the file, the row or entry, and the field.
"""

from __future__ import annotations

import csv
import math
import os
import tomllib
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path

import numpy as np
import pint

from .units import Q_, label, ureg

STATUSES = ("cited", "assumed")


class DataError(ValueError):
    """A data file is missing, malformed or holds a non-physical value."""


def data_dir() -> Path:
    """The folder of the data files: ``$PMCALC_DATA`` if set, else the copy installed with the package
    (``pmcalc/data`` in a wheel, read through :mod:`importlib.resources`), else the checkout's ``data/``
    (an editable install or a clone on the path)."""
    if os.environ.get("PMCALC_DATA"):
        path = Path(os.environ["PMCALC_DATA"])
        if not path.is_dir():
            raise DataError(f"data directory {path} not found (PMCALC_DATA names it)")
        return path
    packaged = resources.files("pmcalc") / "data"
    if isinstance(packaged, Path) and packaged.is_dir():
        return packaged
    path = Path(__file__).resolve().parents[2] / "data"
    if not path.is_dir():
        raise DataError(f"data directory {path} not found, nor installed with pmcalc "
                        "(set PMCALC_DATA to the repo's data/)")
    return path


def _path(name: str | os.PathLike) -> Path:
    path = Path(name)
    return path if path.is_absolute() else data_dir() / path


def _csv_rows(name, columns, label: str):
    """The rows of a CSV file in data/, each with its location ``file: row N (label)``."""
    path = _path(name)
    if not path.is_file():
        raise DataError(f"{path}: file not found")
    with path.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        missing = [c for c in columns if c not in (reader.fieldnames or [])]
        if missing:
            raise DataError(f"{path.name}: missing column(s) {missing}")
        rows = [(f"{path.name}: row {i} ({row.get(label) or '?'})", row) for i, row in enumerate(reader, start=2)]
    return rows


def _unit(text: str, where: str, dimension: str | None):
    try:
        unit = ureg.Unit(text) if text else ureg.dimensionless
    except (pint.UndefinedUnitError, ValueError, AttributeError) as exc:
        raise DataError(f"{where}: field 'unit': {text!r} is not a unit ({exc})") from None
    if dimension and unit.dimensionality != ureg.get_dimensionality(dimension):
        raise DataError(f"{where}: field 'unit': {text!r} is not a {dimension} unit")
    return unit


def _positive(text: str, where: str, field: str, optional: bool = False):
    if text in ("", None):
        if optional:
            return None
        raise DataError(f"{where}: field {field!r} is empty")
    try:
        value = float(text)
    except (TypeError, ValueError):
        raise DataError(f"{where}: field {field!r}: {text!r} is not a number") from None
    if not (math.isfinite(value) and value > 0):
        raise DataError(f"{where}: field {field!r}: {value!r} must be a positive number")
    return value


def _finite(text, where: str, field: str):
    try:
        value = float(text)
    except (TypeError, ValueError):
        raise DataError(f"{where}: field {field!r}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise DataError(f"{where}: field {field!r}: {value!r} must be a finite number")
    return value


def _status(row: dict, where: str) -> str:
    status = row.get("status", "")
    if status not in STATUSES:
        raise DataError(f"{where}: field 'status': {status!r} must be one of {STATUSES}")
    need = "source" if status == "cited" else ("reason" if "reason" in row else "note")
    if not str(row.get(need, "")).strip():
        raise DataError(f"{where}: field {need!r}: a {status} value needs its {need}")
    return status


@dataclass(frozen=True)
class Rock:
    """A rock of the requirements analysis: nominal UCS, range where known, provenance."""

    key: str
    name: str
    ucs: pint.Quantity
    ucs_low: pint.Quantity | None
    ucs_high: pint.Quantity | None
    status: str
    source: str
    note: str

    @property
    def label(self) -> str:
        """The name as tables and legends show it: assumed strengths are marked."""
        return f"{self.name} (assumed)" if self.status == "assumed" else self.name


ROCK_COLUMNS = ("key", "name", "ucs", "ucs_low", "ucs_high", "unit", "status", "source", "note")


def load_rocks(name: str | os.PathLike = "rocks.csv") -> dict[str, Rock]:
    """The rocks of ``data/rocks.csv`` by key, in file order, validated."""
    rocks: dict[str, Rock] = {}
    for where, row in _csv_rows(name, ROCK_COLUMNS, "key"):
        key = (row["key"] or "").strip()
        if not key or key in rocks:
            raise DataError(f"{where}: field 'key': empty or duplicate {key!r}")
        unit = _unit(row["unit"], where, "[pressure]")
        ucs = _positive(row["ucs"], where, "ucs")
        low = _positive(row["ucs_low"], where, "ucs_low", optional=True)
        high = _positive(row["ucs_high"], where, "ucs_high", optional=True)
        if (low is None) != (high is None):
            raise DataError(f"{where}: fields 'ucs_low'/'ucs_high': give both or neither")
        if low is not None and not low <= ucs <= high:
            raise DataError(f"{where}: field 'ucs': {ucs} outside its range [{low}, {high}]")
        status = _status(row, where)
        rocks[key] = Rock(
            key=key, name=row["name"].strip(), ucs=Q_(ucs, unit),
            ucs_low=None if low is None else Q_(low, unit),
            ucs_high=None if high is None else Q_(high, unit),
            status=status, source=row["source"].strip(), note=row["note"].strip(),
        )
    return rocks


@dataclass(frozen=True)
class Parameter:
    """A design value with its provenance; ``value`` is a quantity (array if several)."""

    name: str
    value: object
    unit: str
    status: str
    source: str
    reason: str
    #: The plausible range of an assumed value (quantities in the entry's unit), its distribution ("unif",
    #: "triang" with the value as its mode, or "logunif") and the reason for it; None where none is given.
    low: object = None
    high: object = None
    distribution: str = "unif"
    range_reason: str = ""

    @property
    def has_range(self) -> bool:
        return self.low is not None

    def range_shown(self) -> str:
        """The range as the data file states it, e.g. ``2 - 2.4 in (uniform)``; empty without one."""
        if not self.has_range:
            return ""
        kind = {"unif": "uniform", "triang": "triangular", "logunif": "log-uniform"}[self.distribution]
        return f"{self.low.magnitude:g} - {self.high.magnitude:g} {label(self.unit)} ({kind})".replace("  ", " ")

    def shown(self) -> str:
        """The value as the data file states it, e.g. ``4, 6, 8 in``."""
        if isinstance(self.value, str):
            return self.value
        numbers = ", ".join(f"{v:g}" for v in np.atleast_1d(self.value.magnitude))
        return f"{numbers} {label(self.unit)}".strip()

    @property
    def provenance(self) -> str:
        return self.source if self.status == "cited" else f"assumed: {self.reason}"


def _range(row: dict, where: str, value, dist: str):
    """An entry's ``range = [low, high]`` (its unit), checked: around a single value, ordered, with a reason."""
    if isinstance(value, str) or np.ndim(value.magnitude) != 0:
        raise DataError(f"{where}: field 'range': only a single number can have a range")
    r = row["range"]
    if not isinstance(r, list) or len(r) != 2:
        raise DataError(f"{where}: field 'range': must be [low, high]")
    check = _finite if row.get("signed") is True else _positive
    lo, hi = (check(v, where, "range") for v in r)
    v = float(value.magnitude)
    if not lo <= v <= hi or not lo < hi:
        raise DataError(f"{where}: field 'range': [{lo:g}, {hi:g}] must hold the value {v:g} and have low < high")
    if dist not in ("unif", "triang", "logunif"):
        raise DataError(f"{where}: field 'distribution': {dist!r} is not one of unif, triang, logunif")
    if dist == "logunif" and lo <= 0:
        raise DataError(f"{where}: field 'range': a log-uniform range must be positive")
    if not str(row.get("range_reason", "")).strip():
        raise DataError(f"{where}: field 'range_reason': a range needs its reason")
    return Q_(lo, value.units), Q_(hi, value.units), dist


def with_overrides(parameters: dict[str, Parameter], overrides: dict, file: str, known=()) -> dict:
    """The design values of a data file (name -> value) with a model's keyword overrides applied; a keyword that is
    neither a value of ``file`` nor one of ``known`` (a model's own fields) raises a TypeError naming it."""
    values = {k: p.value for k, p in parameters.items()}
    names = set(values) | set(known)
    unknown = set(overrides) - names
    if unknown:
        raise TypeError(f"no design value {sorted(unknown)} in {file}; known: {sorted(names)}")
    values.update(overrides)
    return values


def load_parameters(name: str | os.PathLike) -> dict[str, Parameter]:
    """The design parameters of a TOML file in ``data/``, validated.

    An entry holds either ``values`` (positive numbers) with a ``unit``, giving a
    quantity, or a ``key`` (a choice such as a rock), kept as a string.
    """
    path = _path(name)
    if not path.is_file():
        raise DataError(f"{path}: file not found")
    try:
        table = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise DataError(f"{path.name}: not valid TOML ({exc})") from None
    out = {}
    for entry, row in table.items():
        where = f"{path.name}: entry [{entry}]"
        if not isinstance(row, dict):
            raise DataError(f"{where}: must be a table")
        status = _status(row, where)
        if "key" in row:
            value = str(row["key"])
        else:
            if "values" not in row or not isinstance(row["values"], list) or not row["values"]:
                raise DataError(f"{where}: field 'values': a non-empty list is required")
            unit = _unit(row.get("unit", ""), where, None)
            # Values are positive unless the entry says `signed = true` (an advance, an overlap).
            check = _finite if row.get("signed") is True else _positive
            numbers = [check(v, where, "values") for v in row["values"]]
            value = Q_(numbers[0] if len(numbers) == 1 else numbers, unit)
        low = high = None
        dist = str(row.get("distribution", "unif"))
        if "range" in row:
            low, high, dist = _range(row, where, value, dist)
        elif "distribution" in row or "range_reason" in row:
            raise DataError(f"{where}: field 'range': a distribution or a range_reason needs its range [low, high]")
        out[entry] = Parameter(entry, value, str(row.get("unit", "")), status, str(row.get("source", "")),
                               str(row.get("reason", "")), low, high, dist, str(row.get("range_reason", "")))
    return out


@cache
def rocks() -> dict[str, Rock]:
    """The project's rock table (cached)."""
    return load_rocks()


def rock(name: str) -> Rock:
    """A rock of ``data/rocks.csv`` by its key or its name; a ValueError names the ones there are."""
    table = rocks()
    for r in table.values():
        if name in (r.key, r.name):
            return r
    raise ValueError(f"rock = {name!r} is not in data/rocks.csv; known: {', '.join(r.name for r in table.values())}")


@cache
def requirements_design() -> dict[str, Parameter]:
    """The Requirements chapter's design data (cached)."""
    return load_parameters("requirements.toml")


@dataclass(frozen=True)
class SurveyMotor:
    """One row of the commercial PDM survey (Fig. 2); missing values are None."""

    name: str
    outer_diameter: pint.Quantity
    lobes: str
    stages: float
    flow_min: pint.Quantity | None
    flow_max: pint.Quantity | None
    rev_per_gal: pint.Quantity | None
    operating_diff: pint.Quantity | None
    operating_torque: pint.Quantity | None
    stall_diff: pint.Quantity | None
    stall_torque: pint.Quantity | None
    power: pint.Quantity | None
    source: str
    location: str
    note: str


SURVEY_UNITS = {
    "outer_diameter_in": "in", "flow_min_gpm": "gpm", "flow_max_gpm": "gpm", "rev_per_gal": "rev/gal",
    "operating_diff_psi": "psi", "operating_torque_ftlbf": "ft*lbf", "stall_diff_psi": "psi",
    "stall_torque_ftlbf": "ft*lbf", "power_hp": "hp",
}
SURVEY_COLUMNS = ("name", "lobes", "stages", "source", "location", "note", *SURVEY_UNITS)


def load_pdm_survey(name: str | os.PathLike = "pdm_survey.csv") -> list[SurveyMotor]:
    """The commercial PDM survey of ``data/pdm_survey.csv``: every row must name its source."""
    rows = []
    for where, row in _csv_rows(name, SURVEY_COLUMNS, "name"):
        for field_name in ("name", "source", "location"):
            if not (row[field_name] or "").strip():
                raise DataError(f"{where}: field {field_name!r} is empty: every row needs its source")
        values = {}
        for column, unit in SURVEY_UNITS.items():
            required = column == "outer_diameter_in"
            x = _positive(row[column], where, column, optional=not required)
            values[column] = None if x is None else Q_(x, unit)
        if values["flow_min_gpm"] is not None and values["flow_max_gpm"] is not None \
                and values["flow_min_gpm"] >= values["flow_max_gpm"]:
            raise DataError(f"{where}: fields 'flow_min_gpm'/'flow_max_gpm': minimum not below maximum")
        if values["operating_torque_ftlbf"] is None and values["stall_torque_ftlbf"] is None:
            raise DataError(f"{where}: fields 'operating_torque_ftlbf'/'stall_torque_ftlbf': give one")
        rows.append(SurveyMotor(
            name=row["name"].strip(), outer_diameter=values["outer_diameter_in"],
            lobes=row["lobes"].strip(), stages=_positive(row["stages"], where, "stages"),
            flow_min=values["flow_min_gpm"], flow_max=values["flow_max_gpm"],
            rev_per_gal=values["rev_per_gal"], operating_diff=values["operating_diff_psi"],
            operating_torque=values["operating_torque_ftlbf"], stall_diff=values["stall_diff_psi"],
            stall_torque=values["stall_torque_ftlbf"], power=values["power_hp"],
            source=row["source"].strip(), location=row["location"].strip(), note=row["note"].strip()))
    return rows


#: The fields of a data file that are words for the reader, not numbers a model reads: a fingerprint leaves them out.
PROSE_FIELDS = frozenset({"source", "reason", "range_reason", "status", "note"})


def fingerprint(*names: str) -> str:
    """A hash of what the models read from data files ``names`` (in ``data/``): every entry's values, unit, range,
    distribution and key (TOML), every row's numbers and names (CSV), not the prose that cites or explains them
    (:data:`PROSE_FIELDS`). A precomputed study stamped with it is stale exactly when a number it depends on
    changed; a corrected citation leaves it valid."""
    import hashlib
    import json

    h = hashlib.sha256()
    for name in names:
        path = _path(name)
        if path.suffix == ".toml":
            table = tomllib.loads(path.read_text(encoding="utf-8"))
            content = {k: {f: v for f, v in row.items() if f not in PROSE_FIELDS} if isinstance(row, dict) else row
                       for k, row in table.items()}
        elif path.suffix == ".csv":
            with path.open(newline="", encoding="utf-8") as f:
                content = [{k: v for k, v in row.items() if k not in PROSE_FIELDS} for row in csv.DictReader(f)]
        else:
            raise DataError(f"{path.name}: no fingerprint for a {path.suffix} file (TOML and CSV only)")
        h.update(name.encode())
        h.update(json.dumps(content, sort_keys=True, default=str).encode())
    return h.hexdigest()[:16]


#: The report's design as ``data/report_design.json`` records it: each field's unit (the overrides of
#: ``MotorModel.from_data``, in SI as the synthesis' variables are, so that the motor built from the file is the
#: synthesis' to the bit), written by ``tools/report_design.py`` from :func:`pmcalc.design.report_design`.
REPORT_DESIGN_UNITS = {"stroke": "m", "cam_radius": "m", "clearance": "m", "port_area": "m**2", "valve_advance": "rad",
                       "ball_diameter": "m", "rotor_diameter": "m"}


def report_design_overrides() -> dict:
    """The report's design (the synthesis' choice, :func:`pmcalc.design.report_design`) as the overrides of the
    axial ``MotorModel.from_data``: modules and harmonics as integers, the rest as quantities. Read from
    ``data/report_design.json``, which a test holds to what :mod:`pmcalc.design` chooses, so that a model layer
    (the drilling dynamics) builds the motor without the synthesis above it."""
    import json

    from .units import Q_

    record = json.loads(_path("report_design.json").read_text(encoding="utf-8"))["design"]
    out = {"modules": int(record["modules"]), "harmonics": int(record["harmonics"])}
    out.update({k: Q_(float(record[k]), unit) for k, unit in REPORT_DESIGN_UNITS.items()})
    return out
