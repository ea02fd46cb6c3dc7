"""The roll models' comfort channels beyond W_d and W_e (issue 10, audit gaps): W_k on the
passenger's vertical acceleration (the roll models' "body vertical acceleration"), the
unweighted r.m.s. of both passenger accelerations, the largest jounce and rebound of each
suspension at its spring offset, and Roll3DOF's r.m.s. dynamic tire moment and per-tire load.
For Roll1DOF (nonlinear, integrated), Roll3DOF with massless axles (Eq. 26.128, integrated)
and Roll3DOF with unsprung inertia (Eq. 26.127, exact): independence of the communication
step, a continued run equal to the uninterrupted one bit for bit, reset, and the figures
against the sampled signals, an independent W_k filter (scipy) and exact relations."""
import numpy as np
import pytest
from scipy import signal

from conftest import Slave
from test_comfort import kinked, wk_response

PASSENGER = {"passenger.offset": 0.4, "passenger.height": 0.6}
TRACKS = {"front.track": 1.52, "rear.track": 1.44}
MASSIVE = {"front.unsprung_roll_inertia": 9.0, "rear.unsprung_roll_inertia": 7.0,
           "front.tire_damping": 150.0, "rear.tire_damping": 120.0}
CASES = {
    "Roll1DOF": ("Roll1DOF", PASSENGER),
    "Roll3DOF-reduced": ("Roll3DOF", {**PASSENGER, **TRACKS}),
    "Roll3DOF-linear": ("Roll3DOF", {**PASSENGER, **TRACKS, **MASSIVE}),
}
NEW = [
    "comfort.passenger.vertical.a_w", "comfort.passenger.vertical.a_w_rms",
    "comfort.passenger.vertical.running_rms", "comfort.passenger.vertical.mtvv",
    "comfort.passenger.vertical.vdv", "comfort.passenger.vertical.crest_factor",
    "comfort.passenger.vertical.a_rms", "comfort.passenger.lateral.a_rms",
    "comfort.passenger.lateral.running_rms", "comfort.roll.running_rms",
    "suspension.front.travel_max_jounce", "suspension.front.travel_max_rebound",
    "suspension.rear.travel_max_jounce", "suspension.rear.travel_max_rebound",
]
TIRES = ["tire.front.moment_rms", "tire.rear.moment_rms", "tire.front.force_rms",
         "tire.rear.force_rms"]
MAXIMA = ("mtvv", "crest_factor", "travel_max_jounce", "travel_max_rebound")


def names(model):
    return NEW + (TIRES if model == "Roll3DOF" else [])


def started(case, name="instance"):
    model, parameters = CASES[case]
    slave = Slave(model, instance_name=name)
    initialize(slave, parameters)
    return slave


def initialize(slave, parameters):
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.setBoolean([slave.vr["comfort.enabled"]], [True])
    slave.set_named(parameters)
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()


def slopes(t):
    """Piecewise-linear transverse slopes [rad], knots every 0.01 s (the rear 0.05 s later)."""
    return 2.0 * kinked(t), 2.0 * kinked(max(t - 0.05, 0.0))


def smooth(t):
    """Smooth transverse slopes [rad] (two sines each), for comparisons with sampled signals."""
    front = 0.03 * np.sin(2 * np.pi * 1.3 * t) + 0.01 * np.sin(2 * np.pi * 4.1 * t + 1.0)
    rear = 0.025 * np.sin(2 * np.pi * 1.1 * t + 0.5) + 0.012 * np.sin(2 * np.pi * 5.3 * t)
    return front, rear


def drive(slave, road, dt, k0, k1, outputs, record=()):
    """Steps k0..k1-1 along the lines between road(t_k) and road(t_k+1); `record` sampled after
    every step (before the next inputs: the left limit at the point)."""
    samples = []
    for k in range(k0, k1):
        a0, a1 = road(k * dt), road((k + 1) * dt)
        slave.set_named({"road.front.alpha": a0[0], "road.rear.alpha": a0[1],
                         "road.front.alpha_dot": (a1[0] - a0[0]) / dt,
                         "road.rear.alpha_dot": (a1[1] - a0[1]) / dt})
        slave.fmu.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
        if record:
            samples.append(slave.get(*record))
    return np.array(slave.get(*outputs)), np.array(samples)


@pytest.mark.parametrize("case", CASES)
def test_new_figures_do_not_depend_on_the_communication_step(case):
    """The same piecewise-linear road at 1 ms and 10 ms steps over 1 s: the figures agree to
    1e-9 relative on the exact path (round-off), to 1e-6 on the integrated one (the
    integrator's tolerance 1e-8, accumulated) and 1e-5 for the tracked MTVV and crest factor
    (seen 1.9e-6). The travel maxima on the integrated path: 1e-3 (seen 1.3e-7 to 1.3e-4):
    their tracker (src/comfort/ode.rs) lags the deflection by a first-order gap where it first
    rises above the maximum so far, closed in a few 10 ms catch-up times; a deflection that
    peaks sooner keeps part of the gap, which depends on the integrator's steps and so on the
    communication step (a known limit of the tracker, not of the model)."""
    model = CASES[case][0]
    out = names(model)
    results = []
    for dt in (1e-3, 1e-2):
        slave = started(case, name=f"dt{dt}")
        try:
            results.append(drive(slave, slopes, dt, 0, round(1.0 / dt), out)[0])
        finally:
            slave.close()
    fine, coarse = results
    for name, a, b in zip(out, fine, coarse):
        if name.endswith(".a_w"):
            continue  # the signal now; compared through its statistics
        exact = case == "Roll3DOF-linear"
        tolerance = 1e-9 if exact else (
            1e-3 if "travel_max" in name else 1e-5 if name.endswith(MAXIMA) else 1e-6)
        assert b == pytest.approx(a, rel=tolerance, abs=1e-14), (name, a, b)
        assert a > 0, name


@pytest.mark.parametrize("case", CASES)
def test_continued_run_and_reset_are_bit_for_bit(case):
    """Serialize the FMU state mid-run and restore it into another instance: the continued run
    equals the uninterrupted one bit for bit; after fmi2Reset and the same initialization the
    run equals a fresh one bit for bit."""
    model, parameters = CASES[case]
    out = names(model)
    dt, half = 1e-3, 300
    slave = started(case)
    try:
        first, _ = drive(slave, slopes, dt, 0, half, out)
        blob = slave.fmu.serializeFMUstate(slave.fmu.getFMUstate())
        expected, _ = drive(slave, slopes, dt, half, 2 * half, out)
        slave.fmu.reset()
        initialize(slave, parameters)
        after_reset, _ = drive(slave, slopes, dt, 0, half, out)
    finally:
        slave.close()
    other = started(case, name="other")
    try:
        drive(other, smooth, dt, 0, 17, out)
        other.fmu.setFMUstate(other.fmu.deSerializeFMUstate(blob))
        again, _ = drive(other, slopes, dt, half, 2 * half, out)
    finally:
        other.close()
    assert np.array_equal(again, expected)
    assert np.array_equal(after_reset, first)
    assert not np.array_equal(first, expected)


def wk_state_space():
    """W_k of test_comfort.wk_response as a scipy LTI system (independent of the crate)."""
    w = lambda hz: 2 * np.pi * hz  # noqa: E731
    q1 = 1 / np.sqrt(2)
    w1, w2, w3, w4, w5, w6 = w(0.4), w(100), w(12.5), w(12.5), w(2.37), w(3.35)
    num = np.polymul(np.polymul([1, 0, 0], [w2**2]),
                     np.polymul(np.array([1, w3]) * w4**2 / w3, [1, w5 / 0.91, w5**2]))
    den = np.polymul(np.polymul([1, w1 / q1, w1**2], [1, w2 / q1, w2**2]),
                     np.polymul([1, w4 / 0.63, w4**2], [1, w6 / 0.91, w6**2]))
    return signal.lti(num, den)


@pytest.mark.parametrize("case", CASES)
def test_figures_against_the_sampled_signals(case):
    """Over 6 s of smooth slopes at 1 ms: the unweighted r.m.s. against the trapezoid of the
    sampled passenger accelerations (2e-3: the road is the chord over 1 ms, the trapezoid's
    error O(dt^2 f^2)); W_k on the vertical acceleration against scipy's lsim of the sampled
    signal through W_k (first-order hold; 5e-3 after 1 s, when the start's transient has
    little weight; the crate's filter is checked to 1e-11 elsewhere, this checks the
    channel's wiring); the travel maxima against the sampled deflection d_i (phi - phi_i)
    (Roll1DOF: d_i (phi - alpha_i)), at least the sampled maximum (less 1e-4 on the integrated
    path, the tracker's gap of the step-size test) and within 1e-3 of it; Roll3DOF: the per-tire load r.m.s. is the moment r.m.s. over
    the track (1e-12), the moment r.m.s. against the trapezoid (2e-3), and the vertical and
    lateral r.m.s. are in the ratio y_p / h_p of the linear passenger (1e-10)."""
    model, parameters = CASES[case]
    dt, steps = 1e-3, 6000
    three = model == "Roll3DOF"
    record = ["passenger.lateral_acceleration", "passenger.vertical_acceleration",
              "body.roll"] + (["wheel.front.roll", "wheel.rear.roll", "tire.front.moment",
                               "tire.rear.moment"] if three else [])
    slave = started(case)
    try:
        offsets = slave.get("front.spring_offset", "rear.spring_offset")
        tracks = slave.get("front.track", "rear.track") if three else None
        figures, samples = drive(slave, smooth, dt, 0, steps, names(model), record)
    finally:
        slave.close()
    got = dict(zip(names(model), figures))
    t = dt * np.arange(1, steps + 1)
    sampled = dict(zip(record, samples.T))
    duration = steps * dt

    def rms(x):
        # the first interval from the start value 0 (both accelerations start at rest, 0)
        return np.sqrt(np.trapezoid(np.concatenate([[0.0], x]) ** 2, dx=dt) / duration)

    for side in ("lateral", "vertical"):
        x = sampled[f"passenger.{side}_acceleration"]
        assert got[f"comfort.passenger.{side}.a_rms"] == pytest.approx(rms(x), rel=2e-3), side
    # W_k of the vertical acceleration: the FMU's r.m.s. over [1, 6] s from the accumulators is
    # not available, so compare the whole-run r.m.s. with lsim from rest, the start included.
    _, a_w, _ = signal.lsim(wk_state_space(), np.concatenate([[0.0], sampled[
        "passenger.vertical_acceleration"]]), np.concatenate([[0.0], t]))
    reference = np.sqrt(np.trapezoid(a_w**2, dx=dt) / duration)
    assert got["comfort.passenger.vertical.a_w_rms"] == pytest.approx(reference, rel=5e-3)
    # the integrated path's tracker may trail the maximum (test above): seen 1.3e-6
    tolerance = 1e-9 if case == "Roll3DOF-linear" else 1e-4
    for i, axle in enumerate(("front", "rear")):
        if three:
            relative = sampled["body.roll"] - sampled[f"wheel.{axle}.roll"]
        else:
            relative = sampled["body.roll"] - np.array([smooth(x)[i] for x in t])
        deflection = offsets[i] * relative
        for name, peak in (("jounce", deflection.max()), ("rebound", -deflection.min())):
            value = got[f"suspension.{axle}.travel_max_{name}"]
            assert value >= peak * (1 - tolerance), (axle, name, value, peak)
            assert value == pytest.approx(peak, rel=1e-3), (axle, name)
        if three:
            moment = got[f"tire.{axle}.moment_rms"]
            assert got[f"tire.{axle}.force_rms"] == pytest.approx(moment / tracks[i], rel=1e-12)
            assert moment == pytest.approx(rms(sampled[f"tire.{axle}.moment"]), rel=2e-3)
    if three:
        ratio = got["comfort.passenger.vertical.a_rms"] / got["comfort.passenger.lateral.a_rms"]
        assert ratio == pytest.approx(0.4 / 0.6, rel=1e-10)


def test_wk_state_space_is_wk():
    """The scipy system of the test above is test_comfort.wk_response (1e-10)."""
    f = np.geomspace(0.1, 100, 50)
    _, h = signal.freqresp(wk_state_space(), 2 * np.pi * f)
    assert np.allclose(h, wk_response(f), rtol=1e-10, atol=0)
