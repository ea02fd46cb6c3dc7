"""Exact stepping for piecewise-linear roads, convergence for a height-only master, one big
step vs many small ones, and the status functions. Generic over every packaged FMU."""
import numpy as np
import pytest
from fmpy.fmi2 import fmi2LastSuccessfulTime, fmi2Terminated

import master
from conftest import Slave, model_identifiers, step_independence
from fmu_info import Info


def simulate(model_identifier, dt, mode, outputs=None, t_end=1.0, roads=None):
    info = Info(model_identifier)
    outputs = outputs or info.outputs
    times = master.grid(t_end, dt)
    slave = Slave(model_identifier)
    try:
        y = master.run(slave, roads or master.kinked_roads(info), times, mode, outputs)
    finally:
        slave.close()
    return times, y


@pytest.mark.parametrize("model_identifier", model_identifiers())
@pytest.mark.parametrize("mode", ["derivative", "rate"])
def test_coarse_steps_equal_fine_steps_for_kinked_road(model_identifier, mode):
    # Kinks at multiples of 0.05 s lie on both grids: the road is a line over every step, so
    # both runs are the exact solution; they differ by round-off only (1e-10 of each
    # output's peak allows ~1e4 steps of 1e-14 error growth), or by the integration
    # tolerance for the integrated FMUs.
    _, coarse = simulate(model_identifier, 1e-2, mode)
    _, fine = simulate(model_identifier, 1e-4, mode)
    fine = fine[::100]
    peak = np.max(np.abs(fine), axis=0)
    # the road moves every state (an output that stays 0, e.g. the vertical acceleration of a
    # passenger on the symmetry plane, must then be 0 in both runs)
    states = [Info(model_identifier).outputs.index(n) for n in Info(model_identifier).state_outputs()]
    assert np.all(peak[states] > 0)
    assert np.all(np.abs(coarse - fine) <= step_independence(model_identifier) * peak)


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_height_only_master_converges_linearly(model_identifier):
    # Holding h over each step (h_dot left 0) delays the road by dt/2 on average: the states
    # converge to the continuous-road solution with an O(dt) error, halving with dt (ratio
    # 1.7..2.3). Reference: the exact run with input derivatives (previous test). The first
    # error is at most 20 % of the peak (a massless axle's roll rate follows the held slope
    # instantly, Roll3DOF).
    states = Info(model_identifier).state_outputs()
    errors = []
    for dt in (1e-3, 5e-4, 2.5e-4):
        _, held = simulate(model_identifier, dt, "height", states)
        _, exact = simulate(model_identifier, dt, "derivative", states)
        stride = int(round(1e-3 / dt))
        errors.append(np.max(np.abs(held - exact)[::stride], axis=0) / np.max(np.abs(exact), axis=0))
    errors = np.array(errors)
    assert np.all(errors[0] < 0.2), errors
    ratios = errors[:-1] / errors[1:]
    assert np.all((ratios > 1.7) & (ratios < 2.3)), ratios


def ramp_run(model_identifier, steps, mode):
    info = Info(model_identifier)
    roads = [lambda t, j=j: 0.02 * (1 + j) * t for j in range(len(info.heights))]
    states = info.state_outputs()
    return simulate(model_identifier, 1.0 / steps, mode, states, t_end=1.0, roads=roads)[1][-1]


@pytest.mark.parametrize("model_identifier", model_identifiers())
@pytest.mark.parametrize("mode", ["derivative", "rate"])
def test_one_big_step_equals_thousand_small_steps(model_identifier, mode):
    # A ramp is one line: 1 step of 1 s and 1000 of 1 ms are both exact, so the states
    # (displacements and velocities) agree to 1e-10 relative. (Outputs such as the
    # suspension deflection are small differences of states and lose digits to cancellation.)
    # Integrated FMUs: to their tolerance.
    big, small = ramp_run(model_identifier, 1, mode), ramp_run(model_identifier, 1000, mode)
    tolerance = step_independence(model_identifier)
    assert np.all(np.abs(big - small) <= tolerance * np.maximum(np.abs(small), 1e-300)), (big, small)
    assert np.all(small != 0)


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_status_reports_last_successful_time(model_identifier):
    slave = Slave(model_identifier).initialize()
    try:
        for _ in range(7):
            slave.step(0.125)  # exact binary fractions: the time is exact too
            assert slave.fmu.getRealStatus(fmi2LastSuccessfulTime) == slave.time
            assert slave.fmu.getBooleanStatus(fmi2Terminated) is False
        assert slave.time == 0.875
    finally:
        slave.close()
