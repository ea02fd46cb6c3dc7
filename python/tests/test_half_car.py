"""HalfCarPitch2DOF (Eq. 26.66 with Eqs. 26.114-26.118) and HalfCarPitch4DOF (Eq. 26.112) through
fmpy, against solutions built here independently of the Rust code: the equations of motion are
assembled again from the chapter and integrated with scipy's solve_ivp or solved in the frequency
domain. Sign convention (Eq. 26.67): Z_A = Z_s - a theta, Z_B = Z_s + b theta; the master
supplies the rear road input delayed by tau = l/V (errata, Eq. 26.96)."""
import math

import numpy as np
import pytest
from fmpy.validation import validate_fmu
from scipy.integrate import solve_ivp

from conftest import Slave, directional_derivatives, fmu_path

V = 100 / 3.6  # Examples 26.8-26.10: 100 km/h
A, B = 1.064, 1.596  # Example 26.7
L = A + B
TAU = L / V  # Eq. 26.90
M_S, J_Y, K1, K2 = 1080.0, 1480.0, 45e3, 38e3
C1, C2 = 3818.4, 2865.0  # Eq. 26.89 (the FMU defaults)
INPUTS = ["road.front.h", "road.front.h_dot", "road.rear.h", "road.rear.h_dot"]
HEIGHTS = ["road.front.h", "road.rear.h"]

EXAMPLE_26_8 = dict(sprung_mass=M_S, pitch_inertia=J_Y, a=A, b=B, k1=K1, k2=K2, c1=C1, c2=C2)
EXAMPLE_26_10 = dict(EXAMPLE_26_8, m1=65.0, m2=65.0, p1=125e3, p2=125e3, cp1=0.0, cp2=0.0)


def fmu_parameters(p):
    """Our parameter dictionary in the FMU's variable names."""
    names = {
        "sprung_mass": "sprung_mass", "pitch_inertia": "pitch_inertia",
        "a": "front.axle_distance", "b": "rear.axle_distance",
        "k1": "front.spring_stiffness", "k2": "rear.spring_stiffness",
        "c1": "front.damping_coefficient", "c2": "rear.damping_coefficient",
        "m1": "front.unsprung_mass", "m2": "rear.unsprung_mass",
        "p1": "front.tire_stiffness", "p2": "rear.tire_stiffness",
        "cp1": "front.tire_damping", "cp2": "rear.tire_damping",
        "seat": "seat.position",
        "chi1": "interconnection.front_stiffness", "chi2": "interconnection.rear_stiffness",
        "l1": "interconnection.front_arm", "l2": "interconnection.rear_arm",
        "hinge": "interconnection.hinge_position",
    }
    return {names[k]: v for k, v in p.items()}


def beam(a, b, x1, x2):
    """The 2x2 pattern of Eq. 26.66 for front/rear support values x1, x2."""
    return np.array([[x1 + x2, -a * x1 + b * x2], [-a * x1 + b * x2, a * a * x1 + b * b * x2]])


def matrices_2dof(p):
    """Eq. 26.66; with chi_1, chi_2: Eq. 26.118, the chi springs acting on the wheels, which
    follow the road (rigid tires), so that chi pulls the hinge (Z_s + c theta) towards the road
    height interpolated at the hinge, (l_2 h_A + l_1 h_B)/(l_1 + l_2)."""
    a, b = p["a"], p["b"]
    M = np.diag([p["sprung_mass"], p["pitch_inertia"]])
    C = beam(a, b, p["c1"], p["c2"])
    K = beam(a, b, p["k1"], p["k2"])
    Fh = np.array([[p["k1"], p["k2"]], [-a * p["k1"], b * p["k2"]]])
    Fhd = np.array([[p["c1"], p["c2"]], [-a * p["c1"], b * p["c2"]]])
    chi1, chi2 = p.get("chi1", 0.0), p.get("chi2", 0.0)
    if chi1 > 0 and chi2 > 0:
        l1, l2, c = p["l1"], p["l2"], p["hinge"]
        chi = chi1 * chi2 * (l1 + l2) ** 2 / (l1 * l1 * chi1 + l2 * l2 * chi2)
        u = np.array([1.0, c])  # the hinge moves by z + c theta (Eq. 26.114)
        K = K + chi * np.outer(u, u)
        Fh = Fh + chi * np.outer(u, [l2 / (l1 + l2), l1 / (l1 + l2)])
    return M, C, K, Fh, Fhd


def matrices_4dof(p):
    """Eq. 26.112, q = [Z_s, theta, Z_1, Z_2]; errata: m_i per axle, 2 P_i and 2 c_pi."""
    a, b = p["a"], p["b"]

    def assemble(s1, s2, t1, t2):
        X = np.zeros((4, 4))
        X[:2, :2] = beam(a, b, s1, s2)
        X[0, 2], X[0, 3], X[1, 2], X[1, 3] = -s1, -s2, a * s1, -b * s2
        X[2:, :2] = X[:2, 2:].T
        X[2, 2], X[3, 3] = s1 + t1, s2 + t2
        return X

    P1, P2, CP1, CP2 = 2 * p["p1"], 2 * p["p2"], 2 * p["cp1"], 2 * p["cp2"]
    M = np.diag([p["sprung_mass"], p["pitch_inertia"], p["m1"], p["m2"]])
    C = assemble(p["c1"], p["c2"], CP1, CP2)
    K = assemble(p["k1"], p["k2"], P1, P2)
    Fh = np.zeros((4, 2))
    Fhd = np.zeros((4, 2))
    Fh[2, 0], Fh[3, 1], Fhd[2, 0], Fhd[3, 1] = P1, P2, CP1, CP2
    return M, C, K, Fh, Fhd


def accelerations(mats, q, qd, h, r):
    M, C, K, Fh, Fhd = mats
    return np.linalg.solve(M, Fh @ h + Fhd @ r - C @ qd - K @ q)


def reference(mats, t, h, slopes):
    """(q, q', q'') at the grid t for the road that is linear on each [t_k, t_k+1] with slopes,
    integrated with DOP853 at rtol 1e-12 piecewise between the slope changes."""
    n = mats[0].shape[0]
    changes = [0] + [k for k in range(1, len(t) - 1) if np.any(slopes[k] != slopes[k - 1])] + [len(t) - 1]
    y = np.zeros(2 * n)
    q, qd = np.zeros((len(t), n)), np.zeros((len(t), n))
    for i0, i1 in zip(changes[:-1], changes[1:]):
        t0, h0, r = t[i0], h[i0], slopes[i0]

        def rhs(s, x):
            return np.concatenate([x[n:], accelerations(mats, x[:n], x[n:], h0 + r * (s - t0), r)])

        sol = solve_ivp(rhs, (t0, t[i1]), y, method="DOP853", rtol=1e-12, atol=1e-15,
                        t_eval=t[i0:i1 + 1])
        assert sol.success
        q[i0:i1 + 1], qd[i0:i1 + 1] = sol.y[:n].T, sol.y[n:].T
        y = sol.y[:, -1]
    qdd = np.array([accelerations(mats, q[k], qd[k], h[k], slopes[k]) for k in range(len(t))])
    return q, qd, qdd


def run(slave, dt, h, slopes, outputs, derivatives=False):
    """Master loop: at each grid point set the heights and, as the slope over the next step,
    either the rate inputs or (derivatives=True) fmi2SetRealInputDerivatives, with the rate
    inputs then left at 0; record the outputs, then step."""
    fmu, vr = slave.fmu, slave.vr
    ins = [vr[n] for n in INPUTS]
    hv = [vr[n] for n in HEIGHTS]
    outs = [vr[n] for n in outputs]
    rows = []
    for k in range(len(h)):
        if derivatives:
            fmu.setReal(ins, [h[k, 0], 0.0, h[k, 1], 0.0])
            fmu.setRealInputDerivatives(hv, [1, 1], list(slopes[k]))
        else:
            fmu.setReal(ins, [h[k, 0], slopes[k, 0], h[k, 1], slopes[k, 1]])
        rows.append(fmu.getReal(outs))
        if k < len(h) - 1:
            slave.step(dt)
    return np.array(rows)


def chords(t, h):
    """Slopes of the piecewise-linear interpolation of samples h over [t_k, t_k+1]."""
    s = np.diff(h, axis=0) / np.diff(t)[:, None]
    return np.vstack([s, s[-1:] * 0.0])


def bump(x, h0=0.1, length=0.3):
    """Example 26.2, Eq. 26.19: h0 sin(pi x / length) on 0 <= x <= length."""
    inside = (x >= 0) & (x <= length)
    return np.where(inside, h0 * np.sin(np.pi * np.clip(x, 0, length) / length), 0.0)


def body_point(q, x):
    return q[:, 0] - x * q[:, 1]  # Eq. 26.67, x ahead of the centre of mass


# ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("ident", ["HalfCarPitch2DOF", "HalfCarPitch4DOF"])
def test_validate_fmu_reports_no_problem(ident):
    assert validate_fmu(fmu_path(ident)) == []


def test_example_26_7_and_26_8_calculated_parameters():
    """Printed values of Examples 26.7 and 26.8 (errata: 1.36 Hz mainly bounce); tolerance half
    a unit of the last printed digit."""
    s = Slave("HalfCarPitch2DOF").initialize()
    try:
        def near(name, value, tol):
            assert abs(s.get(name)[0] - value) < tol, (name, s.get(name))

        near("radius_of_gyration", 1.17, 5e-3)
        near("dynamic_index", 0.807, 5e-4)
        near("front.mass_share", 648, 0.5)
        near("rear.mass_share", 432, 0.5)
        near("front.quarter_car_frequency", 1.33, 5e-3)
        near("rear.quarter_car_frequency", 1.49, 5e-3)
        near("bounce_frequency", 1.36, 5e-3)
        near("pitch_frequency", 1.62, 5e-3)
        near("pitch_center_distance", (A * K1 - B * K2) / (K1 + K2), 1e-12)  # Eq. 26.83
        # mode shapes {1, -0.32} (bounce) and {0.44, 1} (pitch): node x = Z_s / theta
        near("bounce_node_position", 1 / -0.322, 0.05)
        near("pitch_node_position", 0.44, 5e-3)
        flags = ["olley.front_below_rear", "olley.bounce_below_1_2_pitch",
                 "olley.bounce_below_1_3_hz", "olley.pitch_below_1_3_hz"]
        values = s.fmu.getBoolean([s.vr[n] for n in flags])
        assert [bool(v) for v in values] == [True, True, False, False]  # Example 26.8
    finally:
        s.close()
    s = Slave("HalfCarPitch4DOF").initialize()
    try:
        f = s.get(*[f"natural_frequency_{i}" for i in range(1, 5)])
        assert np.allclose(f, [1.25, 1.51, 10.61, 10.74], atol=5e-3), f  # Example 26.10
    finally:
        s.close()


INTERCONNECTED = dict(EXAMPLE_26_8, chi1=20e3, chi2=35e3, l1=0.9, l2=0.6, hinge=0.25)


@pytest.mark.parametrize("ident,params", [
    ("HalfCarPitch2DOF", dict(EXAMPLE_26_8, seat=0.8)),
    ("HalfCarPitch2DOF", dict(INTERCONNECTED, seat=-0.5)),
    ("HalfCarPitch4DOF", dict(EXAMPLE_26_10, cp1=150.0, cp2=100.0, seat=0.8)),
], ids=["2dof", "2dof-interconnected", "4dof"])
def test_bump_front_then_rear(ident, params):
    """Example 26.2's bump (h0 = 0.1 m, 0.3 m long) under the front axle at t0 and under the rear
    axle l/V later, at 100 km/h (Example 26.8). The road is the piecewise-linear interpolation of
    the bump on the communication grid (dt = 0.5 ms, slopes through road.*.h_dot); the reference
    integrates the same road with DOP853 at rtol 1e-12, so both should agree to the integrator
    tolerance (observed ~1e-11): we allow 1e-9 of each output's peak."""
    dt, t0 = 5e-4, 0.02
    t = np.arange(0, 1.5 + dt / 2, dt)
    h = np.column_stack([bump(V * (t - t0)), bump(V * (t - t0 - TAU))])
    slopes = chords(t, h)
    four = ident.endswith("4DOF")
    mats = (matrices_4dof if four else matrices_2dof)(params)
    q, qd, qdd = reference(mats, t, h, slopes)
    x = params["seat"]
    expected = {
        "body.z": q[:, 0], "body.pitch": q[:, 1], "body.v": qd[:, 0], "body.pitch_rate": qd[:, 1],
        "body.a": qdd[:, 0], "body.pitch_acceleration": qdd[:, 1],
        "body.front.z": body_point(q, A), "body.rear.z": body_point(q, -B),
        "body.front.a": body_point(qdd, A), "body.rear.a": body_point(qdd, -B),
        "seat.a": body_point(qdd, x),
    }
    if four:
        P1, CP1 = 2 * params["p1"], 2 * params["cp1"]
        expected.update({
            "wheel.front.z": q[:, 2], "wheel.rear.v": qd[:, 3], "wheel.front.a": qdd[:, 2],
            "tire.front.force": P1 * (h[:, 0] - q[:, 2]) + CP1 * (slopes[:, 0] - qd[:, 2]),
            "suspension.rear.force": params["k2"] * (q[:, 3] - body_point(q, -B))
            + params["c2"] * (qd[:, 3] - body_point(qd, -B)),
        })
    else:
        # rigid tires: the tire loads balance the body's inertia (Newton), whatever the links
        expected.update({
            "suspension.front.deflection": h[:, 0] - body_point(q, A),
            "suspension.rear.force": params["k2"] * (h[:, 1] - body_point(q, -B))
            + params["c2"] * (slopes[:, 1] - body_point(qd, -B)),
        })
    names = list(expected)
    s = Slave(ident).initialize(parameters=fmu_parameters(params))
    try:
        got = run(s, dt, h, slopes, names + ([] if four else ["tire.front.force", "tire.rear.force"]))
    finally:
        s.close()
    for i, n in enumerate(names):
        peak = np.max(np.abs(expected[n]))
        err = np.max(np.abs(got[:, i] - expected[n]))
        assert peak > 0 and err < 1e-9 * peak, (n, err, peak)
    if not four:
        total = got[:, len(names)] + got[:, len(names) + 1]
        heave = params["sprung_mass"] * qdd[:, 0]
        assert np.max(np.abs(total - heave)) < 1e-9 * np.max(np.abs(heave))
    # Eq. 26.93: the front bump alone lifts the nose (theta' < 0 while Z_s' > 0)
    k = np.searchsorted(t, t0 + 0.3 / V + 2 * dt)
    assert expected["body.v"][k] > 0 and expected["body.pitch_rate"][k] < 0


def amplitude(t, y, f):
    """Least-squares amplitude of the f [Hz] harmonic in y (with an offset)."""
    w = 2 * np.pi * f
    X = np.column_stack([np.sin(w * t), np.cos(w * t), np.ones_like(t)])
    c, *_ = np.linalg.lstsq(X, y, rcond=None)
    return math.hypot(c[0], c[1])


def harmonic_response(ident, params, f, h0=0.01, dt=5e-4, duration=5.0, window=1.5):
    """Steady-state amplitudes of Z_s and theta for h_A = h0 sin(w t), h_B = h_A(t - tau)
    (zero before tau), the road interpolated linearly between the grid points."""
    t = np.arange(0, duration + dt / 2, dt)
    w = 2 * np.pi * f
    h = np.column_stack([h0 * np.sin(w * t), np.where(t >= TAU, h0 * np.sin(w * (t - TAU)), 0.0)])
    s = Slave(ident).initialize(parameters=fmu_parameters(params))
    try:
        y = run(s, dt, h, chords(t, h), ["body.z", "body.pitch"], derivatives=True)
    finally:
        s.close()
    tail = t >= duration - window
    return amplitude(t[tail], y[tail, 0], f), amplitude(t[tail], y[tail, 1], f)


# Example 26.9's first-approximation data: a = b = l/2, mean K and c, J_y = m a b.
UNCOUPLED = dict(sprung_mass=M_S, pitch_inertia=M_S * (L / 2) ** 2, a=L / 2, b=L / 2,
                 k1=(K1 + K2) / 2, k2=(K1 + K2) / 2, c1=(C1 + C2) / 2, c2=(C1 + C2) / 2)


@pytest.mark.parametrize("f", [1.0, 2.5, V / (2 * L), V / L, 3 * V / (2 * L)],
                         ids=["1Hz", "2.5Hz", "l=lambda/2", "l=lambda", "l=3lambda/2"])
def test_wheelbase_filtering_uncoupled(f):
    """Example 26.9, uncoupled data: the steady-state amplitudes follow Eqs. 26.108 and 26.110
    (with the delayed rear input of the errata; the amplitude does not depend on the sign of
    tau). Eq. 26.110 as printed has 4 a^2 c^2 w^2 in the denominator; the pitch equation
    (Eq. 26.105: damping 2 a^2 c) and dimensions require 4 a^4 c^2 w^2, used here (not in
    docs/chapter-notes.md; Eq. 26.111 likewise lacks a factor 1/a). Bounce vanishes where l is an odd multiple of lambda/2 (5.22, 15.66 Hz) and pitch where
    l is a multiple of lambda (10.44 Hz). Tolerance: 2e-3 relative (linear interpolation of the
    sine at dt = 0.5 ms changes the amplitude by < (w dt)^2/8 = 3e-4 at 15.7 Hz) plus 1e-5 h0
    for what is left of the start transient after 3.5 s (decay rate c/m = 3.1 1/s)."""
    h0 = 0.01
    p = UNCOUPLED
    m, J, a, K, c = p["sprung_mass"], p["pitch_inertia"], p["a"], p["k1"], p["c1"]
    w = 2 * np.pi * f
    wt = w * TAU
    bounce = math.sqrt(4 * (K**2 + c**2 * w**2) / ((2 * K - m * w**2) ** 2 + 4 * c**2 * w**2)) \
        * math.sqrt(max(0.0, (1 + math.cos(wt)) / 2))  # Eq. 26.108
    pitch = math.sqrt(4 * a**2 * (K**2 + c**2 * w**2)
                      / ((2 * a**2 * K - J * w**2) ** 2 + 4 * a**4 * c**2 * w**2)) \
        * math.sqrt(max(0.0, (1 - math.cos(wt)) / 2))  # Eq. 26.110, corrected a^4
    z, theta = harmonic_response("HalfCarPitch2DOF", p, f, h0)
    assert abs(z - bounce * h0) < 2e-3 * bounce * h0 + 1e-5 * h0, (z, bounce * h0)
    assert abs(theta - pitch * h0) < 2e-3 * pitch * h0 + 1e-5 * h0 / a, (theta, pitch * h0)
    if abs(math.cos(wt) + 1) < 1e-9:
        assert z < 1e-5 * h0  # no bounce: axles in counter-phase
    if abs(math.cos(wt) - 1) < 1e-9:
        assert theta < 1e-5 * h0  # no pitch: axles in phase


def complex_response(mats, f):
    """(Z_s, theta) complex amplitudes per unit h0 for h_A = e^{iwt}, h_B = e^{iw(t - tau)}."""
    M, C, K, Fh, Fhd = mats
    w = 2 * np.pi * f
    u = np.array([1.0, np.exp(-1j * w * TAU)])
    return np.linalg.solve(K - w**2 * M + 1j * w * C, (Fh + 1j * w * Fhd) @ u)[:2]


@pytest.mark.parametrize("ident,params", [("HalfCarPitch2DOF", EXAMPLE_26_8),
                                          ("HalfCarPitch4DOF", EXAMPLE_26_10)], ids=["2dof", "4dof"])
@pytest.mark.parametrize("f", [1.4, V / (2 * L), V / L], ids=["1.4Hz", "5.22Hz", "10.44Hz"])
def test_wheelbase_filtering_actual_parameters(ident, params, f):
    """Example 26.9 (actual data, Fig. 26.32c, d) and Example 26.10 (Fig. 26.34): the steady state
    equals the frequency response of Eq. 26.101 / 26.112 solved here in complex form; tolerance
    as in the uncoupled test. With coupling the bounce no longer vanishes at 5.22 Hz."""
    h0 = 0.01
    mats = (matrices_4dof if ident.endswith("4DOF") else matrices_2dof)(params)
    zc, tc = np.abs(complex_response(mats, f)) * h0
    z, theta = harmonic_response(ident, params, f, h0)
    assert abs(z - zc) < 2e-3 * zc + 1e-5 * h0, (z, zc)
    assert abs(theta - tc) < 2e-3 * tc + 1e-5 * h0, (theta, tc)
    assert z > 1e-3 * h0  # Example 26.9: "the bounce response never vanishes"


@pytest.mark.parametrize("ident,params", [("HalfCarPitch2DOF", INTERCONNECTED),
                                          ("HalfCarPitch4DOF", dict(EXAMPLE_26_10, cp1=150.0))],
                         ids=["2dof", "4dof"])
def test_step_size_independence_with_input_derivatives(ident, params):
    """A random road linear between kinks on the 10 ms grid: stepping it with dt = 1e-2 or with
    dt = 1e-4 (100 sub-steps, the same slopes set through fmi2SetRealInputDerivatives and the rate
    inputs left at 0) gives the same states at the 10 ms points to round-off (1e-9 of the peak:
    100x more steps of the exact transition, each with relative round-off ~1e-15)."""
    rng = np.random.default_rng(7)
    coarse = 1e-2
    tc = np.arange(0, 2.0 + coarse / 2, coarse)
    hc = np.cumsum(rng.normal(0, 2e-3, (len(tc), 2)), axis=0)
    n_fine = 100
    tf = np.arange(0, len(tc) - 1 + 0.5 / n_fine, 1 / n_fine)[: (len(tc) - 1) * n_fine + 1] * coarse
    hf = np.column_stack([np.interp(tf, tc, hc[:, j]) for j in range(2)])
    sc = chords(tc, hc)
    sf = np.repeat(sc[:-1], n_fine, axis=0)
    sf = np.vstack([sf, sc[-1:]])
    names = ["body.z", "body.pitch", "body.v", "body.pitch_rate"]
    if ident.endswith("4DOF"):
        names += ["wheel.front.z", "wheel.rear.v"]
    results = []
    for dt, t, h, slopes in [(coarse, tc, hc, sc), (coarse / n_fine, tf, hf, sf)]:
        s = Slave(ident).initialize(parameters=fmu_parameters(params))
        try:
            results.append(run(s, dt, h, slopes, names, derivatives=True))
        finally:
            s.close()
    a, b = results[0], results[1][::n_fine]
    for i, n in enumerate(names):
        peak = np.max(np.abs(a[:, i]))
        assert peak > 0 and np.max(np.abs(a[:, i] - b[:, i])) < 1e-9 * peak, n


@pytest.mark.parametrize("ident", ["HalfCarPitch2DOF", "HalfCarPitch4DOF"])
def test_fmu_state_round_trip(ident, tmp_path):
    """getFMUstate/setFMUstate and serialize/deserialize (into a second instance) reproduce the
    continuation bit for bit."""
    dt = 1e-3
    t = np.arange(0, 0.6 + dt / 2, dt)
    h = np.column_stack([bump(V * (t - 0.01)), bump(V * (t - 0.01 - TAU))])
    slopes = chords(t, h)
    names = ["body.z", "body.pitch", "body.a", "seat.a", "tire.front.force", "tire.rear.force"]
    half = len(t) // 3
    s = Slave(ident, "first", directory=str(tmp_path / "a")).initialize()
    other = Slave(ident, "second", directory=str(tmp_path / "b")).initialize()
    try:
        run(s, dt, h[: half + 1], slopes[: half + 1], names)
        state, t_state = s.fmu.getFMUstate(), s.time
        blob = s.fmu.serializeFMUstate(state)
        s.step(dt)
        first = run(s, dt, h[half + 1:], slopes[half + 1:], names)
        s.fmu.setFMUstate(state)
        s.time = t_state
        s.step(dt)
        again = run(s, dt, h[half + 1:], slopes[half + 1:], names)
        assert np.array_equal(first, again)
        restored = other.fmu.deSerializeFMUstate(blob)
        other.fmu.setFMUstate(restored)
        other.time = t_state
        other.step(dt)
        moved = run(other, dt, h[half + 1:], slopes[half + 1:], names)
        assert np.array_equal(first, moved)
        s.fmu.freeFMUstate(state)
        other.fmu.freeFMUstate(restored)
    finally:
        s.close()
        other.close()


# HalfCarPitch4DOF's ModelStructure also declares the feedthrough of its nonlinear variant
# (issue 11): a sticking axle is held by the force its tire needs, so accelerations and
# suspension forces then depend on the road rates of both axles. These pairs are 0 in the linear
# variant tested here; test_nonlinear_half_car.py checks them on the sticking car.
_ACCELERATIONS = ["body.a", "body.pitch_acceleration", "body.front.a", "body.rear.a", "seat.a"]
STICK_FEEDTHROUGH = {
    *{(o, i) for o in _ACCELERATIONS for i in ("road.front.h_dot", "road.rear.h_dot")},
    ("wheel.front.a", "road.rear.h"), ("wheel.front.a", "road.rear.h_dot"),
    ("wheel.rear.a", "road.front.h"), ("wheel.rear.a", "road.front.h_dot"),
    ("suspension.front.force", "road.front.h_dot"), ("suspension.front.force", "road.rear.h"),
    ("suspension.front.force", "road.rear.h_dot"), ("suspension.rear.force", "road.rear.h_dot"),
    ("suspension.rear.force", "road.front.h"), ("suspension.rear.force", "road.front.h_dot"),
    *{(f"suspension.{a}.friction_force", i) for a in ("front", "rear") for i in INPUTS},
}


@pytest.mark.parametrize("ident,params", [
    ("HalfCarPitch2DOF", dict(INTERCONNECTED, seat=0.7)),
    ("HalfCarPitch4DOF", dict(EXAMPLE_26_10, cp1=150.0, cp2=100.0, seat=0.7)),
], ids=["2dof", "4dof"])
def test_declared_dependencies_are_exact(ident, params):
    """ModelStructure: with every coupling switched on, the directional derivative of each output
    with respect to each input is non-zero exactly where the model description declares a
    dependency (besides the nonlinear variant's STICK_FEEDTHROUGH, declared and 0 here)."""
    s = Slave(ident).initialize(parameters=fmu_parameters(params))
    try:
        for out, name, d, declared in directional_derivatives(s, INPUTS):
            if ident == "HalfCarPitch4DOF" and (out, name) in STICK_FEEDTHROUGH:
                assert declared and d == 0.0, (out, name, d)
                continue
            assert (d != 0.0) == declared, (out, name, d)
    finally:
        s.close()


@pytest.mark.parametrize("ident,name,value", [("HalfCarPitch2DOF", "front.axle_distance", 0.0),
                                              ("HalfCarPitch2DOF", "interconnection.front_stiffness", -1.0),
                                              ("HalfCarPitch4DOF", "rear.tire_stiffness", 0.0)])
def test_unphysical_parameter_is_rejected(ident, name, value):
    """A value below the declared min is refused by fmi2SetReal; a zero length or tire stiffness
    (allowed by min = 0, but not physical) makes initialization fail."""
    s = Slave(ident)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        if value < float(s.var[name].min):
            with pytest.raises(Exception, match="fmi2SetReal"):
                s.set_named({name: value})
        else:
            s.set_named({name: value})
            s.fmu.enterInitializationMode()
            with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
                s.fmu.exitInitializationMode()
    finally:
        s.fmu.freeInstance()
