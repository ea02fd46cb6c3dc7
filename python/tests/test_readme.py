"""The fmpy snippet of the README runs as written and shows the Example 26.2 result."""
import re

from conftest import run_readme_snippet


def test_readme_fmpy_snippet_runs():
    text = run_readme_snippet("Example 26.2")
    peak_mm = float(re.search(r"peak body displacement \[mm\]: ([0-9.]+)", text).group(1))
    # QuarterCar2DOF over the Example 26.2 bump: a few millimetres (the 1-DOF car gives ~6 mm)
    assert 3.0 < peak_mm < 8.0, text
