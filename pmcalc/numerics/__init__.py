"""Generic numerical methods, compiled where it pays; they know nothing of the motor.

- :mod:`.radau`: Radau IIA of order 5 in numba for any system passed to it (a port of scipy's ``Radau``,
  under scipy's licence);
- :mod:`.dense`: its dense output, in numpy.

The package imports neither on its own: reading a dense solution does not load numba.
"""
