"""The foundation every other layer stands on: units, symbols, the argument boundary, data loaders.

- :mod:`.units`: the one pint registry (``ureg``, ``Q_``), rounding and labels for display;
- :mod:`.symbols`: every symbol of the paper (and of this report), defined once;
- :mod:`.quantities`: the one conversion of public arguments to SI floats and back;
- :mod:`.data`: the loaders of ``data/``, each value with its provenance.

Nothing here imports from the equations, the models or the report.
"""
