"""Shared by the doctests under lib/ and the tests under tests/: figures made by one example are
closed after it, so a run never piles up open pyplot figures."""

import pytest


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import sys

    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")
