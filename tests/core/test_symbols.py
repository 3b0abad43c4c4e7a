"""The nomenclature: units parse, shown and SI units agree, the page lists every symbol."""

import pytest

from pmcalc import ureg
from pmcalc.core.symbols import SYMBOLS, info, nomenclature_markdown, sym
from pmcalc.core.units import angle_exponent


@pytest.mark.parametrize("key", sorted(SYMBOLS))
def test_units_parse_and_agree(key):
    s = SYMBOLS[key]
    shown, si = ureg.Unit(s.unit or "dimensionless"), ureg.Unit(s.si or "dimensionless")
    assert shown.dimensionality == si.dimensionality
    # Same angle power too, or conversions between them would carry a 2 pi.
    assert angle_exponent(s.unit or "dimensionless") == angle_exponent(s.si or "dimensionless")


def test_paper_nomenclature_is_complete():
    paper = [s for s in SYMBOLS.values() if s.in_paper]
    assert len(paper) == 66
    for key in ("d_b", "delta", "epsilon", "N_m", "P_m", "ROP", "beta_f", "phi", "mu"):
        assert SYMBOLS[key].in_paper


def test_nomenclature_page_lists_each_symbol_once():
    md = nomenclature_markdown()
    rows = md.splitlines()[2:]
    assert len(rows) == len(SYMBOLS)
    assert r"| $\delta$ | depth of cut per revolution | in/rev | m/rev |" in md


def test_lookup():
    assert info(sym("d_b")).key == "d_b"
    with pytest.raises(KeyError, match="no symbol 'nope'"):
        info("nope")
