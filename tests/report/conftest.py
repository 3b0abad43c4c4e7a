"""Fixtures of the report's tests: figures closed after each test, the design module."""

import matplotlib.pyplot as plt
import pytest

from pmcalc.axial_module import design_module


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def module():
    return design_module()
