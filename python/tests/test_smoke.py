"""Every packaged FMU passes fmpy's validation (schema and model-description rules)."""
from fmpy.validation import validate_fmu
import pytest

from conftest import all_fmus


@pytest.mark.parametrize("path", all_fmus())
def test_validate_fmu_reports_no_problem(path):
    problems = validate_fmu(path)
    assert problems == [], problems


# The FMUs whose dependency factors change in time: a switching nonlinear variant (any
# damper.*kind parameter) or RoadProfile's road rates V h'(x).
def _factors_change(md):
    names = {v.name for v in md.modelVariables}
    return md.coSimulation.modelIdentifier == "RoadProfile" or any(
        n.startswith("damper.") and n.endswith(".kind") for n in names)


@pytest.mark.parametrize("path", all_fmus())
def test_dependencies_kind_says_whether_the_factor_is_fixed(path):
    """ModelStructure (FMI 2.0): "fixed" only where every factor stays what it is after
    initialization (the linear models), "dependent" where it changes in time."""
    from fmpy import read_model_description
    md = read_model_description(path)
    expected = "dependent" if _factors_change(md) else "fixed"
    kinds = {k for u in md.outputs for k in (u.dependenciesKind or [])}
    assert kinds == {expected}, (md.coSimulation.modelIdentifier, kinds)
