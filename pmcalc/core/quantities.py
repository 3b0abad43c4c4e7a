"""Public arguments in, results out: the one conversion at pmcalc's boundary.

Every public function turns each argument into SI floats with :func:`arg` (unit
attached, dimension right, angle present where the symbol is per revolution,
value inside the symbol's physical range, narrowed where the model needs it) and
hands its result back with :func:`result`, in the unit the report shows that
symbol in. Counts (harmonics, pistons, modules) pass :func:`count`, friction
coefficients :func:`friction`.
"""

from __future__ import annotations

import math
import numbers

import numpy as np
import pint

from .symbols import info
from .units import Q_, require_range, to_magnitude


def arg(value, name: str, key: str, *, low=None, high=None, low_inclusive=None, high_inclusive=None,
        absolute=None):
    """``value`` (a quantity) as SI floats for symbol ``key``; ``name`` is the parameter's name.

    The valid range is the symbol's own (:mod:`pmcalc.core.symbols`); ``low``/``high``
    (SI) and their inclusiveness narrow it where a model needs more (a motor's
    rating, a swash angle below 45 deg). An absolute pressure's refusal says so:
    ``absolute`` (default: the symbol's meaning says "absolute", as P_s and P_e do).

    >>> arg(Q_(-5, "psi"), "exhaust_pressure", "P_e")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: exhaust_pressure = -5 psi is outside the valid range (0, inf) psi (absolute)

    >>> from pmcalc import Q_
    >>> float(arg(Q_(8, "in"), "bit_diameter", "d_b"))
    0.2032
    >>> arg(Q_(8, "psi"), "bit_diameter", "d_b")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    pint.errors.DimensionalityError: ... bit_diameter (d_b, bit diameter) needs a unit of [length], e.g. 'in'
    """
    meta = info(key)
    x = to_magnitude(value, name, meta.si, meta.unit, meaning=f"{key}, {meta.meaning}")
    if meta.unit and Q_(0.0, meta.unit).to(meta.si).magnitude != 0:  # degC: an offset, not a factor
        def scale(v, _si=meta.si, _unit=meta.unit):
            return float(Q_(v, _si).to(_unit).magnitude)
    else:
        scale = float(Q_(1.0, meta.si).to(meta.unit).magnitude) if meta.unit else 1.0
    return require_range(
        x, name, meta.unit,
        meta.low if low is None else low, meta.high if high is None else high,
        meta.low_inclusive if low_inclusive is None else low_inclusive,
        meta.high_inclusive if high_inclusive is None else high_inclusive, scale,
        note="absolute" if (("absolute" in meta.meaning) if absolute is None else absolute) else "")


def result(x, key: str):
    """SI floats of symbol ``key`` as a quantity in its display unit (a scalar stays a scalar)."""
    meta = info(key)
    x = np.asarray(x, dtype=float)
    return Q_(x.item() if x.ndim == 0 else x, meta.si).to(meta.unit)


def angle(theta, name: str = "theta"):
    """A rotor angle (a quantity in deg or rad) as radians, any real value.

    >>> from pmcalc import Q_
    >>> round(float(angle(Q_(180, "deg"))), 6)
    3.141593
    """
    return arg(theta, name, "theta")


def speed(value, name: str = "rotary_speed"):
    """A rotary speed (rpm, rad/s; not Hz) as rad/s, >= 0 (at rest allowed).

    >>> from pmcalc import Q_
    >>> round(float(speed(Q_(60, "rpm"))), 6)
    6.283185
    """
    # Validated as N_m (shown in rpm, the unit a driller reads), returned as omega = 2 pi N_m.
    return 2 * math.pi * arg(value, name, "N_m", low=0.0, low_inclusive=True)


def count(value, name: str, meaning: str = "") -> int:
    """``value`` as an int, refusing anything but 1, 2, 3, ... (a float such as 2.0 is accepted).

    >>> count(3.0, "modules")
    3
    """
    if isinstance(value, pint.Quantity):
        value = value.to("dimensionless").magnitude
    ok = isinstance(value, numbers.Real) and not isinstance(value, bool)
    ok = ok and math.isfinite(value) and value == int(value) and value >= 1
    if not ok:
        raise ValueError(f"{name} = {value!r} is outside the valid range: a positive integer "
                         f"(1, 2, 3, ...){meaning}")
    return int(value)


def number(value, name: str, key: str, **narrow):
    """A dimensionless argument of symbol ``key`` (a plain number or a dimensionless quantity) as floats,
    inside the symbol's range (narrowed as in :func:`arg`).

    >>> float(number(1.5, "factor", "k_r"))
    1.5
    """
    if isinstance(value, pint.Quantity):
        value = value.to("dimensionless").magnitude
    meta = info(key)
    bounds = dict(low=meta.low, high=meta.high, low_inclusive=meta.low_inclusive,
                  high_inclusive=meta.high_inclusive)
    bounds.update({k: v for k, v in narrow.items() if v is not None})
    return require_range(np.asarray(value, dtype=float), name, "", bounds["low"], bounds["high"],
                         bounds["low_inclusive"], bounds["high_inclusive"])


def friction(value, name: str = "friction"):
    """A friction coefficient mu (a number or a dimensionless quantity) as floats in [0, 1).

    >>> float(friction(0.05))
    0.05
    """
    # mu = 1 would put the friction angle at 45 deg, where eq. (15) wedges at every useful angle.
    return number(value, name, "mu", high_inclusive=False)


# -- generated unit twins ---------------------------------------------------------------------------------------
def _range_text(meta, narrow: dict) -> str:
    low, high = narrow.get("low", meta.low), narrow.get("high", meta.high)
    lo_inc = narrow.get("low_inclusive", meta.low_inclusive)
    hi_inc = narrow.get("high_inclusive", meta.high_inclusive)
    if not meta.unit:
        show = float
    elif Q_(0.0, meta.unit).to(meta.si).magnitude != 0:  # degC: an offset, not a factor
        def show(v):
            return float(Q_(v, meta.si).to(meta.unit).magnitude)
    else:
        factor = float(Q_(1.0, meta.si).to(meta.unit).magnitude)

        def show(v):
            return v * factor
    from .units import label, sigfig

    lo = f"{'[' if lo_inc else '('}{sigfig(show(low)) if math.isfinite(low) else '-inf'}"
    hi = f"{sigfig(show(high)) if math.isfinite(high) else 'inf'}{']' if hi_inc else ')'}"
    return f"{lo}, {hi}" + (f" {label(meta.unit)}" if meta.unit else "")


def twin(si_function, returns, *, pointwise: bool = False, options: tuple = (), **parameters):
    """A decorator that generates a quantity function (or method) from its SI twin and the symbol table.

    The decorated function is a stub: its signature (names, defaults, keyword-only markers) and its docstring
    (summary, equation, references, examples) are kept; its body is not run. Each parameter named in ``parameters``
    is converted by :func:`arg` against its symbol's range (``name="key"``, or ``name=("key", {"low": ...})`` to
    narrow it as :func:`arg` does), or by a converter (``name=callable``, taking the value and the parameter's name
    and returning SI floats; its docstring's first line describes it). The SI twin is called with the converted
    arguments, by keyword where its parameters are named for the symbols, else in the stub's order (a method's twin,
    named by ``si_function`` as a string, on ``self``; a stub without parameters may name an SI attribute or
    property, read rather than called: see :func:`twin_property`) and its result returned as a quantity of symbol
    ``returns`` (:func:`result`), or through ``returns`` if it is a callable (the SI result in, the quantity out;
    its docstring's first line describes it, as :func:`speed_result` does). ``pointwise``: the SI twin takes scalars
    only (a quadrature, a cached state), so it is called at each point of the broadcast arguments (numpy's
    ``vectorize``) and the results gathered into an array of their shape.

    A range that depends on the call (a motor's own rating, unless asked to extrapolate): a converter, or the
    ``returns`` callable, that takes a third (second) argument gets the call's bound arguments
    (:class:`inspect.BoundArguments`: ``call.arguments["self"]``, the other parameters as given). ``options`` name
    parameters that only such converters read (a flag like ``extrapolate``): converted, not passed to the SI twin.

    A numpydoc ``Parameters`` block (where the stub has parameters) and a ``Returns`` block, with each symbol's
    meaning, unit and valid range, is generated into the docstring, after its summary: units are written once, in
    the symbol table.

    This is what :mod:`fluids` does with its units wrapper (Bell, fluids.units), here from pmcalc's own symbols.
    """
    import functools
    import inspect
    import re

    from .units import label

    def decorate(stub):
        sig = inspect.signature(stub)
        names = list(sig.parameters)
        method = bool(names) and names[0] == "self"
        params = names[1:] if method else names
        missing = [p for p in params if p not in parameters]
        unknown = [p for p in parameters if p not in params]
        if missing or unknown:
            raise TypeError(f"twin of {stub.__qualname__}: no converter for {missing}, no parameter {unknown}")
        unknown_options = [p for p in options if p not in params]
        if unknown_options:
            raise TypeError(f"twin of {stub.__qualname__}: options {unknown_options} are not parameters")

        def takes(function, count):  # whether ``function`` takes ``count`` positional arguments (the call's context)
            try:
                return len(inspect.signature(function).parameters) >= count
            except (TypeError, ValueError):  # a builtin without a signature: the value (and name) only
                return False

        converters, lines = {}, ["", "Parameters", "----------"] if params else []
        contextual = set()
        for p in params:
            spec = parameters[p]
            default = sig.parameters[p].default
            tail = "" if default is inspect.Parameter.empty else f", default {default!r}"
            if callable(spec):
                converters[p] = spec
                if takes(spec, 3):
                    contextual.add(p)
                doc = (inspect.getdoc(spec) or "").splitlines()
                lines += [f"{p} : {doc[0] if doc else 'see the summary'}{tail}"]
                continue
            key, narrow = (spec, {}) if isinstance(spec, str) else spec
            meta = info(key)
            converters[p] = functools.partial(_convert, key=key, narrow=narrow)
            kind = f"Quantity ({label(meta.unit)})" if meta.unit else "float"
            lines += [f"{p} : {kind}{tail}", f"    {meta.meaning} ({key}), valid {_range_text(meta, narrow)}"]
        if callable(returns):
            doc = (inspect.getdoc(returns) or "").splitlines()
            lines += ["", "Returns", "-------", doc[0] if doc else "Quantity"]
            convert_out = returns
            out_in_context = takes(returns, 2)
        else:
            out_in_context = False
            out = info(returns)
            lines += ["", "Returns", "-------", f"Quantity ({label(out.unit)})" if out.unit else "float",
                      f"    {out.meaning} ({returns})"]
            convert_out = functools.partial(result, key=returns)
        doc = inspect.getdoc(stub) or ""
        # numpydoc's order: the summary and its description, then Parameters and Returns, then the other sections
        found = re.search(r"^(References|Examples|Notes|See Also|Raises)\n-{3,}$", doc, flags=re.M)
        head, rest = (doc[:found.start()].rstrip("\n"), doc[found.start():]) if found else (doc.rstrip("\n"), "")
        block = "\n".join(lines)

        # The SI twin's arguments: by keyword where its parameters are named for the symbols (eq. 11's A_p, p_1,
        # ...), else in the stub's order.
        forwarded = [p for p in params if p not in options]
        keys = [parameters[p] if isinstance(parameters[p], str) else
                (parameters[p][0] if isinstance(parameters[p], tuple) else None) for p in forwarded]
        si_names = set() if method else set(inspect.signature(si_function).parameters)
        by_keyword = not method and all(k in si_names for k in keys)

        def si_by_keyword(*values):
            return si_function(**dict(zip(keys, values, strict=True)))

        def call(core, values):
            if pointwise:
                return np.vectorize(core, otypes=[float])(*values)
            return core(*values)

        @functools.wraps(stub)
        def wrapper(*args, **kwargs):
            bound = sig.bind(*args, **kwargs)
            bound.apply_defaults()
            converted = {p: converters[p](bound.arguments[p], p, bound) if p in contextual else
                         converters[p](bound.arguments[p], p) for p in params}
            values = [converted[p] for p in forwarded]

            def out(value):
                return convert_out(value, bound) if out_in_context else convert_out(value)

            if method:
                core = getattr(bound.arguments["self"], si_function)
                # A property's twin may be an SI attribute (a number or an array, read) or a method (called).
                if not params and not callable(core):
                    return out(core)
                return out(call(core, values))
            return out(call(si_by_keyword if by_keyword else si_function, values))

        wrapper.__doc__ = head + ("\n" + block if block else "") + ("\n\n" + rest if rest else "")
        wrapper.__twin_of__ = si_function if isinstance(si_function, str) else si_function.__name__
        return wrapper

    return decorate


def twin_property(si_name: str, returns):
    """A property generated by :func:`twin` from the SI member ``si_name`` (an attribute, a property or a method
    called without arguments) and the symbol ``returns``: ``@twin_property("stroke_si", "S")`` over a stub
    ``def stroke(self)`` whose docstring (summary, equation) is kept, a numpydoc ``Returns`` block generated."""
    def decorate(stub):
        return property(twin(si_name, returns)(stub))

    return decorate


def speed_result(omega):
    """Quantity (rpm): rotary speed (N_m), of a rotor speed omega computed in rad/s

    The inverse of :func:`speed` at the boundary: SI cores that turn a flow into a rotor speed work in rad/s
    (omega = 2 pi N_m), the report shows N_m's unit.
    """
    x = np.asarray(omega, dtype=float)
    return Q_(x.item() if x.ndim == 0 else x, "rad/s").to(info("N_m").unit)


def _convert(value, name, *, key, narrow):
    if not info(key).unit:  # a dimensionless symbol: a number or a dimensionless quantity
        return number(value, name, key, **narrow)
    return arg(value, name, key, **narrow)
