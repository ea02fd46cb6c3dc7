"""Every packaged FMU passes fmpy's validation (schema and model-description rules)."""
from fmpy.validation import validate_fmu
import pytest

from conftest import all_fmus


@pytest.mark.parametrize("path", all_fmus())
def test_validate_fmu_reports_no_problem(path):
    problems = validate_fmu(path)
    assert problems == [], problems
