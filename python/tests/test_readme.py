"""The fmpy snippet of the README runs as written and shows the Example 26.2 result."""
import contextlib
import io
import os
import re

from conftest import ROOT


def test_readme_fmpy_snippet_runs():
    readme = (ROOT / "README.md").read_text()
    snippet = re.search(r"```python\n(.*?)```", readme, re.S).group(1)
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(snippet, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    text = out.getvalue()
    peak_mm = float(re.search(r"peak body displacement \[mm\]: ([0-9.]+)", text).group(1))
    # QuarterCar2DOF over the Example 26.2 bump: a few millimetres (the 1-DOF car gives ~6 mm)
    assert 3.0 < peak_mm < 8.0, text
