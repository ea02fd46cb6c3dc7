"""Issue 10, the frequency-domain check of the comfort and road-holding figures on an ISO road
(Eq. 26.6 with the weighting; Example 26.3's a_rms and F_z,rms), through the built-in road of
QuarterCar2DOF (road.source = 1: class C, geometric mean, 20 m/s; docs/road.md): the FMU's
own comfort.body.a_w_rms, comfort.body.a_rms and tire.force_rms of long runs equal
(int G_q df)^(1/2) for q = W_k-weighted and unweighted body acceleration and the dynamic tire
load P (h - z_u), with the responses of Eq. 26.22 solved here (test_comfort_iso_road).

The built-in road feeds the car the chord of the profile over substeps of 1/32 of its shortest
wavelength, so unlike a master's first-order hold over 1 ms it also reproduces the tire load,
whose PSD reaches the top of the band. Tolerance per figure: 4.5 sigma of
the pooled mean square's relative standard error 1/sqrt(B_e N T) (halved on the r.m.s.), B_e
the figure's effective bandwidth computed exactly from G_q, plus 2e-3 for the chord (its
amplitude error at the shortest wavelength is (pi/32)^2/6 = 1.6e-3 and the top of the band
carries a small share of each figure's power). The master takes 0.5 s communication steps.
Seen: -0.05 % (a_w), -0.27 % (a_rms), -0.30 % (F_z,rms) against bounds of 4.1-5.0 %."""
import numpy as np
import pytest

from conftest import Slave
from test_comfort import wk
from test_comfort_iso_road import CLASS_C, MS, MU, K, C, P, SPEED

SEEDS, DURATION, SETTLE, STEP = [21, 22, 23], 100.0, 10.0, 0.5
# The band of the generated road [cycles/m]: to 4 cycles/m (80 Hz at 20 m/s, eight times the
# wheel hop), which keeps the built-in road's substeps (1/32 of the shortest wavelength) cheap.
BAND = (0.01, 4.0)
SIGMAS, DETERMINISTIC = 4.5, 2e-3
FIGURES = ["comfort.body.a_w_rms", "comfort.body.a_rms", "tire.force_rms"]


def responses(f):
    """Body acceleration and dynamic tire load over the road height (Eq. 26.22)."""
    s = 2j * np.pi * np.asarray(f, dtype=float)
    a11, a12 = MS * s**2 + C * s + K, -(C * s + K)
    a22 = MU * s**2 + C * s + K + P
    det = a11 * a22 - a12 * a12
    zs, zu = -a12 * P / det, a11 * P / det
    return s**2 * zs, P * (1.0 - zu)


def expected():
    """Per figure: (mean square, effective bandwidth), on a log grid of 200 001 points."""
    f = np.geomspace(BAND[0] * SPEED, BAND[1] * SPEED, 200_001)
    road = CLASS_C * (f / SPEED) ** -2 / SPEED
    accel, tire = responses(f)
    out = []
    for g in (np.abs(wk(f) * accel) ** 2 * road, np.abs(accel) ** 2 * road, np.abs(tire) ** 2 * road):
        mean_square = np.trapezoid(g, f)
        out.append((mean_square, mean_square**2 / np.trapezoid(g**2, f)))
    return out


def simulate(seed):
    """Mean squares of the figures over [SETTLE, DURATION] from the FMU's accumulators."""
    car = Slave("QuarterCar2DOF", instance_name=f"car{seed}")
    try:
        car.fmu.setupExperiment(startTime=0.0)
        car.fmu.setInteger([car.vr["road.source"], car.vr["road.random.seed"]], [1, seed])
        car.fmu.setReal([car.vr["road.random.band_high"]], [BAND[1]])
        car.fmu.setBoolean([car.vr["comfort.enabled"]], [True])
        car.fmu.enterInitializationMode()
        car.fmu.exitInitializationMode()
        vrs = [car.vr[name] for name in FIGURES]
        at_settle = None
        for k in range(round(DURATION / STEP)):
            car.fmu.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
            if (k + 1) * STEP == SETTLE:
                at_settle = np.array(car.fmu.getReal(vrs))
        at_end = np.array(car.fmu.getReal(vrs))
    finally:
        car.close()
    return (at_end**2 * DURATION - at_settle**2 * SETTLE) / (DURATION - SETTLE)


def test_comfort_and_tire_load_on_the_built_in_iso_road_equal_the_frequency_domain():
    pooled = np.mean([simulate(seed) for seed in SEEDS], axis=0)
    for name, got, (mean_square, bandwidth) in zip(FIGURES, pooled, expected()):
        sigma = 0.5 / np.sqrt(bandwidth * len(SEEDS) * (DURATION - SETTLE))
        tolerance = SIGMAS * sigma + DETERMINISTIC
        assert np.sqrt(got) == pytest.approx(np.sqrt(mean_square), rel=tolerance), (
            name, np.sqrt(got), np.sqrt(mean_square), tolerance)
