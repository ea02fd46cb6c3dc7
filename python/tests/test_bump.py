"""Example 26.2: a 0.3 m long, 0.1 m high sinusoidal bump (Eq. 26.19) crossed at V = 30 m/s,
simulated with fmpy.simulate_fmu and compared with scipy's solve_ivp of Eqs. 26.7 / 26.22."""
import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.integrate import solve_ivp

import chapter
from conftest import fmu_path

H0, LENGTH, SPEED = 0.1, 0.3, 30.0  # h_0 [m], x_2 - x_1 [m], V [m/s] (Example 26.2)
T1 = 0.05  # the wheel reaches the bump at x_1 = V T1 (on every grid used here)
T2 = T1 + LENGTH / SPEED  # and leaves it at x_2
T_END = 1.5


def bump(t):
    """h(t) and h'(t) by Eqs. 26.19-26.21 with x = V t; h' right-continuous at the kinks."""
    t = np.asarray(t, dtype=float)
    on = (t >= T1) & (t < T2)
    phase = np.pi * SPEED * (t - T1) / LENGTH
    h = np.where(on, H0 * np.sin(phase), 0.0)
    h_dot = np.where(on, np.pi * SPEED * H0 / LENGTH * np.cos(phase), 0.0)
    return h, h_dot


def reference(model, times):
    """[q; q'] at `times` from solve_ivp, integrated piecewise over the smooth parts."""
    a, b_h, b_r = chapter.first_order(model)

    def rhs(t, y):
        h, h_dot = bump(min(t, np.nextafter(T2, 0)) if t >= T1 else t)
        return a @ y + b_h * h + b_r * h_dot

    y0 = np.zeros(len(a))  # at rest before the bump
    on = solve_ivp(rhs, (T1, T2), y0, method="DOP853", rtol=1e-11, atol=1e-15, dense_output=True)
    free = solve_ivp(lambda t, y: a @ y, (T2, T_END), on.y[:, -1], method="DOP853",
                     rtol=1e-11, atol=1e-15, dense_output=True)
    out = np.zeros((len(times), len(a)))
    for i, t in enumerate(times):
        if T1 <= t <= T2:
            out[i] = on.sol(t)
        elif t > T2:
            out[i] = free.sol(t)
    return out


def simulate(model_identifier, dt):
    times = np.arange(int(round(T_END / dt)) + 1) * dt
    h, h_dot = bump(times)
    signals = np.array(list(zip(times, h, h_dot)),
                       dtype=[("time", float), ("road.h", float), ("road.h_dot", float)])
    result = simulate_fmu(fmu_path(model_identifier), stop_time=T_END, output_interval=dt,
                          input=signals, output=["body.z", "body.v"])
    return result["time"], result["body.z"]


def body_error(model_identifier, dt):
    times, z = simulate(model_identifier, dt)
    z_ref = reference(chapter.MODELS[model_identifier](), times)[:, 0]
    return np.max(np.abs(z - z_ref)), z_ref


@pytest.mark.parametrize("model_identifier", ["QuarterCar1DOF", "QuarterCar2DOF"])
def test_bump_matches_independent_integration(model_identifier):
    # The FMU sees h as a line from each communication point with slope h'(t_k): the input
    # differs from the bump by O(h'' dt^2), so the error is O(dt^2): it must shrink ~4x when
    # dt halves (3.8..4.2 allows for the non-asymptotic part), and at dt = 1e-4 s it is below
    # 1e-3 of the peak (h'' dt^2 / 2 / h_0 = (pi V / L)^2 dt^2 / 2 = 5e-4, filtered by the car).
    coarse, _ = body_error(model_identifier, 2e-4)
    fine, z_ref = body_error(model_identifier, 1e-4)
    peak = np.max(np.abs(z_ref))
    assert fine < 1e-3 * peak, (fine, peak)
    assert 3.8 < coarse / fine < 4.2, (coarse, fine)


def test_one_dof_peak_is_six_millimetres():
    # Example 26.2: "maximum displacement of 6 mm (6% of the displacement of the supporting
    # point)", printed to one significant figure: 5.5 mm .. 6.5 mm.
    times, z = simulate("QuarterCar1DOF", 1e-4)
    assert 5.5e-3 <= np.max(np.abs(z)) <= 6.5e-3, np.max(np.abs(z))
