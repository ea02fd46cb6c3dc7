"""Comfort statistics of the quarter cars (issue 10, opt-in with comfort.enabled): closed forms on
a sine road, step-size independence on a piecewise-linear road, FMU state continuation bit for
bit, and the bare exact step unchanged when disabled."""
import numpy as np
import pytest

from conftest import Slave

COMFORT = [
    "comfort.body.a_w", "comfort.body.a_w_rms", "comfort.body.running_rms", "comfort.body.mtvv",
    "comfort.body.vdv", "comfort.body.a_rms", "tire.force_rms", "suspension.travel_accumulated",
    "suspension.travel_max_jounce", "suspension.travel_max_rebound",
]
STATISTICS = COMFORT[1:]
MODELS = ["QuarterCar1DOF", "QuarterCar2DOF"]


def wk(f):
    """|W_k| of ISO 2631-1 Annex A (wk_response)."""
    return np.abs(wk_response(f))


def wk_response(f):
    """W_k(2 pi i f) of ISO 2631-1 Annex A (Table A.2 parameters), written independently of the crate:
    band limit (high pass 0.4 Hz, low pass 100 Hz, Q = 1/sqrt 2), a-v transition
    (f3 = f4 = 12.5 Hz, Q4 = 0.63) and upward step (f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91)."""
    s = 2j * np.pi * np.asarray(f, dtype=float)
    w = lambda hz: 2 * np.pi * hz  # noqa: E731
    q1 = 1 / np.sqrt(2)
    w1, w2, w3, w4, w5, w6 = w(0.4), w(100), w(12.5), w(12.5), w(2.37), w(3.35)
    high = s**2 / (s**2 + w1 / q1 * s + w1**2)
    low = w2**2 / (s**2 + w2 / q1 * s + w2**2)
    transition = (s + w3) * w4**2 / ((s**2 + w4 / 0.63 * s + w4**2) * w3)
    step = (s**2 + w5 / 0.91 * s + w5**2) / (s**2 + w6 / 0.91 * s + w6**2)
    return high * low * transition * step


def test_wk_formula_matches_the_table():
    """The formula above against ISO 2631-1 Table 3 at a few one-third-octave bands (exact
    centres 10^(n/10) Hz; 0.5 %, the table's three digits)."""
    bands = {0: 0.482, 3: 0.531, 6: 0.967, 9: 1.036}
    for n, tabulated in bands.items():
        assert wk(10 ** (n / 10)) == pytest.approx(tabulated, rel=5e-3), n


def started(model, parameters=None, starts=None, enabled=True, name="instance"):
    slave = Slave(model, instance_name=name)
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.setBoolean([slave.vr["comfort.enabled"]], [enabled])
    slave.set(**(parameters or {}))
    slave.set_named(starts or {})
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()
    return slave


def drive(slave, road, dt, k0, k1, names):
    """Steps k0..k1-1 of size dt along the piecewise-linear interpolant of road at the grid."""
    for k in range(k0, k1):
        h0, h1 = road(k * dt), road((k + 1) * dt)
        slave.set_named({"road.h": h0, "road.h_dot": (h1 - h0) / dt})
        slave.fmu.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
    slave.set_named({"road.h": road(k1 * dt)})
    return np.array(slave.get(*names))


# Example 26.1's car moved away from its defaults.
MASS, STIFFNESS, DAMPING = 400.0, 30000.0, 1500.0
CAR = {"sprung_mass": MASS, "spring_stiffness": STIFFNESS, "damping_coefficient": DAMPING}


def responses(f):
    """Eq. 26.7: z/h, and body acceleration over h, at f [Hz]."""
    s = 2j * np.pi * f
    z = (DAMPING * s + STIFFNESS) / (MASS * s**2 + DAMPING * s + STIFFNESS)
    return z, s**2 * z


@pytest.mark.parametrize("f", [1.0, 3.0, 7.0])
def test_sine_road_closed_forms(f):
    """h = A sin(2 pi f t), sampled every dt and linear in between (the FMU's road). The
    interpolant is the sum of sines at f + k/dt of amplitude A sinc^2(pi (f + k/dt) dt)
    (the triangle kernel's transform), all integer Hz here, so over whole seconds the mean
    square is exactly sum_k |W H|^2 A_k^2 / 2. The start from rest decays like exp(-1.78 t)
    (the slowest pole, W_k's 0.4 Hz high pass): gone to 1e-15 by T0 = 20 s, so the figures are
    compared over [20, 30] s, from the accumulated integrals (rms^2 T and vdv^4). Tolerance
    1e-7: round-off of 30 000 steps of the exact stepper (1e-12) and of the differences; the
    aliased terms are kept for the mean squares, and for the fourth power they are orthogonal
    to a^3 to first order (their second-order part, < 1e-9, is left out)."""
    amplitude, dt, t0, t1 = 0.02, 1e-3, 20, 30
    k = np.arange(-3000, 3001)
    fk = f + k / dt
    ak = amplitude * np.sinc(fk * dt) ** 2  # np.sinc(x) = sin(pi x)/(pi x)
    z, a = responses(fk)
    rel = (z - 1) * 2j * np.pi * fk  # dz/dt - dh/dt
    expected = {
        "comfort.body.a_w_rms": np.sum((wk(fk) * np.abs(a) * ak) ** 2) / 2,
        "comfort.body.a_rms": np.sum((np.abs(a) * ak) ** 2) / 2,
        "tire.force_rms": np.sum((MASS * np.abs(a) * ak) ** 2) / 2,  # m z'' = tire.force
    }
    main = k == 0
    aw_amplitude = (wk(fk) * np.abs(a) * ak)[main][0]
    rel_amplitude = (np.abs(rel) * ak)[main][0]
    road = lambda t: amplitude * np.sin(2 * np.pi * f * t)  # noqa: E731
    slave = started("QuarterCar1DOF", CAR)
    try:
        names = STATISTICS
        first = dict(zip(names, drive(slave, road, dt, 0, round(t0 / dt), names)))
        second = dict(zip(names, drive(slave, road, dt, round(t0 / dt), round(t1 / dt), names)))
    finally:
        slave.close()
    for name, mean_square in expected.items():
        got = (second[name] ** 2 * t1 - first[name] ** 2 * t0) / (t1 - t0)
        assert got == pytest.approx(mean_square, rel=1e-7), name
    # VDV^4 of a sine of amplitude B over T: 3/8 B^4 T (ISO 2631-1 6.3.2).
    fourth = (second["comfort.body.vdv"] ** 4 - first["comfort.body.vdv"] ** 4) / (t1 - t0)
    assert fourth == pytest.approx(3 / 8 * aw_amplitude**4, rel=1e-7)
    # Accumulated travel: |B sin| over whole periods averages 2B/pi; the aliased terms change
    # |.| by at most their relative amplitude (< 3e-5 here), whence the tolerance.
    travel = (second["suspension.travel_accumulated"] - first["suspension.travel_accumulated"])
    assert travel / (t1 - t0) == pytest.approx(2 / np.pi * rel_amplitude, rel=1e-4)
    # MTVV is at least the steady maximum of the exponential running mean square with tau = 1 s:
    # E = B^2/2 (1 + cos(2 w t + phi) / sqrt(1 + (2 w tau)^2)) (transients may raise it).
    steady = aw_amplitude**2 / 2 * (1 + 1 / np.sqrt(1 + (4 * np.pi * f) ** 2))
    assert second["comfort.body.mtvv"] ** 2 >= steady * (1 - 1e-7)
    # Largest jounce and rebound: at least the steady amplitude of h - z.
    deflection = (np.abs(1 - z) * ak)[main][0]
    assert second["suspension.travel_max_jounce"] >= deflection * (1 - 1e-6)
    assert second["suspension.travel_max_rebound"] >= deflection * (1 - 1e-6)


KINKS = np.arange(0.0, 1.02, 0.01)
KINK_HEIGHTS = 0.01 + np.cumsum(np.random.default_rng(7).normal(0.0, 0.004, KINKS.size))


def kinked(t):
    """A piecewise-linear road, kinks every 0.01 s, starting away from zero (the knots drawn
    once: the tests call this at every step)."""
    return float(np.interp(t, KINKS, KINK_HEIGHTS))


STARTS = {
    "QuarterCar1DOF": {"body.z": 0.03, "body.v": -0.4},
    "QuarterCar2DOF": {"body.z": 0.03, "body.v": -0.4, "wheel.z": -0.01, "wheel.v": 0.7},
}


@pytest.mark.parametrize("model", MODELS)
def test_statistics_step_size_independent(model):
    """The statistics at t = 1 s agree to 1e-9 relative for steps 1e-4, 1e-3 and 1e-2 s on a road
    linear between the 1e-2 s knots (so every step sees the exact road): exact over each
    step up to round-off (10 000 steps) and the located maxima (Newton to round-off)."""
    results = []
    for dt in [1e-4, 1e-3, 1e-2]:
        slave = started(model, starts=STARTS[model])
        try:
            results.append(drive(slave, kinked, dt, 0, round(1.0 / dt), COMFORT))
        finally:
            slave.close()
    results = np.array(results)
    assert np.all(results[0, 1:] > 0)
    for other in results[1:]:
        np.testing.assert_allclose(other, results[0], rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("model", MODELS)
def test_continued_run_equals_uninterrupted(model):
    """Get, serialize and restore the FMU state (in another instance) mid-run: the continued run
    equals the uninterrupted one bit for bit, statistics included."""
    dt, half = 1e-3, 300
    names = COMFORT + ["body.a", "body.z"]
    slave = started(model, starts=STARTS[model])
    try:
        drive(slave, kinked, dt, 0, half, names)
        blob = slave.fmu.serializeFMUstate(slave.fmu.getFMUstate())
        expected = drive(slave, kinked, dt, half, 2 * half, names)
    finally:
        slave.close()
    other = started(model, starts=STARTS[model], name="other")
    try:
        drive(other, kinked, dt, 0, 7, names)  # somewhere else first
        other.fmu.setFMUstate(other.fmu.deSerializeFMUstate(blob))
        again = drive(other, kinked, dt, half, 2 * half, names)
    finally:
        other.close()
    assert np.array_equal(again, expected)
    assert np.all(expected[1:9] > 0)


@pytest.mark.parametrize("model", MODELS)
def test_disabled_is_the_bare_step(model):
    """comfort.enabled false: the comfort outputs are 0, and the model outputs agree with the
    enabled run (two exact steppers: to round-off, 1e-10 relative)."""
    plain = ["body.z", "body.v", "body.a", "suspension.deflection", "tire.force"]
    runs = {}
    for enabled in [False, True]:
        slave = started(model, starts=STARTS[model], enabled=enabled)
        try:
            runs[enabled] = drive(slave, kinked, 1e-3, 0, 500, plain + COMFORT)
        finally:
            slave.close()
    assert np.all(runs[False][len(plain):] == 0)
    np.testing.assert_allclose(runs[True][: len(plain)], runs[False][: len(plain)],
                               rtol=1e-10, atol=1e-13)


@pytest.mark.parametrize("model", MODELS)
def test_validate_fmu_with_the_comfort_variables(model):
    """fmpy's validator accepts the model descriptions with the new parameter and outputs."""
    from fmpy.validation import validate_fmu

    from conftest import fmu_path

    assert validate_fmu(fmu_path(model)) == []
