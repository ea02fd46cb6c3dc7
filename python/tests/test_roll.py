"""Roll FMUs (section 26.6) through fmpy: Example 26.11 ramp against an independent scipy
integration of Eq. 26.119, Eq. 26.122, communication-step independence, refusal of an unstable
configuration, FMU-state round trip; Roll3DOF (Eq. 26.128) against scipy."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from conftest import Slave

G = 9.81
ALPHA_T = math.radians(5.0)
V, L_RAMP, WHEELBASE = 30.0, 10.0, 2.66
T1, T2_START = L_RAMP / V, WHEELBASE / V  # errata Eq. 26.125: rear starts at l/V
T2_END = (L_RAMP + WHEELBASE) / V
KINKS = [0.0, T2_START, T1, T2_END]


def ramp(t, start):
    """alpha and alpha_dot (Eqs. 26.125-26.126 with the errata), right derivative at kinks."""
    if t < start:
        return 0.0, 0.0
    if t < start + T1:
        return ALPHA_T * (t - start) / T1, ALPHA_T / T1
    return ALPHA_T, 0.0


def grid(dt, stop):
    """Uniform points plus the kinks, so every step sees the exact (linear) input."""
    pts = set(np.round(np.arange(0.0, stop + dt / 2, dt), 12)) | set(KINKS)
    return sorted(p for p in pts if p <= stop)


def simulate(parameters=None, dt=1e-3, stop=2.0, tolerance=None, model="Roll1DOF"):
    s = Slave(model)
    s.fmu.setupExperiment(tolerance=tolerance, startTime=0.0, stopTime=stop)
    if parameters:
        s.set_named(parameters)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    times = grid(dt, stop)
    out = [s.get("body.roll")[0]]
    for a, b in zip(times[:-1], times[1:]):
        (a1, r1), (a2, r2) = ramp(a, 0.0), ramp(a, T2_START)
        s.set(**{"road.front.alpha": a1, "road.front.alpha_dot": r1,
                 "road.rear.alpha": a2, "road.rear.alpha_dot": r2})
        s.step(b - a)  # fmpy raises on fmi2Discard or fmi2Error
        out.append(s.get("body.roll")[0])
    calc = {n: s.get(n)[0] for n in ("front.roll_stiffness", "rear.roll_stiffness",
                                     "front.roll_damping", "rear.roll_damping",
                                     "roll_gain_on_slope", "stability_margin")}
    s.close()
    return np.array(times), np.array(out), calc


EX = dict(J=388.8, m=1080.0, h=0.5, K=(45e3, 38e3), c=(3820.0, 2865.0), d=0.5)


def reference(times, bar=0.0, linear=False):
    """Eq. 26.119 written here independently, solved piecewise between the kinks."""
    chi = (EX["K"][0] * EX["d"] ** 2 + bar, EX["K"][1] * EX["d"] ** 2)
    gam = (EX["c"][0] * EX["d"] ** 2, EX["c"][1] * EX["d"] ** 2)
    mgh = EX["m"] * G * EX["h"]

    def f(t, y):
        phi, v = y
        (a1, r1), (a2, r2) = ramp(t, 0.0), ramp(t, T2_START)
        over = mgh * (phi if linear else math.sin(phi))
        acc = (gam[0] * r1 + gam[1] * r2 + chi[0] * a1 + chi[1] * a2
               - (gam[0] + gam[1]) * v - (chi[0] + chi[1]) * phi + over) / EX["J"]
        return [v, acc]

    edges = sorted(set(KINKS + [times[-1]]))
    y, ts, ys = [0.0, 0.0], [], []
    for a, b in zip(edges[:-1], edges[1:]):
        sel = times[(times >= a) & (times <= b)]
        sol = solve_ivp(f, (a, b), y, rtol=1e-10, atol=1e-13, t_eval=sel, method="DOP853")
        ts.extend(sol.t), ys.extend(sol.y[0])
        y = sol.y[:, -1]
    _, idx = np.unique(ts, return_index=True)
    return np.array(ys)[idx]


def test_time_history_matches_scipy():
    t, phi, _ = simulate(tolerance=1e-10)
    ref = reference(t)
    # Both at 1e-10 relative tolerance; roll ~0.12 rad: agreement to 1e-8 rad (1e-7 relative).
    assert np.max(np.abs(phi - ref)) < 1e-8, np.max(np.abs(phi - ref))


def test_steady_state_is_eq_26_122():
    t, phi, calc = simulate(dt=1e-2, stop=10.0)
    chi = calc["front.roll_stiffness"] + calc["rear.roll_stiffness"]
    mgh = EX["m"] * G * EX["h"]
    linear = ALPHA_T * chi / (chi - mgh)  # Eq. 26.122
    assert calc["roll_gain_on_slope"] == pytest.approx(chi / (chi - mgh), rel=1e-12)
    exact = brentq(lambda p: chi * (p - ALPHA_T) - mgh * math.sin(p), 0.0, 0.5, xtol=1e-14)
    # zeta = 1671/(2 sqrt(J_x (chi - mgh))) = 0.34, w = 6.3 rad/s: after 9.6 s past the ramp the
    # transient is exp(-20.6) ~ 1e-9 of 0.12 rad; the FMU's global error is ~1e-9 rad
    assert phi[-1] == pytest.approx(exact, abs=1e-8)
    # the nonlinear steady state lies within 0.1 % of the linearised Eq. 26.122 (phi^2/6 scale)
    assert phi[-1] == pytest.approx(linear, rel=1e-3)
    assert phi[-1] < linear


def test_overshoot_grows_with_anti_roll_bar():
    def overshoot(bar):
        t, phi, calc = simulate({"front.anti_roll_bar_stiffness": bar}, stop=6.0)
        return phi.max() / phi[-1] - 1.0, phi[-1]
    (o0, s0), (o1, s1) = overshoot(0.0), overshoot(4000.0)
    assert o1 > o0 > 0.0, (o0, o1)
    assert s1 < s0  # the bar lowers the whole curve when weight counts (chapter)


def test_nonlinear_close_to_linearised():
    t, phi, _ = simulate(tolerance=1e-10)
    lin = reference(t, linear=True)
    diff = np.max(np.abs(phi - lin)) / np.max(np.abs(lin))
    # "the difference ... is negligible" (chapter): below 0.5 %, yet resolved (> 1e-5).
    assert 1e-5 < diff < 5e-3, diff


def test_independent_of_communication_step():
    t1, p1, _ = simulate(dt=1e-2)
    t2, p2, _ = simulate(dt=1e-3)
    common = np.isin(np.round(t2, 12), np.round(t1, 12))
    # default rtol 1e-8: global error a few 1e-9 rad on 0.12 rad; allow 1e-7 rad
    assert np.max(np.abs(p2[common] - p1)) < 1e-7


def test_negative_stability_margin_is_refused():
    s = Slave("Roll1DOF")
    s.fmu.setupExperiment(startTime=0.0)
    s.set(cg_height=5.0)  # m_s g h_G = 53 kNm/rad > chi = 20.75 kNm/rad
    s.fmu.enterInitializationMode()
    with pytest.raises(Exception):
        s.fmu.exitInitializationMode()
    s.fmu.freeInstance()


@pytest.mark.parametrize("model", ["Roll1DOF", "Roll3DOF"])
def test_fmu_state_round_trip(model):
    s = Slave(model).initialize()
    s.set(**{"road.front.alpha": 0.01, "road.front.alpha_dot": 0.3, "road.rear.alpha_dot": 0.1})
    for _ in range(20):
        s.step(1e-3)
    state = s.fmu.getFMUstate()
    t0 = s.time
    names = ("body.roll", "body.roll_rate", "body.roll_acceleration")
    first = []
    for _ in range(50):
        s.step(1e-3)
        first.append(s.get(*names))
    s.fmu.setFMUstate(state)
    s.time = t0
    # the inputs (moved along their lines by the layer) are part of the restored state
    second = []
    for _ in range(50):
        s.step(1e-3)
        second.append(s.get(*names))
    assert first == second  # bit for bit
    s.fmu.freeFMUstate(state)
    s.close()


def test_roll3dof_reduced_matches_eq_26_128():
    """Defaults (J_x1 = 0, Gamma_p = 0): scipy on Eq. 26.128 as printed."""
    t, phi, _ = simulate(tolerance=1e-10, model="Roll3DOF", stop=1.5)
    chi = (EX["K"][0] * 0.25, EX["K"][1] * 0.25)
    gam = (EX["c"][0] * 0.25, EX["c"][1] * 0.25)
    chp = 125e3 * 1.48 ** 2 / 2
    J, mgh = EX["J"], EX["m"] * G * EX["h"]

    def f(tt, y):
        v, p, p1, p2 = y
        a1, a2 = ramp(tt, 0.0)[0], ramp(tt, T2_START)[0]
        return [(mgh * p - chp * p1 - chp * p2 + chp * a1 + chp * a2) / J, v,
                v + (chi[0] * p - (chi[0] + chp) * p1 + chp * a1) / gam[0],
                v + (chi[1] * p - (chi[1] + chp) * p2 + chp * a2) / gam[1]]

    edges = sorted(set(KINKS + [t[-1]]))
    y, ref = [0.0] * 4, {}
    for a, b in zip(edges[:-1], edges[1:]):
        sel = t[(t >= a) & (t <= b)]
        sol = solve_ivp(f, (a, b), y, rtol=1e-10, atol=1e-13, t_eval=sel, method="DOP853")
        ref.update(zip(np.round(sol.t, 12), sol.y[1]))
        y = sol.y[:, -1]
    r = np.array([ref[k] for k in np.round(t, 12)])
    assert np.max(np.abs(phi - r)) < 1e-8, np.max(np.abs(phi - r))
