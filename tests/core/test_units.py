import pytest

from pmcalc import Q_, ureg
from pmcalc.core.units import angle_exponent, fmt, sigfig


def test_one_application_registry():
    import pint

    assert ureg is pint.get_application_registry()
    # A user's own pint quantities mix with pmcalc's.
    assert (pint.Quantity(1, "ft") + Q_(12, "in")).to("in").m == 24
    assert Q_(1, "gpm").to("gallon/minute").m == 1


@pytest.mark.parametrize("x, expected", [
    (2933.3333, "2933"), (0.04, "0.04"), (66000.0, "66000"), (16.5693, "16.57"), (-1.23456, "-1.235"),
    (0.0, "0"),
])
def test_sigfig(x, expected):
    assert sigfig(x) == expected


def test_angle_exponent_and_fmt():
    assert angle_exponent("ft*lbf/(in/rev)") == 1
    assert fmt(Q_(0.1, "in/rev"), "in/rev") == "0.1 in/rev"
