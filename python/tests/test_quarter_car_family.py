"""QuarterCar3DOF (Eq. 26.35), QuarterCarAbsorber (Eq. 26.38) and QuarterCarTire (Eqs. 26.39-26.42)
through fmpy: harmonic steady state against an independent complex solve of the chapter's equation
(matrices written here from the chapter with numpy/scipy, not taken from the FMU), exactness of the
step for a ramp road (one 1 s step = 1000 steps of 1 ms), and the declared output dependencies."""
import math

import numpy as np
import pytest
import scipy.linalg

from conftest import Slave

# ---------------------------------------------------------------------------------------------
# Independent models: (M, C, K, F_h, F_hdot) with M q'' + C q' + K q = F_h h + F_hdot h',
# coordinate 0 the sprung mass in every case.


def eq_26_35(p):
    """Secondary suspension, q = [z_s, z_t, z_u]."""
    k, c = p["spring_stiffness"], p["damping_coefficient"]
    kt, ct = p["secondary_stiffness"], p["secondary_damping"]
    P, cp = p["tire_stiffness"], p["tire_damping"]
    M = np.diag([p["sprung_mass"], p["frame_mass"], p["unsprung_mass"]])
    C = np.array([[c, -c, 0], [-c, c + ct, -ct], [0, -ct, ct + cp]])
    K = np.array([[k, -k, 0], [-k, k + kt, -kt], [0, -kt, kt + P]])
    return M, C, K, np.array([0, 0, P]), np.array([0, 0, cp])


def eq_26_38(p):
    """Vibration absorber on the unsprung mass, q = [z_s, z_d, z_u]."""
    k, c = p["spring_stiffness"], p["damping_coefficient"]
    kd, cd = p["absorber_stiffness"], p["absorber_damping"]
    P, cp = p["tire_stiffness"], p["tire_damping"]
    M = np.diag([p["sprung_mass"], p["absorber_mass"], p["unsprung_mass"]])
    C = np.array([[c, 0, -c], [0, cd, -cd], [-c, -cd, c + cd + cp]])
    K = np.array([[k, 0, -k], [0, kd, -kd], [-k, -kd, k + kd + P]])
    return M, C, K, np.array([0, 0, P]), np.array([0, 0, cp])


def ring_tire(p, rings, modes):
    """Example 26.5's ring chain reduced by Eqs. 26.39-26.42, assembled on [z_s, z_u, eta]."""
    m0, k0, c0 = p["tire.ring_mass"], p["tire.ring_stiffness"], p["tire.ring_damping"]
    chain = np.diag([1.0] + [2.0] * (rings - 1)) - np.eye(rings, k=1) - np.eye(rings, k=-1)
    Mt, Kt, Ct = m0 * np.eye(rings), k0 * chain, c0 * chain
    psi = np.zeros((rings, 1 + modes))
    psi[0, 0] = 1.0
    if rings > 1:
        K22, K21 = Kt[1:, 1:], Kt[1:, :1]
        psi[1:, :1] = -np.linalg.solve(K22, K21)
        _, phi = scipy.linalg.eigh(K22, Mt[1:, 1:])
        psi[1:, 1:] = phi[:, :modes]
    red = [psi.T @ A @ psi for A in (Mt, Ct, Kt)]
    f = psi.T @ np.eye(rings)[-1]
    n = 2 + modes
    out = []
    for A, body, link, wheel in zip(red, (p["sprung_mass"], 0, 0),
                                    (0, p["damping_coefficient"], p["spring_stiffness"]),
                                    (p["unsprung_mass"], 0, 0)):
        B = np.zeros((n, n))
        B[1:, 1:] = A
        B[0, 0] += body + link
        B[1, 1] += link + wheel
        B[0, 1] -= link
        B[1, 0] -= link
        out.append(B)
    F = np.concatenate([[0.0], f])
    return out[0], out[1], out[2], k0 * F, c0 * F


def complex_amplitude(model, omega):
    """Z_s / h_0 for h = h_0 e^{i w t}: (K - w^2 M + i w C) Z = F_h + i w F_hdot."""
    M, C, K, Fh, Fd = model
    return np.linalg.solve(K - omega**2 * M + 1j * omega * C, Fh + 1j * omega * Fd)[0]


def slowest_decay(model):
    """Smallest |Re(lambda)| of the first-order form: how fast transients die."""
    M, C, K, _, _ = model
    n = len(M)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    return min(-np.linalg.eigvals(A).real)


# ---------------------------------------------------------------------------------------------
# The FMUs with their defaults (read from the model description, so the independent model sees
# exactly the parameters the FMU uses).

CASES = {
    "QuarterCar3DOF": lambda p: eq_26_35(p),
    "QuarterCarAbsorber": lambda p: eq_26_38(p),
    "QuarterCarTire": lambda p: ring_tire(p, int(p["tire.ring_count"]), int(p["tire.mode_count"])),
}


def parameters(slave, overrides):
    # Numeric parameters only (comfort.enabled is a Boolean).
    p = {v.name: float(v.start) for v in slave.md.modelVariables
         if v.causality == "parameter" and v.type in ("Real", "Integer")}
    p.update(overrides)
    return p


def start(model_id, overrides=None):
    """Instantiate and initialize with `overrides` (Integer parameters set as Integer)."""
    s = Slave(model_id)
    p = parameters(s, overrides or {})
    s.fmu.setupExperiment(startTime=0.0)
    for name, value in (overrides or {}).items():
        if s.var[name].type == "Integer":
            s.fmu.setInteger([s.vr[name]], [int(value)])
        else:
            s.fmu.setReal([s.vr[name]], [float(value)])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    return s, p


# Harmonic test: f = 1.25 Hz (near the body resonance), dt = 1e-4 s, so a period is exactly 8000
# steps. The road is given as h(t_k) and h'(t_k), so over each step the FMU sees the tangent
# line; its mean error (w dt)^2/6 = 1.0e-7 of h_0 bounds the amplitude error, well under 1e-6.
FREQUENCY = 1.25
DT = 1e-4
PER_PERIOD = 8000
FIT_PERIODS = 2
H0 = 0.01

HARMONIC = [
    ("QuarterCar3DOF", {"tire_damping": 200.0}),
    ("QuarterCarAbsorber", {}),
    ("QuarterCarAbsorber", {"tire_damping": 200.0}),
    ("QuarterCarTire", {}),
]


@pytest.mark.parametrize("model_id,overrides", HARMONIC)
def test_harmonic_steady_state_matches_complex_solve(model_id, overrides):
    s, p = start(model_id, overrides)
    model = CASES[model_id](p)
    omega = 2 * math.pi * FREQUENCY
    # settle until transients are below 1e-10 of their start (exp(-23))
    settle_periods = math.ceil(23.0 / slowest_decay(model) * FREQUENCY)
    assert settle_periods < 30, "too slow a decay for this test"
    total = (settle_periods + FIT_PERIODS) * PER_PERIOD
    vr_in = [s.vr["road.h"], s.vr["road.h_dot"]]
    vr_z = [s.vr["body.z"]]
    z = np.empty(FIT_PERIODS * PER_PERIOD)
    first = total - len(z)
    try:
        for k in range(total):
            t = k * DT
            if k >= first:
                z[k - first] = s.fmu.getReal(vr_z)[0]
            s.fmu.setReal(vr_in, [H0 * math.sin(omega * t), H0 * omega * math.cos(omega * t)])
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=DT)
    finally:
        s.close()
    t = np.arange(first, total) * DT
    # z = h_0 (Re Z sin wt + Im Z cos wt) for h = h_0 sin wt: projections over whole periods
    fitted = 2 / len(z) * (np.dot(z, np.sin(omega * t)) + 1j * np.dot(z, np.cos(omega * t))) / H0
    expected = complex_amplitude(model, omega)
    assert abs(fitted - expected) < 1e-6 * abs(expected), (fitted, expected)


# Ramp test: h = a t, h' = a. One step of 1 s and 1000 steps of 1 ms must agree to 1e-9 (the
# step is exact; only round-off of 1000 matrix-vector products differs). The tire cases with
# 1 s steps over modes at 550-1100 rad/s are the stiff check.
RAMP = [
    ("QuarterCar3DOF", {"tire_damping": 200.0}),
    ("QuarterCarAbsorber", {"tire_damping": 200.0}),
    ("QuarterCarTire", {}),
    ("QuarterCarTire", {"tire.mode_count": 2}),
    ("QuarterCarTire", {"tire.ring_count": 6, "tire.mode_count": 5}),
    ("QuarterCarTire", {"tire.mode_count": 0}),
]
SLOPE = 0.05


def ramp_outputs(model_id, overrides, steps):
    s, _ = start(model_id, overrides)
    outputs = [v.name for v in s.md.modelVariables if v.causality == "output"]
    dt = 1.0 / steps
    try:
        for k in range(steps):
            s.set(**{"road.h": SLOPE * k * dt, "road.h_dot": SLOPE})
            s.fmu.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
        s.set(**{"road.h": SLOPE * 1.0})
        return dict(zip(outputs, s.get(*outputs)))
    finally:
        s.close()


@pytest.mark.parametrize("model_id,overrides", RAMP)
def test_one_big_step_equals_many_small_steps(model_id, overrides):
    big = ramp_outputs(model_id, overrides, 1)
    small = ramp_outputs(model_id, overrides, 1000)
    for name in big:
        scale = max(abs(big[name]), abs(small[name]))
        # 1e-9 relative; 1e-12 absolute for outputs that are round-off zero at t = 1 s
        assert abs(big[name] - small[name]) <= 1e-9 * scale + 1e-12, (name, big[name], small[name])
    # the ramp moves the body: the comparison is not between zeros
    assert big["body.z"] > 0.5 * SLOPE


DEPENDENCY_CASES = [
    ("QuarterCar3DOF", {"tire_damping": 200.0}),
    ("QuarterCarAbsorber", {"tire_damping": 200.0}),
    ("QuarterCarTire", {"tire.mode_count": 2}),
]


@pytest.mark.parametrize("model_id,overrides", DEPENDENCY_CASES)
def test_direct_feedthrough_is_declared(model_id, overrides):
    """Every output with a nonzero partial derivative w.r.t. an input lists that input in
    ModelStructure (with tire damping so that every feedthrough path is active)."""
    s, _ = start(model_id, overrides)
    try:
        inputs = ["road.h", "road.h_dot"]
        declared = {}
        for u in s.md.outputs:
            declared[u.variable.name] = {d.name for d in u.dependencies}
        for name, deps in declared.items():
            for i in inputs:
                d = s.fmu.getDirectionalDerivative([s.vr[name]], [s.vr[i]], [1.0])[0]
                if d != 0.0:
                    assert i in deps, f"{name} depends on {i} (d = {d}) but declares {deps}"
    finally:
        s.close()


def test_tire_mode_count_above_ring_count_is_refused():
    s = Slave("QuarterCarTire")
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.setInteger([s.vr["tire.ring_count"]], [2])
        s.fmu.setInteger([s.vr["tire.mode_count"]], [2])
        with pytest.raises(Exception):
            s.fmu.enterInitializationMode()
            s.fmu.exitInitializationMode()
    finally:
        s.fmu.freeInstance()
