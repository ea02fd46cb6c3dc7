"""Issue 10: on an ISO 8608 class road, the FMU's own comfort.body.a_w_rms of a long
QuarterCar2DOF run (RoadProfile -> QuarterCar2DOF through fmpy) equals the frequency-domain
value computed here, (int |W_k(f)|^2 |H_a(f)|^2 G(f) df)^(1/2) (Eq. 26.6 with the weighting),
with H_a the body acceleration over the road height of Eq. 26.22 (Example 26.3's car, solved
here from the two equations of motion, independently of the crate), |W_k| of ISO 2631-1
Annex A (test_comfort.wk) and G(f) = S(f/V)/V, S(n) = c n^-2 (Eq. 26.1, class C: c = 2.56e-6
m^2 cycles/m, Table 26.1) over the generated band 0.01-10 cycles/m (Eq. 26.3).

Statistical tolerance (as test_studies_rms). The road is a sum of normal random harmonics, so
a_w is a Gaussian process; the time mean of a_w^2 over T has relative standard error
1/sqrt(B_e T) with the effective bandwidth B_e = (int G_aw df)^2 / int G_aw^2 df, computed
here exactly from the expected PSD G_aw = |W_k H_a|^2 G (no Welch estimate). N seeds of
T = 150 s after 10 s of settling (the slowest pole, W_k's 0.4 Hz high pass, decays by e^-17):
1/sqrt(B_e N T) on the pooled mean square, half that on the r.m.s.; the bound is 4.5 sigma
plus 2e-3 for the deterministic errors (the road's tangent line over a 1 ms step, O((2 pi f
dt)^2/6), 7e-4 at the 10 Hz wheel hop and less where W_k has the power)."""
import numpy as np
import pytest

from conftest import Slave
from test_comfort import wk

SPEED, CLASS_C, BAND = 20.0, 2.56e-6, (0.01, 10.0)
SEEDS, DURATION, SETTLE, STEP = [11, 12, 13], 150.0, 10.0, 1e-3
SIGMAS, DETERMINISTIC = 4.5, 2e-3
# Example 26.3 (QuarterCar2DOF defaults): m_s, m_u, K, c, P; no tire damping, straight guide.
MS, MU, K, C, P = 250.0, 25.0, 25e3, 2150.0, 1e5


def body_acceleration_response(f):
    """H_a = s^2 z_s / h of m_s z_s'' = K (z_u - z_s) + c (z_u' - z_s'),
    m_u z_u'' = -K (z_u - z_s) - c (z_u' - z_s') + P (h - z_u)."""
    s = 2j * np.pi * np.asarray(f, dtype=float)
    a11, a12 = MS * s**2 + C * s + K, -(C * s + K)
    a22 = MU * s**2 + C * s + K + P
    zs = -a12 * P / (a11 * a22 - a12 * a12)
    return s**2 * zs


def weighted_psd(f):
    """G_aw(f) [(m/s^2)^2/Hz]: |W_k H_a|^2 times the road's temporal PSD at SPEED."""
    road = CLASS_C * (f / SPEED) ** -2 / SPEED
    return (wk(f) * np.abs(body_acceleration_response(f))) ** 2 * road


def frequency_domain():
    """(mean square, effective bandwidth) over the band in time, f = V n, on a log grid of
    200 001 points (the integrand is smooth: trapezoid error far below 1e-6)."""
    f = np.geomspace(BAND[0] * SPEED, BAND[1] * SPEED, 200_001)
    g = weighted_psd(f)
    mean_square = np.trapezoid(g, f)
    return mean_square, mean_square**2 / np.trapezoid(g**2, f)


def simulate(seed):
    """Mean square of a_w over [SETTLE, DURATION] from the FMU's accumulated a_w_rms."""
    road = Slave("RoadProfile", instance_name=f"road{seed}")
    car = Slave("QuarterCar2DOF", instance_name=f"car{seed}")
    try:
        road.fmu.setupExperiment(startTime=0.0)
        road.fmu.setInteger([road.vr["random.seed"]], [seed])
        road.fmu.enterInitializationMode()
        road.fmu.exitInitializationMode()
        car.fmu.setupExperiment(startTime=0.0)
        car.fmu.setBoolean([car.vr["comfort.enabled"]], [True])
        car.fmu.enterInitializationMode()
        car.fmu.exitInitializationMode()
        outputs = [road.vr["road.h"], road.vr["road.h_dot"]]
        inputs = [car.vr["road.h"], car.vr["road.h_dot"]]
        rms = car.vr["comfort.body.a_w_rms"]
        settle_steps, steps = round(SETTLE / STEP), round(DURATION / STEP)
        at_settle = None
        for k in range(steps):
            t = k * STEP
            car.fmu.setReal(inputs, road.fmu.getReal(outputs))
            car.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            road.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            if k + 1 == settle_steps:
                at_settle = car.fmu.getReal([rms])[0]
        at_end = car.fmu.getReal([rms])[0]
    finally:
        car.close()
        road.close()
    return (at_end**2 * DURATION - at_settle**2 * SETTLE) / (DURATION - SETTLE)


def test_weighted_rms_on_an_iso_road_equals_the_frequency_domain_value():
    mean_square, bandwidth = frequency_domain()
    assert 1.0 < bandwidth < 50.0, bandwidth  # body mode to wheel hop, shaped by W_k
    pooled = np.mean([simulate(seed) for seed in SEEDS])
    sigma = 0.5 / np.sqrt(bandwidth * len(SEEDS) * (DURATION - SETTLE))
    tolerance = SIGMAS * sigma + DETERMINISTIC
    got, expected = np.sqrt(pooled), np.sqrt(mean_square)
    assert got == pytest.approx(expected, rel=tolerance), (got, expected, tolerance)
