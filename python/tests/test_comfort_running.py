"""The running r.m.s. outputs comfort.*.running_rms (ISO 2631-1 6.3.1, exponential form with
tau = 1 s: E(t) = (1/tau) int a_w^2(u) exp((u - t)/tau) du, the quantity whose maximum is
MTVV), through fmpy: the closed form on a sine road, and in every vehicle FMU at most MTVV at
every output point and MTVV to the sampling at fine output."""
import numpy as np
import pytest

from conftest import INTEGRATED, Slave, model_identifiers
from test_comfort import CAR, DAMPING, MASS, STIFFNESS, started, wk_response

TAU = 1.0


def running_mean_square(t, omegas, g):
    """E(t) of a_w = sum_k Im(g_k exp(i omega_k t)) since t = -inf: a_w^2 is
    1/2 sum_jk Re(g_j conj(g_k) e^{i(w_j - w_k)t}) - 1/2 sum_jk Re(g_j g_k e^{i(w_j + w_k)t}),
    and the exponential average turns each e^{i W t} into e^{i W t} / (1 + i W tau)."""
    t = np.asarray(t)[:, None, None]
    diff = omegas[:, None] - omegas[None, :]
    total = omegas[:, None] + omegas[None, :]
    e = 0.5 * np.real(g[:, None] * np.conj(g)[None, :] * np.exp(1j * diff * t) / (1 + 1j * diff * TAU))
    e -= 0.5 * np.real(g[:, None] * g[None, :] * np.exp(1j * total * t) / (1 + 1j * total * TAU))
    return e.sum(axis=(1, 2))


@pytest.mark.parametrize("f", [1.0, 3.0])
def test_running_rms_of_a_sine_road_is_the_closed_form(f):
    """QuarterCar1DOF (Example 26.1's car moved off its defaults) on h = A sin(2 pi f t),
    sampled every dt and linear in between: that road is sum_k A sinc^2((f + k/dt) dt)
    sin(2 pi (f + k/dt) t) (the triangle kernel's transform, test_comfort), so in steady state
    a_w = sum_k Im(g_k e^{i w_k t}) with g_k = A_k W_k(f_k) H_a(f_k), H_a = s^2 (c s + K)/
    (m s^2 + c s + K) (Eq. 26.7), and E is the double sum of running_mean_square; the terms
    |k| <= 3 are kept (the next alias carries < 1e-7 of a_w and its cross terms with the main
    one oscillate at ~4 kHz, averaged away by 1/(2 pi 4000 tau)). From rest the transient
    decays like exp(-1.78 t) (W_k's 0.4 Hz high pass) and the missing history before t = 0
    like exp(-t/tau): 2e-9 by t = 20 s, so running_rms at every 1 ms point of [20, 30] s equals
    sqrt(E) to 1e-6 of the mean a_w r.m.s. Over the whole run the sampled maximum is at most
    MTVV and equals it to the sampling: E is C^1 with bounded E'', so
    MTVV^2 - max E_i <= max|E''| (dt/2)^2 / 2, max|E''| estimated by the largest second
    difference, doubled."""
    amplitude, dt, t0, t1 = 0.02, 1e-3, 20.0, 30.0
    k = np.arange(-3, 4)
    fk = f + k / dt
    s = 2j * np.pi * fk
    g = amplitude * np.sinc(fk * dt) ** 2 * wk_response(fk) * s**2 * (DAMPING * s + STIFFNESS) / (
        MASS * s**2 + DAMPING * s + STIFFNESS)
    omegas = 2 * np.pi * fk
    road = lambda t: amplitude * np.sin(2 * np.pi * f * t)  # noqa: E731
    names = ["comfort.body.running_rms", "comfort.body.mtvv"]
    slave = started("QuarterCar1DOF", CAR)
    running, mtvv = [], None
    try:
        for i in range(round(t1 / dt)):
            h0, h1 = road(i * dt), road((i + 1) * dt)
            slave.set_named({"road.h": h0, "road.h_dot": (h1 - h0) / dt})
            slave.fmu.doStep(currentCommunicationPoint=i * dt, communicationStepSize=dt)
            value, mtvv = slave.get(*names)
            running.append(value)
    finally:
        slave.close()
    running = np.array(running)
    times = dt * np.arange(1, running.size + 1)
    late = times >= t0 - 1e-9
    expected = np.sqrt(running_mean_square(times[late], omegas, g))
    scale = np.abs(g[k == 0][0]) / np.sqrt(2)
    assert np.max(np.abs(running[late] - expected)) < 1e-6 * scale
    e = running**2
    assert running.max() <= mtvv * (1 + 1e-12)
    curvature = 2 * np.max(np.abs(np.diff(e, 2))) / dt**2
    assert mtvv**2 - e.max() <= curvature * (dt / 2) ** 2 / 2 + 1e-12 * mtvv**2


def running_channels(slave):
    return [n[: -len(".running_rms")] for n in slave.vr if n.endswith(".running_rms")]


def built_in_road(model, dt, steps, enabled=True):
    """The model on its built-in class C road (road.source = 1, 20 m/s, seed 5) with the
    passenger of the roll models off the symmetry plane; (running_rms at every point, the
    MTVVs at the end) per channel."""
    slave = Slave(model, instance_name=f"{model}-{dt}")
    try:
        slave.fmu.setupExperiment(startTime=0.0)
        slave.fmu.setBoolean([slave.vr["comfort.enabled"]], [enabled])
        slave.fmu.setInteger([slave.vr["road.source"], slave.vr["road.random.seed"]], [1, 5])
        if model.startswith("Roll"):
            slave.set(**{"passenger.offset": 0.4})
        slave.fmu.enterInitializationMode()
        slave.fmu.exitInitializationMode()
        channels = running_channels(slave)
        running = [f"{c}.running_rms" for c in channels]
        samples = []
        for i in range(steps):
            slave.fmu.doStep(currentCommunicationPoint=i * dt, communicationStepSize=dt)
            samples.append(slave.get(*running))
        mtvv = np.array(slave.get(*[f"{c}.mtvv" for c in channels]))
    finally:
        slave.close()
    return channels, np.array(samples), mtvv


@pytest.mark.parametrize("model", model_identifiers())
def test_running_rms_is_at_most_mtvv_and_reaches_it(model):
    """Every weighted channel of every vehicle (W_k body and seat, W_e pitch and roll, W_d and
    W_k passenger) over 4 s of its built-in ISO road at 1 ms output: the sampled running r.m.s.
    is positive, at most MTVV (1e-12 for round-off on the exact path; on the integrated path
    the tracker of the maximum may trail the integrated E at a peak by what its catch-up term
    has not yet closed (src/comfort/ode.rs): 1e-5 relative, the bound of the tracked maxima in
    the step-size tests; seen 2e-6 for Roll1DOF's roll), and its maximum is MTVV to the
    sampling, bounded as in the sine test. Disabled, every running_rms is 0."""
    dt, steps = 1e-3, 4000
    channels, samples, mtvv = built_in_road(model, dt, steps)
    assert channels, model
    assert np.all(samples[-1] > 0), dict(zip(channels, samples[-1]))
    tolerance = 1e-5 if model in INTEGRATED else 1e-12
    e = samples**2
    curvature = 2 * np.max(np.abs(np.diff(e, 2, axis=0)), axis=0) / dt**2
    for c, top, rms, e_c, bound in zip(channels, mtvv, samples.max(axis=0), e.T, curvature):
        assert rms <= top * (1 + tolerance), (c, rms, top)
        assert top**2 - e_c.max() <= bound * (dt / 2) ** 2 / 2 + 2 * tolerance * top**2, (c, rms, top)
    _, off, _ = built_in_road(model, dt, 10, enabled=False)
    assert np.all(off == 0.0)
