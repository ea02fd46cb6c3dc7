"""Nonlinear suspension elements on each axle of HalfCarPitch4DOF (issue 11, section 26.7)
through the packaged FMU (fmpy), against independent scipy integrations with event location:
- an Example 26.2-like bump at 100 km/h (rear input delayed by l/V) with asymmetric dampers
  (jounce 80 % of rebound) on both axles;
- lift-off of the front wheels (unilateral tire) on a large bump with a weak damper;
- dry friction on both axles: energy balance, stick at the end without chattering;
- communication-step independence, FMU state round trip, all-off = the exact linear step;
- a missing damper table refused naming the variable."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from conftest import RecordingSlave, Slave, directional_derivatives

# Example 26.10 (the FMU's defaults): body, axles (front, rear), per-tire P.
MS, JY, A, B = 1080.0, 1480.0, 1.064, 1.596
K = np.array([45000.0, 38000.0])
C = np.array([3818.4, 2865.0])
MU = np.array([65.0, 65.0])
P = np.array([125e3, 125e3])
X = np.array([A, -B])  # axle positions ahead of the centre of mass
L = A + B
G = 9.81
LOADS = (np.array([MS * B / L, MS * A / L]) + MU) * G  # Eq. 26.78 plus the unsprung masses
V = 100 / 3.6
DT = 1e-3
TOL = 1e-10
MU_80 = 1.0 / 9.0  # (1 - mu) / (1 + mu) = 0.8
AXLES = ("front", "rear")
INPUTS = ["road.front.h", "road.front.h_dot", "road.rear.h", "road.rear.h_dot"]


def bump(t, h0=0.1, length=0.3, t0=0.02):
    """Example 26.2's half-sine bump reached by the front axle at t0, by the rear l/V later."""
    def under(t):
        s = V * (t - t0)
        return np.where((s >= 0) & (s < length), h0 * np.sin(np.pi * np.clip(s, 0, length) / length), 0.0)
    return under(t), under(t - L / V)


def run_fmu(parameters, t, roads, outputs, integers=None, booleans=None, tolerance=TOL,
            strings=None):
    """Steps the FMU along the piecewise-linear road through the knots (t, roads), the slopes
    through the rate inputs; returns the outputs at every knot."""
    s = Slave("HalfCarPitch4DOF")
    s.fmu.setupExperiment(tolerance=tolerance, startTime=0.0)
    for name, value in (integers or {}).items():
        s.fmu.setInteger([s.vr[name]], [value])
    for name, value in (booleans or {}).items():
        s.fmu.setBoolean([s.vr[name]], [value])
    for name, value in (strings or {}).items():
        s.fmu.setString([s.vr[name]], [value])
    s.set_named(parameters)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    hf, hr = roads
    out = [s.get(*outputs)]
    for i in range(len(t) - 1):
        dt = t[i + 1] - t[i]
        s.set(**{"road.front.h": hf[i], "road.front.h_dot": (hf[i + 1] - hf[i]) / dt,
                 "road.rear.h": hr[i], "road.rear.h_dot": (hr[i + 1] - hr[i]) / dt})
        s.step(dt)
        out.append(s.get(*outputs))
    s.close()
    return np.array(out)


def rhs_half_car(c_jounce, c_rebound, cp, sides, road):
    """Eq. 26.112 written in forces: body heave and pitch, two wheels; per-axle bilinear damper
    on the deflection rate v_j = Z_j' - Z_s' + x_j theta' (positive in jounce) on branch
    sides[j]; two tires per axle (2P, 2c_p)."""
    def rhs(tau, y):
        zs, th, z1, z2, vs, om, v1, v2 = y
        h, hd = road(tau)
        z, v = np.array([z1, z2]), np.array([v1, v2])
        d = z - zs + X * th
        dv = v - vs + X * om
        c = np.where(np.asarray(sides) > 0, c_jounce, c_rebound)
        f = K * d + c * dv
        tire = 2 * P * (h - z) + 2 * cp * (hd - v)
        return [vs, om, v1, v2, f.sum() / MS, -(X * f).sum() / JY, *((tire - f) / MU)]
    return rhs


def scipy_bump(t, roads, c_jounce, c_rebound, cp):
    """The same piecewise-linear road, one solve_ivp per road piece, restarted at every zero of
    either axle's damper velocity (terminal events, the branch switched there)."""
    hf, hr = roads
    y = np.zeros(8)
    sides = [1.0, 1.0]
    out = [y.copy()]
    for i in range(len(t) - 1):
        slope = np.array([hf[i + 1] - hf[i], hr[i + 1] - hr[i]]) / (t[i + 1] - t[i])
        h0 = np.array([hf[i], hr[i]])
        road = lambda tau: (h0 + slope * (tau - t[i]), slope)  # noqa: E731
        a, b = t[i], t[i + 1]
        for _ in range(100):  # events per piece (a loop here would be a bug)
            if b - a <= 1e-14:
                break
            rhs = rhs_half_car(c_jounce, c_rebound, cp, sides, road)
            dv = np.array(y[6:8]) - y[4] + X * y[5]
            acc = np.array(rhs(a, y))
            resting = [False, False]
            for j in range(2):
                ddv = acc[6 + j] - acc[4] + X[j] * acc[5]
                if dv[j] == 0.0 and ddv != 0.0:  # at rest on the kink: the way it accelerates
                    sides[j] = np.sign(ddv)
                resting[j] = dv[j] == 0.0 and ddv == 0.0
            rhs = rhs_half_car(c_jounce, c_rebound, cp, sides, road)

            def crossing(j):
                def g(tau, y):
                    if resting[j]:  # at rest, not accelerating (before the bump): no kink
                        return 1.0
                    return sides[j] * (y[6 + j] - y[4] + X[j] * y[5])
                g.terminal, g.direction = True, -1
                return g

            sol = solve_ivp(rhs, (a, b), y, method="DOP853", rtol=1e-12, atol=1e-15,
                            events=[crossing(0), crossing(1)])
            y = sol.y[:, -1].copy()
            if sol.status == 1:
                for j in range(2):
                    if len(sol.t_events[j]):
                        sides[j] = -sides[j]
                a = sol.t[-1]
            else:
                a = b
        else:
            raise AssertionError(f"more than 100 events in the road piece at {t[i]}")
        out.append(y.copy())
    return np.array(out)


def test_asymmetric_dampers_on_a_bump_against_scipy():
    """Both axles with the bilinear damper, rebound at the default c_j and jounce at 80 % of it
    (mu = 1/9), tire damping 150 / 100 Ns/m, Example 26.2's bump at 100 km/h front then rear:
    the FMU at rtol 1e-10 agrees with scipy (DOP853 at 1e-12, kinks located) to 1e-9 m and
    1e-9 rad (1e-8 of the bump height: rtol times the ~1e2 accepted steps' accumulation;
    observed 4e-12).
    The bump is taken in jounce, where the dampers are 20 % softer than the linear ones of the
    rebound value: less of it reaches the body (lower peak heave), and the motions differ by far
    more than the tolerance."""
    t = np.arange(801) * DT
    roads = bump(t)
    cp = np.array([150.0, 100.0])
    c = C / (1 + MU_80)
    params = {"front.damping_coefficient": c[0], "rear.damping_coefficient": c[1],
              "damper.front.asymmetry": MU_80, "damper.rear.asymmetry": MU_80,
              "front.tire_damping": cp[0], "rear.tire_damping": cp[1]}
    names = ["body.z", "body.pitch", "wheel.front.z", "wheel.rear.z"]
    fmu = run_fmu(params, t, roads, names,
                  integers={"damper.front.kind": 1, "damper.rear.kind": 1})
    ref = scipy_bump(t, roads, c * (1 - MU_80), c * (1 + MU_80), cp)
    err = np.max(np.abs(fmu - ref[:, :4]), axis=0)
    assert np.all(err < 1e-9), err
    linear = run_fmu({"front.tire_damping": cp[0], "rear.tire_damping": cp[1]}, t, roads, names)
    assert 1e-3 < np.max(np.abs(fmu[:, 0])) < np.max(np.abs(linear[:, 0]))
    assert np.max(np.abs(fmu - linear)) > 1e-4


def test_lift_off_of_the_front_wheels():
    """A weak front damper (300 Ns/m) over a 12 cm, 0.6 m bump at 100 km/h with unilateral tires:
    the front wheels leave the road (tire.front.airborne 1, tire.front.total_force exactly 0),
    land again, and no total tire force is negative at any output point; the time without
    contact adds up the flight."""
    t = np.arange(1001) * DT
    roads = bump(t, h0=0.12, length=0.6)
    names = ["tire.front.total_force", "tire.front.airborne", "tire.front.time_without_contact",
             "tire.rear.total_force", "tire.rear.airborne", "tire.front.force"]
    out = run_fmu({"front.damping_coefficient": 300.0}, t, roads, names,
                  booleans={"tire.front.unilateral": True, "tire.rear.unilateral": True})
    total, airborne, flight = out[:, 0], out[:, 1], out[:, 2]
    assert np.all(out[:, 0] >= 0.0) and np.all(out[:, 3] >= 0.0)
    air = airborne == 1.0
    assert air.sum() > 5, air.sum()
    assert np.all(total[air] == 0.0)
    assert np.allclose(out[air, 5], -LOADS[0], rtol=1e-12)
    assert airborne[-1] == 0.0 and out[-1, 4] == 0.0
    assert abs(flight[-1] - air.sum() * DT) < 2 * DT
    assert np.all(np.diff(flight) >= 0.0)


STATE_NAMES = ["body.v", "body.pitch_rate", "wheel.front.v", "wheel.rear.v",
               "suspension.front.deflection", "suspension.rear.deflection",
               "tire.front.deflection", "tire.rear.deflection", "suspension.dissipated_energy",
               "friction.front.sticking", "friction.rear.sticking",
               "suspension.front.friction_force", "suspension.rear.friction_force"]


def mechanical_energy(o):
    """Kinetic, spring and tire energy (bilateral tires: from static equilibrium)."""
    vs, om, v1, v2, d1, d2, t1, t2 = o[:, :8].T
    kinetic = 0.5 * (MS * vs**2 + JY * om**2 + MU[0] * v1**2 + MU[1] * v2**2)
    return kinetic + 0.5 * (K[0] * d1**2 + K[1] * d2**2) + P[0] * t1**2 + P[1] * t2**2


def test_friction_energy_balance_and_stick_at_the_end():
    """Dry friction of 300 N front and 200 N rear, tire damping, no road, from the body 4 cm up
    and pitched 0.015 rad: the energy dissipated (dampers, friction, tire damping) equals the
    loss of mechanical energy to 1e-8 of the initial energy (rtol 1e-10 on every state,
    accumulated over 3000 steps; observed 2e-11), both axles end stuck off equilibrium (holding
    forces within F_f; the car still bounces on its tires, damped by them), and the sticking
    flags change a bounded number of times (no chatter)."""
    t = np.arange(3001) * DT
    flat = (np.zeros_like(t), np.zeros_like(t))
    params = {"body.z": 0.04, "body.pitch": 0.015, "friction.front.force": 300.0,
              "friction.rear.force": 200.0, "front.tire_damping": 150.0,
              "rear.tire_damping": 100.0}
    out = run_fmu(params, t, flat, STATE_NAMES)
    e = mechanical_energy(out)
    assert e[0] > 10.0
    balance = e[0] - e - out[:, 8]
    assert np.max(np.abs(balance)) < 1e-8 * e[0], np.max(np.abs(balance))
    assert out[-1, 9] == 1.0 and out[-1, 10] == 1.0
    changes = np.abs(np.diff(out[:, 9])).sum() + np.abs(np.diff(out[:, 10])).sum()
    assert changes < 30, changes
    assert abs(out[-1, 11]) <= 300.0 and abs(out[-1, 12]) <= 200.0
    assert abs(out[-1, 4]) + abs(out[-1, 5]) > 1e-5  # held off equilibrium by friction


NONLINEAR = dict(integers={"damper.front.kind": 1, "damper.rear.kind": 2},
                 booleans={"tire.front.unilateral": True})
NONLINEAR_PARAMS = {"damper.front.asymmetry": 0.3, "friction.rear.force": 80.0,
                    "bump_stop.front.clearance": 0.03, "bump_stop.front.stiffness": 2e7,
                    "body.z": 0.01, "wheel.rear.v": -0.2}


def test_communication_step_independence():
    """Bilinear front and Fig. 26.41 rear dampers, rear friction, a front bump stop and the
    unilateral front tire on the bump: 0.5 ms and 5 ms communication steps along the same
    piecewise-linear road (knots every 5 ms) agree at the 5 ms points within 1e-8 m
    (rtol 1e-10 accumulated over the events and the steps cut at the communication points;
    observed 1e-9), the dissipated energy within 1e-6 of itself (observed 3e-9)."""
    coarse = np.arange(161) * 5e-3
    fine = np.arange(1601) * 5e-4
    knots = bump(coarse, h0=0.08, length=0.6)
    fine_roads = tuple(np.interp(fine, coarse, k) for k in knots)
    names = ["body.z", "body.pitch", "wheel.front.z", "wheel.rear.z", "suspension.dissipated_energy"]
    a = run_fmu(dict(NONLINEAR_PARAMS), coarse, knots, names, **NONLINEAR)
    b = run_fmu(dict(NONLINEAR_PARAMS), fine, fine_roads, names, **NONLINEAR)[::10]
    assert np.max(np.abs(a[:, :4] - b[:, :4])) < 1e-8, np.max(np.abs(a - b), axis=0)
    assert abs(a[-1, 4] - b[-1, 4]) < 1e-6 * a[-1, 4]
    assert a[-1, 4] > 1.0


def test_fmu_state_round_trip_bit_for_bit():
    """With nonlinear elements on, an FMU state taken mid-run, restored after going on, and
    the run repeated gives the same outputs bit for bit (mode, integrator memory included)."""
    t = np.arange(401) * DT
    hf, hr = bump(t, h0=0.08, length=0.6)
    names = ["body.z", "body.a", "wheel.front.z", "tire.front.total_force",
             "suspension.rear.friction_force", "suspension.dissipated_energy"]
    s = Slave("HalfCarPitch4DOF")
    s.fmu.setupExperiment(tolerance=1e-9, startTime=0.0)
    for name, value in NONLINEAR["integers"].items():
        s.fmu.setInteger([s.vr[name]], [value])
    s.fmu.setBoolean([s.vr["tire.front.unilateral"]], [True])
    s.set_named(NONLINEAR_PARAMS)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()

    def go(k0, k1):
        rows = []
        for i in range(k0, k1):
            s.set(**{"road.front.h": hf[i], "road.front.h_dot": (hf[i + 1] - hf[i]) / DT,
                     "road.rear.h": hr[i], "road.rear.h_dot": (hr[i + 1] - hr[i]) / DT})
            s.fmu.doStep(currentCommunicationPoint=t[i], communicationStepSize=DT)
            rows.append(s.get(*names))
        return np.array(rows)

    try:
        go(0, 150)
        state = s.fmu.getFMUstate()
        blob = s.fmu.serializeFMUstate(state)
        first = go(150, 400)
        s.fmu.setFMUstate(state)
        again = go(150, 400)
        assert np.array_equal(first, again)
        s.fmu.setFMUstate(s.fmu.deSerializeFMUstate(blob))
        assert np.array_equal(first, go(150, 400))
        s.fmu.freeFMUstate(state)
    finally:
        s.close()


def eq_26_112():
    """A of x' = A x for x = [q; q'] with the defaults (no tire damping), written here."""
    m = np.diag([MS, JY, MU[0], MU[1]])

    def assemble(s, tire):
        return np.array([
            [s[0] + s[1], -A * s[0] + B * s[1], -s[0], -s[1]],
            [-A * s[0] + B * s[1], A * A * s[0] + B * B * s[1], A * s[0], -B * s[1]],
            [-s[0], A * s[0], s[0] + tire[0], 0.0],
            [-s[1], -B * s[1], 0.0, s[1] + tire[1]]])
    minv = np.linalg.inv(m)
    return np.block([[np.zeros((4, 4)), np.eye(4)],
                     [-minv @ assemble(K, 2 * P), -minv @ assemble(C, [0.0, 0.0])]])


def test_all_off_is_the_exact_linear_step():
    """Every nonlinear parameter at its default (some set explicitly to it): the linear variant
    steps exactly, so one 1 s step from a non-zero state equals expm(A) x0 of Eq. 26.112 to
    1e-11 of the initial values (the ODE path at the default tolerance would be ~1e-8 off);
    the nonlinear outputs are the linear variant's zeros and the total tire loads are the
    static axle loads plus the dynamic ones."""
    x0 = np.array([0.02, -0.01, 0.005, -0.004, 0.1, 0.05, -0.3, 0.2])
    names = ["body.z", "body.pitch", "wheel.front.z", "wheel.rear.z", "body.v",
             "body.pitch_rate", "wheel.front.v", "wheel.rear.v"]
    s = Slave("HalfCarPitch4DOF")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["damper.front.kind"]], [0])
    s.fmu.setBoolean([s.vr["tire.rear.unilateral"]], [False])
    s.set_named({**dict(zip(names, x0)), "damper.front.asymmetry": 0.4,
                 "friction.rear.force": 0.0, "bump_stop.front.clearance": 0.01})
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    try:
        s.step(1.0)
        got = np.array(s.get(*names))
        want = expm(eq_26_112()) @ x0
        assert np.max(np.abs(got - want)) < 1e-11 * np.max(np.abs(x0)), got - want
        zeros = s.get("suspension.front.stop_force", "suspension.rear.friction_force",
                      "friction.front.sticking", "tire.rear.airborne",
                      "tire.front.time_without_contact", "suspension.dissipated_energy")
        assert zeros == [0.0] * 6
        total = s.get("tire.front.total_force", "tire.rear.total_force")
        dynamic = s.get("tire.front.force", "tire.rear.force")
        assert np.allclose(np.array(total) - dynamic, LOADS, rtol=1e-14)
    finally:
        s.close()


@pytest.mark.parametrize("case", ["empty", "missing"])
def test_missing_front_damper_table_is_refused(tmp_path, case):
    """damper.front.kind = 3 with no table (the default is empty) or a file that does not
    exist: fmi2ExitInitializationMode fails naming damper.front.table (and the file)."""
    s = RecordingSlave("HalfCarPitch4DOF")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["damper.front.kind"]], [3])
    expected = ["damper.front.table"]
    if case == "missing":
        path = str(tmp_path / "no_such_damper.csv")
        s.fmu.setString([s.vr["damper.front.table"]], [path])
        expected = [path]
    errors = s.initialization_errors()
    for text in expected:
        assert text in errors, errors


def test_table_damper_on_the_rear_axle_runs(tmp_path):
    """A measured rear damper (CSV, stiffer in rebound) on the bump: finite and damping."""
    path = tmp_path / "damper.csv"
    path.write_text("velocity,force\n-2,-7000\n-0.5,-2000\n0,0\n0.5,1500\n2,4500\n")
    t = np.arange(501) * DT
    out = run_fmu({}, t, bump(t), ["body.z", "suspension.rear.force"],
                  integers={"damper.rear.kind": 3}, strings={"damper.rear.table": str(path)})
    assert np.all(np.isfinite(out)) and np.max(np.abs(out[:, 1])) > 100.0


COMFORT = ["comfort.body.a_w_rms", "comfort.body.vdv", "comfort.seat.a_w_rms",
           "comfort.pitch.a_w_rms", "tire.front.force_rms", "tire.rear.force_rms_ratio",
           "comfort.body.msdv"]


def test_comfort_on_the_nonlinear_path_equals_the_exact_one():
    """comfort.enabled with a bump stop whose clearance is never reached: the integrated path
    (filters and accumulators integrated with the car) gives the exact step's figures to 1e-6
    of each figure (integrals at rtol 1e-10), on the bump at 100 km/h."""
    t = np.arange(601) * DT
    roads = bump(t)
    exact = run_fmu({"body.z": 0.005}, t, roads, COMFORT, booleans={"comfort.enabled": True})
    inert = {"body.z": 0.005, "bump_stop.rear.clearance": 10.0, "bump_stop.rear.stiffness": 1e6}
    integrated = run_fmu(inert, t, roads, COMFORT, booleans={"comfort.enabled": True})
    scale = np.max(np.abs(exact), axis=0)
    assert np.all(scale > 0.0)
    error = np.max(np.abs(integrated - exact), axis=0) / scale
    assert np.all(error < 1e-6), dict(zip(COMFORT, error))


def test_declared_dependencies_cover_the_sticking_car():
    """ModelStructure is the union of both variants' feedthrough: with both axles stuck
    (friction at rest) and tire damping, every non-zero directional derivative of an output
    with respect to a road input is declared."""
    s = Slave("HalfCarPitch4DOF")
    s.fmu.setupExperiment(startTime=0.0)
    s.set_named({"friction.front.force": 500.0, "friction.rear.force": 500.0,
                 "front.tire_damping": 150.0, "rear.tire_damping": 100.0})
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    try:
        assert s.get("friction.front.sticking", "friction.rear.sticking") == [1.0, 1.0]
        for out, name, d, declared in directional_derivatives(s, INPUTS):
            if d != 0.0:
                assert declared, (out, name, d)
    finally:
        s.close()


def test_axle_element_errors_name_the_axle_variable():
    """A Fig. 26.41 rear damper whose jounce slope c - 2b would be negative is refused at
    initialization, the message naming the rear axle's variables."""
    s = RecordingSlave("HalfCarPitch4DOF")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["damper.rear.kind"]], [2])
    s.set_named({"rear.damping_coefficient": 500.0, "damper.rear.linear_deviation": 350.0})
    errors = s.initialization_errors()
    assert "rear.damping_coefficient" in errors and "damper.rear.linear_deviation" in errors, errors
