"""Global sensitivity of any function of quantities: Sobol' indices with SALib, on any Executor, resumable.

:func:`sobol` samples the parameters' ranges with the Sobol' sequence in Saltelli's scheme (SALib's
``sample.sobol``, the sampler SALib recommends since 1.4, which replaced ``saltelli``), evaluates the function
at every sample (in chunks, on any ``concurrent.futures.Executor``: a process pool, or a Dask cluster's
``client.get_executor()``, whose scheduler reruns the tasks of a worker that dies), and estimates each
output's first-order and total indices with their bootstrap confidence intervals (Saltelli et al. 2010,
"Variance based sensitivity analysis of model output", Comput. Phys. Commun. 181, 259-270; Jansen's estimator
for the total index, as SALib's ``analyze.sobol``).

A long study keeps its evaluations on disk (``store``: a file named for the study) and resumes from them. The
store cannot serve a wrong answer: it is keyed (:func:`study_key`) by everything a result depends on, the
function's name, code and bound arguments, the numbers of every data file in ``data/``
(:func:`pmcalc.core.data.fingerprint`), pmcalc's version and the versions of the libraries that compute the
numbers, the ranges, the sample count and the seed; a store of another key is not mixed in but set aside and
recomputed, with a :class:`StaleStoreWarning` saying so. Evaluations are kept by their sample's index, so a resume
may use another chunk size; each write goes to a temporary file renamed over the store (atomic: a study killed
while writing loses at most its last chunk), under a lock, merging what another process resuming the same store
wrote meanwhile. A store path that cannot be written is refused before any evaluation.

**How sure an index is.** SALib's confidence intervals resample one study's evaluations as if they were independent
random draws (a bootstrap). The Sobol' points are not: scrambled, they cover the ranges more evenly than random points
and their estimates converge faster, so the bootstrap overstates the spread, more the larger the sample (on the
Ishigami function, 1.3 to 2.6 times at N = 128 and 4 to 8 times at N = 1024). :func:`replicated` gives the interval
randomized quasi-Monte Carlo justifies: R studies of independent scrambles (seeds ``seed`` to ``seed + R - 1``),
their mean as the index and Student's t interval of the mean from their spread (Owen 1997, "Scrambled net variance
for integrals of smooth functions", Ann. Statist. 25, 1541-1562; L'Ecuyer and Lemieux 2002, "Recent advances in
randomized quasi-Monte Carlo methods", in Modeling Uncertainty, Kluwer, 419-474), and it measures the bootstrap
against that spread (:meth:`Replicated.bootstrap_ratio`, :meth:`Replicated.bootstrap_coverage`).

SALib (``pip install pmcalc[uncertainty]``) is MIT-licensed (Herman and Usher 2017, J. Open Source Softw. 2(9),
97; Iwanaga, Usher and Herman 2022, Socio-Environmental Systems Modelling 4, 18155).
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import numbers
import os
import sys
from concurrent.futures import Executor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pint

from .core.units import Q_

__all__ = ["INDEX_FLOOR", "WIDE_SHARE", "Range", "Replicated", "SobolResult", "StaleStoreWarning", "ishigami",
           "replicated", "sobol", "study_key", "wide"]


class StaleStoreWarning(UserWarning):
    """A study's store was made for another key (other code, data, versions, ranges, samples or seed): it is set
    aside and the study recomputed."""

DISTRIBUTIONS = ("unif", "triang", "logunif")


@dataclass(frozen=True)
class Range:
    """A parameter's plausible range (quantities): uniform between ``low`` and ``high``, or triangular with its mode
    at ``mode``, or log-uniform (for a value known to its order of magnitude)."""

    low: pint.Quantity
    high: pint.Quantity
    distribution: str = "unif"
    mode: pint.Quantity | None = None

    def __post_init__(self):
        if self.distribution not in DISTRIBUTIONS:
            raise ValueError(f"distribution = {self.distribution!r} is not one of {', '.join(DISTRIBUTIONS)}")
        if isinstance(self.low, pint.Quantity) != isinstance(self.high, pint.Quantity) or (
                self.mode is not None and isinstance(self.mode, pint.Quantity) != isinstance(self.low, pint.Quantity)):
            raise ValueError(f"range [{self.low!r}, {self.high!r}]: low and high (and mode) must both be quantities "
                             "or both be plain numbers, not one of each")
        if isinstance(self.low, pint.Quantity) and self.low.dimensionality != self.high.dimensionality:
            raise ValueError(f"range [{self.low}, {self.high}]: low and high must have the same dimension "
                             f"({self.low.dimensionality} against {self.high.dimensionality})")
        lo, hi = _mag(self.low), _mag(self.high, self.unit)
        if not lo < hi:
            raise ValueError(f"range [{self.low}, {self.high}]: low must be below high")
        if self.distribution == "logunif" and lo <= 0:
            raise ValueError(f"range [{self.low}, {self.high}]: a log-uniform range must be positive")
        if self.distribution == "triang":
            if self.mode is None or not lo <= _mag(self.mode, self.unit) <= hi:
                raise ValueError(f"range [{self.low}, {self.high}]: a triangular range needs its mode inside it")

    @classmethod
    def of(cls, parameter) -> Range:
        """The range of a data entry (a :class:`pmcalc.core.data.Parameter` with a range), in its distribution (a
        triangular one's mode at the entry's value)."""
        if not parameter.has_range:
            raise ValueError(f"{parameter.name} has no range in its data file")
        mode = parameter.value if parameter.distribution == "triang" else None
        return cls(parameter.low, parameter.high, parameter.distribution, mode)

    @property
    def unit(self) -> str:
        return str(self.low.units) if isinstance(self.low, pint.Quantity) else ""

    def bounds(self) -> list[float]:
        """SALib's bounds for the distribution (in the low's unit): [low, high], [low, high, mode fraction] or the
        logs' [low, high] (sampled uniform in log, exponentiated here)."""
        lo, hi = _mag(self.low), _mag(self.high, self.unit)
        if self.distribution == "triang":
            return [lo, hi, (_mag(self.mode, self.unit) - lo) / (hi - lo)]
        if self.distribution == "logunif":
            return [math.log(lo), math.log(hi)]
        return [lo, hi]

    def value(self, x: float):
        """A sampled number as the parameter's quantity."""
        v = math.exp(x) if self.distribution == "logunif" else x
        return Q_(v, self.unit) if self.unit else v

    def ppf(self, u: float):
        """The quantile at the probability ``u`` in [0, 1] of the distribution, as the parameter's quantity: a point
        of a sample drawn on the unit cube (e.g. a Sobol' sequence) mapped to this range.

        >>> r = Range(Q_(1.0, "in"), Q_(3.0, "in"))
        >>> r.ppf(0.25)
        <Quantity(1.5, 'inch')>
        """
        u = float(u)
        if not 0.0 <= u <= 1.0:
            raise ValueError(f"u = {u!r} is outside the valid range [0, 1]: a probability")
        b = self.bounds()
        if self.distribution == "triang":
            lo, hi, c = b
            x = (lo + math.sqrt(u * (hi - lo) ** 2 * c) if u < c
                 else hi - math.sqrt((1 - u) * (hi - lo) ** 2 * (1 - c)))
        else:
            x = b[0] + u * (b[1] - b[0])
        return self.value(x)


def _mag(x, unit: str | None = None) -> float:
    if isinstance(x, pint.Quantity):
        return float(x.to(unit).m if unit else x.m)
    return float(x)


def _range(name, spec) -> Range:
    if isinstance(spec, Range):
        return spec
    if isinstance(spec, tuple | list) and len(spec) == 2:
        return Range(spec[0], spec[1])
    raise TypeError(f"parameters[{name!r}] = {spec!r} must be a (low, high) pair of quantities or a Range")


#: An index is resolved by a study when it exceeds this (below, it is zero to the study's resolution).
INDEX_FLOOR = 0.02
#: An index's interval is wide when its half-width exceeds this share of the index.
WIDE_SHARE = 0.1


def wide(record, threshold: float = WIDE_SHARE, floor: float = INDEX_FLOOR) -> list[tuple]:
    """The one rule for a wide interval: of the indices above ``floor``, those whose confidence half-width exceeds
    ``threshold`` of the index: (output, parameter, "first" or "total", index, half-width). ``record`` is a
    :meth:`SobolResult.record` (or a stored study of ``data/sensitivity.json``, which has its keys)."""
    out = []
    for kind in ("first", "total"):
        for o, values in record[kind].items():
            for name, s, c in zip(record["names"], values, record[kind + "_conf"][o], strict=True):
                if s > floor and c > threshold * s:
                    out.append((o, name, kind, float(s), float(c)))
    return out


@dataclass(frozen=True)
class SobolResult:
    """Sobol' indices per output: ``first[output]``, ``total[output]`` and their confidence intervals
    ``first_conf``, ``total_conf`` (half-widths at ``confidence``), over ``names``; ``evaluations`` made."""

    names: tuple
    first: dict
    total: dict
    first_conf: dict
    total_conf: dict
    samples: int
    evaluations: int
    confidence: float
    units: dict = field(default_factory=dict)
    outputs: dict = field(default_factory=dict)  # every evaluation's outputs (arrays, in ``units``)

    def wide(self, threshold: float = WIDE_SHARE, floor: float = INDEX_FLOOR) -> list[tuple]:
        """The indices whose interval is wide (:func:`wide`)."""
        return wide(self.record(), threshold, floor)

    def record(self) -> dict:
        """The indices as the stored studies keep them (``data/sensitivity.json``): names, first, total and their
        half-widths, per output, as lists."""
        lists = lambda d: {o: [float(x) for x in v] for o, v in d.items()}  # noqa: E731
        return {"names": list(self.names), "first": lists(self.first), "total": lists(self.total),
                "first_conf": lists(self.first_conf), "total_conf": lists(self.total_conf)}

    def ranking(self, output: str) -> list[tuple[str, float]]:
        """The parameters by their total index on ``output``, largest first."""
        order = np.argsort(self.total[output])[::-1]
        return [(self.names[i], float(self.total[output][i])) for i in order]

    def percentiles(self, output: str, q=(5, 95)) -> np.ndarray:
        """Percentiles of an output over the sampled parameters (the Sobol' sample: a quasi-random cover of the
        ranges, each point weighted alike)."""
        return np.nanpercentile(self.outputs[output], q)


def _evaluate_chunk(job):
    """One chunk of samples: the function at each row, its outputs as (name -> (magnitude, unit))."""
    function, names, ranges, rows = job
    out = []
    for row in rows:
        kwargs = {n: r.value(x) for n, r, x in zip(names, ranges, row, strict=True)}
        res = function(**kwargs)
        out.append({k: (float(v.m), str(v.units)) if isinstance(v, pint.Quantity) else (float(v), "")
                    for k, v in res.items()})
    return out


def _name(function) -> str:
    """A function's stable name (a partial's: its function's with its arguments), not its address, and a hash of
    its code, so that a stored study of an edited function is not resumed (what it calls is not hashed)."""
    if isinstance(function, functools.partial):
        return f"{_name(function.func)}({function.args!r}, {sorted(function.keywords.items())!r})"
    code = getattr(function, "__code__", None)
    digest = "" if code is None else hashlib.sha256(code.co_code + repr(code.co_consts).encode()).hexdigest()[:12]
    return f"{getattr(function, '__module__', '')}.{getattr(function, '__qualname__', repr(function))}:{digest}"


#: The libraries whose versions change a study's numbers (their releases change solvers, samplers, properties).
NUMERIC_LIBRARIES = ("numpy", "scipy", "SALib", "numba", "CoolProp", "pint")


def _versions() -> dict:
    from importlib.metadata import PackageNotFoundError, version

    from . import __version__

    out = {"pmcalc": __version__}
    for lib in NUMERIC_LIBRARIES:
        try:
            out[lib] = version(lib)
        except PackageNotFoundError:
            out[lib] = None
    return out


def _data_fingerprint() -> str:
    from .core.data import data_dir, fingerprint

    names = sorted(p.name for p in data_dir().iterdir() if p.suffix in (".toml", ".csv"))
    return fingerprint(*names)


def study_key(function, names, ranges, samples, seed) -> str:
    """The key of a study's store: a hash of the function (name, code, bound arguments), every data file's numbers,
    pmcalc's and the numeric libraries' versions, the ranges, the sample count and the seed."""
    spec = {"function": _name(function), "data": _data_fingerprint(), "versions": _versions(),
            "parameters": {n: [r.bounds(), r.distribution, r.unit] for n, r in zip(names, ranges, strict=True)},
            "samples": int(samples), "seed": int(seed)}
    return hashlib.sha256(json.dumps(spec, sort_keys=True).encode()).hexdigest()[:16]


def _check_store(path: Path):
    """Refuse a store that cannot be written, before any evaluation."""
    if path.is_dir():
        raise ValueError(f"store = {str(path)!r} is a directory: it must name a file")
    if not path.parent.is_dir():
        raise ValueError(f"store = {str(path)!r}: its folder {str(path.parent)!r} does not exist")
    if not os.access(path.parent, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise ValueError(f"store = {str(path)!r} cannot be written")


def _read(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):  # missing, or not a store (cut short by a crash outside the atomic rename)
        return {}


def _load(path: Path | None, key: str, size: int) -> dict:
    """The stored evaluations of ``key``, by sample index; a store of another key is set aside (renamed
    ``.stale``), with a warning."""
    if path is None or not path.is_file():
        return {}
    data = _read(path)
    if data.get("key") != key or data.get("size") != size:
        import warnings

        os.replace(path, path.with_suffix(path.suffix + ".stale"))
        warnings.warn(StaleStoreWarning(
            f"store {path.name} was made for another study (code, data, versions, ranges, samples or seed "
            f"differ): set aside as {path.name}.stale and recomputed"), stacklevel=3)
        return {}
    return {int(k): v for k, v in data.get("rows", {}).items()}


def _save(path: Path, key: str, size: int, rows: dict):
    """Merge ``rows`` into the store under a lock and rename a temporary file over it (atomic)."""
    import fcntl

    with open(path.with_suffix(path.suffix + ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # another process resuming the same store waits, then merges
        data = _read(path) if path.is_file() else {}
        merged = {int(k): v for k, v in data.get("rows", {}).items()} if data.get("key") == key else {}
        merged.update(rows)
        tmp = path.with_suffix(path.suffix + f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps({"key": key, "size": size, "rows": {str(k): v for k, v in sorted(merged.items())}}))
        os.replace(tmp, path)  # atomic: an interruption leaves the previous file whole
    rows.update(merged)


def sobol(function, parameters: dict, samples: int, *, executor: Executor | None = None, seed: int = 0,
          chunk: int = 64, store=None, progress: bool | None = None, confidence: float = 0.95,
          resamples: int = 1000) -> SobolResult:
    """First-order and total Sobol' indices of every output of ``function``.

    ``function`` takes the parameters as keyword quantities and returns a dict of outputs (floats or
    quantities); ``parameters`` maps each name to a (low, high) pair of quantities or a :class:`Range`;
    ``samples`` (a power of 2) is the base sample N: the function is evaluated N (D + 2) times for D parameters.
    ``executor`` is any ``concurrent.futures.Executor`` (``function`` must then be picklable: a module-level
    function); ``store`` a file path where the evaluations are kept for a resume. A sample where ``function``
    returns NaN is left out of no index: the indices would be undefined, so it raises.

    The Ishigami function's indices are known exactly (:func:`ishigami`):

    >>> from pmcalc import uncertainty
    >>> import math
    >>> r = uncertainty.sobol(uncertainty.ishigami, {k: (-math.pi, math.pi) for k in "abc"}, 2048)
    >>> [round(float(s), 2) for s in r.total["y"]]  # exactly 0.5576, 0.4424, 0.2437
    [0.56, 0.44, 0.24]
    """
    try:
        from SALib.analyze import sobol as analyze
        from SALib.sample import sobol as sample
    except ModuleNotFoundError as exc:  # an optional dependency: pip install pmcalc[uncertainty]
        raise ModuleNotFoundError("pmcalc.uncertainty.sobol needs SALib: pip install pmcalc[uncertainty]") from exc

    if not isinstance(parameters, dict) or not parameters:
        raise ValueError("parameters must map one or more names to (low, high) ranges")
    names = tuple(parameters)
    ranges = [_range(n, parameters[n]) for n in names]
    if not (isinstance(samples, numbers.Integral) and not isinstance(samples, bool) and samples >= 2
            and int(samples) & (int(samples) - 1) == 0):
        raise ValueError(f"samples = {samples!r} is outside the valid range: an integer power of 2 (>= 2), which "
                         "keeps the Sobol' sequence balanced")
    samples = int(samples)
    if not (isinstance(chunk, numbers.Integral) and not isinstance(chunk, bool) and chunk >= 1):
        raise ValueError(f"chunk = {chunk!r} is outside the valid range: a positive integer")
    chunk = int(chunk)
    path = None if store is None else Path(store)
    if path is not None:
        _check_store(path)
    problem = {"num_vars": len(names), "names": list(names), "bounds": [r.bounds() for r in ranges],
               "dists": [r.distribution if r.distribution != "logunif" else "unif" for r in ranges]}
    X = sample.sample(problem, samples, calc_second_order=False, scramble=True, seed=seed)
    key = study_key(function, names, ranges, samples, seed)
    done = _load(path, key, len(X))
    missing = [i for i in range(len(X)) if i not in done]
    groups = [missing[j:j + chunk] for j in range(0, len(missing), chunk)]
    jobs = [(function, names, ranges, X[g]) for g in groups]
    runner = executor.map if executor is not None else map
    progress = sys.stdout.isatty() if progress is None else progress
    for g, res in zip(groups, runner(_evaluate_chunk, jobs), strict=True):
        new = dict(zip(g, res, strict=True))
        done.update(new)
        if path is not None:
            _save(path, key, len(X), done)
        if progress:
            print(f"\rsobol: {len(done)}/{len(X)} evaluations", end="", flush=True)
    if progress and groups:
        print()
    if sorted(done) != list(range(len(X))):  # pragma: no cover - a store is keyed by its size: never
        raise AssertionError(f"sobol: {len(done)} evaluations stored for {len(X)} samples")
    rows = [done[i] for i in range(len(X))]
    outputs = list(rows[0])
    units = {o: rows[0][o][1] for o in outputs}
    Y = {o: np.array([r[o][0] for r in rows]) for o in outputs}
    first, total, fc, tc = {}, {}, {}, {}
    for o in outputs:
        if not np.all(np.isfinite(Y[o])):
            bad = int(np.flatnonzero(~np.isfinite(Y[o]))[0])
            raise ValueError(f"output {o!r} is not finite at sample {bad} "
                             f"({dict(zip(names, X[bad], strict=True))}): the indices would be undefined")
        s = analyze.analyze(problem, Y[o], calc_second_order=False, num_resamples=resamples,
                            conf_level=confidence, seed=seed)
        first[o], total[o], fc[o], tc[o] = s["S1"], s["ST"], s["S1_conf"], s["ST_conf"]
    return SobolResult(names, first, total, fc, tc, samples, len(X), confidence, units, Y)


def ishigami(a: float, b: float, c: float, A: float = 7.0, B: float = 0.1) -> dict:
    """The Ishigami and Homma (1990) function, sin a + A sin^2 b + B c^4 sin a, whose Sobol' indices are known:
    with A = 7, B = 0.1 on [-pi, pi]^3, first-order 0.3139, 0.4424, 0 and total 0.5576, 0.4424, 0.2437
    (Sobol' and Levitan 1999)."""
    return {"y": math.sin(a) + A * math.sin(b) ** 2 + B * c**4 * math.sin(a)}


@dataclass(frozen=True)
class Replicated:
    """R independent Sobol' studies of one function (independent scrambles of the same sample size): the index is
    their mean, its confidence half-width Student's t over their spread (:func:`replicated`). ``first``, ``total``,
    ``first_conf``, ``total_conf`` and :meth:`record` have :class:`SobolResult`'s meaning, so :func:`wide` applies."""

    studies: tuple

    def __post_init__(self):
        if len(self.studies) < 2:
            raise ValueError(f"studies: {len(self.studies)} given, at least 2 needed for a spread")

    @property
    def names(self) -> tuple:
        return self.studies[0].names

    @property
    def confidence(self) -> float:
        return self.studies[0].confidence

    @property
    def samples(self) -> int:
        """The base sample of each study."""
        return self.studies[0].samples

    @property
    def evaluations(self) -> int:
        return sum(s.evaluations for s in self.studies)

    @property
    def units(self) -> dict:
        return self.studies[0].units

    def _stack(self, kind: str) -> dict:
        return {o: np.array([getattr(s, kind)[o] for s in self.studies]) for o in getattr(self.studies[0], kind)}

    def _t(self) -> float:
        from scipy.stats import t

        return float(t.ppf(0.5 + self.confidence / 2, len(self.studies) - 1))

    @functools.cached_property
    def first(self) -> dict:
        return {o: v.mean(axis=0) for o, v in self._stack("first").items()}

    @functools.cached_property
    def total(self) -> dict:
        return {o: v.mean(axis=0) for o, v in self._stack("total").items()}

    def spread(self, kind: str) -> dict:
        """The standard deviation of one study's ``kind`` ("first" or "total") index over the replicates."""
        return {o: v.std(axis=0, ddof=1) for o, v in self._stack(kind).items()}

    @functools.cached_property
    def first_conf(self) -> dict:
        return {o: self._t() * s / math.sqrt(len(self.studies)) for o, s in self.spread("first").items()}

    @functools.cached_property
    def total_conf(self) -> dict:
        return {o: self._t() * s / math.sqrt(len(self.studies)) for o, s in self.spread("total").items()}

    @functools.cached_property
    def outputs(self) -> dict:
        return {o: np.concatenate([s.outputs[o] for s in self.studies]) for o in self.studies[0].outputs}

    def bootstrap_ratio(self, kind: str, floor: float = INDEX_FLOOR) -> dict:
        """Per output, the median over the indices above ``floor`` of one study's bootstrap half-width (the mean
        over the replicates) against the half-width its spread gives one study (t times the standard deviation):
        above 1 the bootstrap overstates how unsure a single study is."""
        conf = self._stack(kind + "_conf")
        out = {}
        for o, s in self.spread(kind).items():
            keep = (getattr(self, kind)[o] > floor) & (s > 0)
            out[o] = float(np.median(conf[o].mean(axis=0)[keep] / (self._t() * s[keep]))) if keep.any() else math.nan
        return out

    def bootstrap_coverage(self, kind: str, floor: float = INDEX_FLOOR) -> float:
        """The share of the single studies' bootstrap intervals (indices above ``floor``) that hold the replicates'
        mean: at a nominal 95 %, a share near 1 with a ratio well above 1 is an interval too wide."""
        conf, values = self._stack(kind + "_conf"), self._stack(kind)
        hits, count = 0, 0
        for o, mean in getattr(self, kind).items():
            keep = mean > floor
            hits += int(np.sum(np.abs(values[o][:, keep] - mean[keep]) <= conf[o][:, keep]))
            count += int(keep.sum()) * len(self.studies)
        return hits / count if count else math.nan

    # the same readings as one study's, of the replicates' mean and its interval (one code for both)
    wide = SobolResult.wide
    record = SobolResult.record
    ranking = SobolResult.ranking
    percentiles = SobolResult.percentiles


def replicated(function, parameters: dict, samples: int, replicates: int = 4, *, seed: int = 0, store=None,
               **options) -> Replicated:
    """``replicates`` independent Sobol' studies of ``function`` (:func:`sobol` with seeds ``seed`` to
    ``seed + replicates - 1``: independent scrambles), for an interval that randomized quasi-Monte Carlo justifies.
    ``store`` is a folder: replicate r keeps its evaluations in ``replicate-<seed>.json`` there. ``options`` go to
    :func:`sobol` (executor, chunk, progress, confidence, resamples).

    >>> from pmcalc import uncertainty
    >>> import math
    >>> r = uncertainty.replicated(uncertainty.ishigami, {k: (-math.pi, math.pi) for k in "abc"}, 512, 4)
    >>> exact = (0.5576, 0.4424, 0.2437)  # the total indices (Sobol' and Levitan 1999)
    >>> [bool(abs(m - e) <= c) for m, e, c in zip(r.total["y"], exact, r.total_conf["y"])]
    [True, True, True]
    >>> r.bootstrap_ratio("first")["y"] > 2  # the bootstrap overstates one study's spread
    True
    """
    if not (isinstance(replicates, numbers.Integral) and not isinstance(replicates, bool) and replicates >= 2):
        raise ValueError(f"replicates = {replicates!r} is outside the valid range: an integer >= 2 (a spread needs "
                         "two)")
    if store is not None and not Path(store).is_dir():
        raise ValueError(f"store = {str(store)!r} must be an existing folder: each replicate keeps a file there")
    if not isinstance(seed, numbers.Integral) or isinstance(seed, bool) or seed < 0:
        raise ValueError(f"seed = {seed!r} is outside the valid range: a non-negative integer")
    studies = tuple(sobol(function, parameters, samples, seed=int(seed) + r,
                          store=None if store is None else Path(store) / f"replicate-{int(seed) + r}.json", **options)
                    for r in range(int(replicates)))
    return Replicated(studies)
