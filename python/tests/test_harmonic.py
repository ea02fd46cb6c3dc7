"""Harmonic road h = h_0 sin(w t): the steady-state amplitude of body.z follows Eq. 26.11
(1 DOF) and Eq. 26.24 (2 DOF), and the whole time history equals the exact response to the
chord-interpolated sine computed here with scipy.linalg.expm."""
import numpy as np
import pytest
from scipy.linalg import expm

import chapter
import master
from conftest import Slave

H0 = 0.01  # [m]
AMPLITUDE = {"QuarterCar1DOF": chapter.amplitude_1dof, "QuarterCar2DOF": chapter.amplitude_2dof}
FREQUENCIES_HZ = [1.0, 10.0 / (2 * np.pi), 3.0]  # below, at and above the body resonance


def sine(omega):
    return lambda t: H0 * np.sin(omega * t)


def slowest_decay_rate(model):
    a, _, _ = chapter.first_order(model)
    return -np.max(np.linalg.eigvals(a).real)


def chord_response(model, times, h):
    """Exact [q; q'] for the road interpolated linearly between the samples h(times):
    z = [y; h; r] obeys z' = [A b_h b_r; 0 0 1; 0 0 0] z on each interval (Van Loan)."""
    a, b_h, b_r = chapter.first_order(model)
    n = len(a)
    aug = np.zeros((n + 2, n + 2))
    aug[:n, :n], aug[:n, n], aug[:n, n + 1], aug[n, n + 1] = a, b_h, b_r, 1.0
    dt = times[1] - times[0]
    phi = expm(aug * dt)[:n]
    y = np.zeros((len(times), n))
    for k in range(len(times) - 1):
        r = (h[k + 1] - h[k]) / dt
        y[k + 1] = phi @ np.concatenate([y[k], [h[k], r]])
    return y


def fitted_amplitude(t, z, omega):
    """Least-squares a sin + b cos + offset over whole periods; returns sqrt(a^2 + b^2)."""
    basis = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, z, rcond=None)
    return np.hypot(a, b)


@pytest.mark.parametrize("model_identifier", ["QuarterCar1DOF", "QuarterCar2DOF"])
@pytest.mark.parametrize("frequency", FREQUENCIES_HZ)
def test_steady_state_amplitude_follows_chapter(model_identifier, frequency):
    omega = 2 * np.pi * frequency
    period = 1 / frequency
    # Linear interpolation of the sine changes its amplitude by ~(w dt)^2/12 (< 1e-7 here),
    # so dt = period / n with w dt <= 8e-4 keeps the grid on whole periods.
    n = int(np.ceil(2 * np.pi / 8e-4))
    dt = period / n
    # Transients decay as exp(-sigma t): 20 / sigma takes them below 2e-9 of their start.
    settle = np.ceil(20 / slowest_decay_rate(chapter.MODELS[model_identifier]()) / period)
    periods = int(settle) + 2
    times = np.arange(periods * n + 1) * dt
    slave = Slave(model_identifier)
    try:
        z = master.run(slave, [sine(omega)], times, "derivative", ["body.z"])[:, 0]
    finally:
        slave.close()
    window = slice((periods - 2) * n, periods * n)  # the last two whole periods
    ratio = fitted_amplitude(times[window], z[window], omega) / H0
    expected = AMPLITUDE[model_identifier](omega)
    assert ratio == pytest.approx(expected, rel=1e-6)


@pytest.mark.parametrize("model_identifier", ["QuarterCar1DOF", "QuarterCar2DOF"])
@pytest.mark.parametrize("mode", ["derivative", "rate"])
def test_time_history_equals_exact_chord_response(model_identifier, mode):
    # The FMU steps exactly for a road that is a line over each step, so its output equals
    # the independent matrix-exponential solution to round-off (1e-11 of the peak after
    # 3000 steps of ~1e-16 each), for a coarse dt = 1e-3 s and a 5 Hz sine.
    omega, times = 2 * np.pi * 5.0, master.grid(3.0, 1e-3)
    slave = Slave(model_identifier)
    try:
        z = master.run(slave, [sine(omega)], times, mode, ["body.z"])[:, 0]
    finally:
        slave.close()
    reference = chord_response(chapter.MODELS[model_identifier](), times, sine(omega)(times))
    assert np.max(np.abs(z - reference[:, 0])) <= 1e-11 * np.max(np.abs(reference[:, 0]))
