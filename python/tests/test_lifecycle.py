"""fmi2Reset returns to the just-instantiated state; instances of different FMUs in one
process are independent."""
import itertools

import numpy as np
import pytest

from conftest import Slave, model_identifiers
from fmu_info import Info
from test_fmu_state import DT, drive


def changed_parameters(info):
    """Every non-zero parameter scaled by 1.1 (stays above a declared min >= 0)."""
    values = {}
    for name in info.parameters:
        start = float(info.by_name[name].start)
        if start != 0:
            values[name] = 1.1 * start
    return values


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_reset_restores_defaults(model_identifier):
    info = Info(model_identifier)
    fresh = Slave(model_identifier).initialize()
    slave = Slave(model_identifier)
    try:
        expected_start = fresh.get(*info.parameters, *info.calculated, *info.outputs)
        expected_run = drive(fresh, info, 0, 20)
        slave.initialize(parameters=changed_parameters(info))
        drive(slave, info, 0, 20)
        slave.fmu.reset()
        slave.fmu.setupExperiment(startTime=0.0)
        slave.fmu.enterInitializationMode()
        defaults = [float(info.by_name[n].start) for n in info.parameters]
        assert slave.get(*info.parameters) == defaults
        slave.fmu.exitInitializationMode()
        assert slave.get(*info.parameters, *info.calculated, *info.outputs) == expected_start
        assert np.array_equal(drive(slave, info, 0, 20), expected_run)
    finally:
        slave.close()
        fresh.close()


PAIRS = list(itertools.combinations(model_identifiers(), 2))


@pytest.mark.skipif(not PAIRS, reason="needs two different FMUs")
@pytest.mark.parametrize("first,second", PAIRS)
def test_interleaved_instances_are_independent(first, second):
    alone = {}
    for model in (first, second):
        slave = Slave(model).initialize()
        alone[model] = drive(slave, Info(model), 0, 100)
        slave.close()
    a, b = Slave(first).initialize(), Slave(second).initialize()
    try:
        rows = {first: [], second: []}
        for k in range(100):
            for model, slave in ((first, a), (second, b)):
                rows[model].append(drive(slave, Info(model), k, 1)[0])
        for model in (first, second):
            assert np.array_equal(np.array(rows[model]), alone[model])
    finally:
        a.close()
        b.close()
    assert DT > 0
