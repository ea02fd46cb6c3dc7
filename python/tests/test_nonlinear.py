"""Nonlinear suspensions of issue 11 (section 26.7) through the packaged FMUs (fmpy), against
independent scipy integrations with event location:
- Example 26.2's bump with a symmetric and an asymmetric damper (jounce 80 % of rebound);
- the unilateral tire: lift-off, flight with zero tire force, landing;
- every nonlinear parameter at its default: the linear model, bit for bit;
- damper tables refused at initialization with the file and line; fmi2Discard with the time
  left at the last successful one when the step budget cannot meet the tolerance."""
import ctypes

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from conftest import ROOT, RecordingSlave, Slave

H0, LENGTH, SPEED, T1 = 0.1, 0.3, 30.0, 0.05  # Example 26.2
DT = 1e-3
TOL = 1e-10
M, K = 250.0, 25e3  # Example 26.1
MU_80 = 1.0 / 9.0  # (1 - mu) / (1 + mu) = 0.8


def bump_knots(t_end, h0=H0, length=LENGTH, speed=SPEED):
    """Road heights at the communication points: the master's piecewise-linear road."""
    t = np.arange(int(round(t_end / DT)) + 1) * DT
    x = speed * (t - T1)
    h = np.where((x >= 0) & (x < length), h0 * np.sin(np.pi * np.clip(x, 0, length) / length), 0.0)
    return t, h


def read(s, names):
    """The outputs `names`: Reals with fmi2GetReal, the Boolean flags (friction.sticking,
    tire.airborne) with fmi2GetBoolean as 0.0 / 1.0, in the order given."""
    kinds = [s.var[n].type for n in names]
    reals = iter(s.fmu.getReal([s.vr[n] for n, k in zip(names, kinds) if k == "Real"]))
    flags = iter(s.fmu.getBoolean([s.vr[n] for n, k in zip(names, kinds) if k == "Boolean"]))
    return [next(reals) if k == "Real" else float(next(flags)) for k in kinds]


def run_fmu(model, parameters, t, h, outputs, booleans=None, tolerance=TOL, dt=DT):
    s = Slave(model)
    s.fmu.setupExperiment(tolerance=tolerance, startTime=0.0)
    kind = parameters.pop("damper.kind", None)
    if kind is not None:
        s.fmu.setInteger([s.vr["damper.kind"]], [kind])
    s.set_named(parameters)
    for name, value in (booleans or {}).items():
        s.fmu.setBoolean([s.vr[name]], [value])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    out = [read(s, outputs)]
    for i in range(len(t) - 1):
        s.set(**{"road.h": h[i], "road.h_dot": (h[i + 1] - h[i]) / dt})
        s.step(dt)
        out.append(read(s, outputs))
    s.close()
    return np.array(out)


def scipy_1dof(t, h, c_jounce, c_rebound):
    """Eq. 26.132 with the bilinear damper of Eq. 26.131 on the same piecewise-linear road:
    one solve_ivp per road piece, restarted at every zero of the deflection rate."""
    y = np.zeros(2)
    out = [y.copy()]
    side = 1.0
    for i in range(len(t) - 1):
        slope = (h[i + 1] - h[i]) / DT
        road = lambda tau: h[i] + slope * (tau - t[i])  # noqa: E731
        a, b = t[i], t[i + 1]
        rate = slope - y[1]
        if rate != 0.0:
            side = np.sign(rate)
        while a < b:
            c = c_jounce if side > 0 else c_rebound

            def rhs(tau, y):
                return [y[1], (K * (road(tau) - y[0]) + c * (slope - y[1])) / M]

            def crossing(tau, y):
                return side * (slope - y[1])

            crossing.terminal, crossing.direction = True, -1
            sol = solve_ivp(rhs, (a, b), y, method="DOP853", rtol=1e-12, atol=1e-15,
                            events=crossing)
            if sol.status == 1 and sol.t[-1] - a < 1e-12:  # at rest on the kink: no event
                sol = solve_ivp(rhs, (a, b), y, method="DOP853", rtol=1e-12, atol=1e-15)
            y = sol.y[:, -1]
            if sol.status == 1:
                side = -side
                a = sol.t[-1]
                if b - a < 1e-14:
                    break
            else:
                a = b
        out.append(y.copy())
    return np.array(out)


def test_example_26_2_asymmetric_damper_against_scipy():
    """The asymmetric damper (rebound 2150 Ns/m, jounce 80 % of it) and the symmetric one on
    the Example 26.2 bump: the FMU at tolerance 1e-10 agrees with scipy (DOP853 at 1e-12 with
    the kinks located) to 1e-8 m (1e-7 of the bump height), and the symmetric damper filters
    the bump better, as the chapter says (Fig. 26.11a)."""
    t, h = bump_knots(1.0)
    peaks = {}
    for mu in (0.0, MU_80):
        c = 2150.0 / (1.0 + mu)
        fmu = run_fmu("QuarterCar1DOF", {"damping_coefficient": c, "damper.asymmetry": mu,
                                         "damper.kind": 1}, t, h, ["body.z", "body.v"])
        ref = scipy_1dof(t, h, c * (1 - mu), c * (1 + mu))
        err = np.max(np.abs(fmu[:, 0] - ref[:, 0]))
        assert err < 1e-8, f"mu {mu}: {err}"
        peaks[mu] = np.max(np.abs(fmu[:, 0]))
    assert 0.005 < peaks[0.0] < 0.007, peaks  # "maximum displacement of 6 mm"
    assert peaks[MU_80] > peaks[0.0], peaks


def test_symmetric_nonlinear_path_equals_the_linear_model():
    """damper.kind = 1 with mu = 0 integrates the linear model on the event-locating path: it
    agrees with the exact linear step to the tolerance."""
    t, h = bump_knots(1.0)
    names = ["body.z", "body.v", "wheel.z", "tire.force"]
    linear = run_fmu("QuarterCar2DOF", {}, t, h, names)
    nonlinear = run_fmu("QuarterCar2DOF", {"damper.kind": 1}, t, h, names)
    scale = np.max(np.abs(linear), axis=0)
    assert np.all(np.abs(linear - nonlinear) <= 1e-7 * scale), np.max(np.abs(linear - nonlinear), axis=0)


def test_defaults_off_is_the_linear_model_bit_for_bit():
    """With every nonlinear parameter at its default the FMU steps exactly, as before issue 11:
    same outputs, bit for bit, as the exact linear solution computed here from the chapter's
    matrices would not be; so compare two instances, one of which sets every nonlinear
    parameter explicitly to its default value, over a random-ish road from non-zero starts."""
    rng = np.random.default_rng(11)
    t = np.arange(801) * DT
    h = np.cumsum(rng.normal(0, 2e-4, len(t)))
    names = ["body.z", "body.v", "body.a", "wheel.z", "suspension.damper_force", "tire.force"]
    starts = {"body.z": 0.01, "body.v": -0.1, "wheel.z": -0.004, "wheel.v": 0.3}
    plain = run_fmu("QuarterCar2DOF", dict(starts), t, h, names)
    explicit = run_fmu("QuarterCar2DOF", {**starts, "damper.kind": 0, "friction.force": 0.0,
                                          "bump_stop.stiffness": 0.0, "rebound_stop.stiffness": 0.0,
                                          "damper.asymmetry": 0.3},
                       t, h, names, booleans={"tire.unilateral": False})
    assert np.array_equal(plain, explicit)
    # The nonlinear outputs report the linear variant's zeros (false for the flags), the total
    # tire force the static load.
    s = Slave("QuarterCar2DOF").initialize()
    assert s.get("suspension.stop_force", "suspension.friction_force") == [0.0] * 2
    assert s.fmu.getBoolean([s.vr["tire.airborne"], s.vr["friction.sticking"]]) == [False] * 2
    assert s.get("tire.total_force") == [(250.0 + 25.0) * 9.81]
    s.close()


@pytest.mark.parametrize("model,load", [("QuarterCar1DOF", 250.0), ("QuarterCar2DOF", 275.0)])
@pytest.mark.parametrize("variant", ["linear", "bilinear", "unilateral"])
def test_tire_total_force_is_the_static_load_plus_tire_force_in_every_variant(model, load, variant):
    """tire.total_force = W + tire.force in the linear (exact) and nonlinear variants, W the
    static load m g on the road of QuarterCar1DOF, (m_s + m_u) g of QuarterCar2DOF, with
    gravity away from its default (3.71 m/s2): over Example 26.2's bump with a weak damper
    (300 Ns/m) the bilateral QuarterCar2DOF tire pulls (total < 0: the lift-off margin's
    sign), the unilateral one never does. Tolerance: round-off of W + F_z (1e-9 W)."""
    if variant == "unilateral" and model == "QuarterCar1DOF":
        pytest.skip("QuarterCar1DOF has no tire")
    g = 3.71
    t, h = bump_knots(0.6)
    parameters = {"damping_coefficient": 300.0, "gravity": g}
    if variant == "bilinear":
        parameters["damper.kind"] = 1
    booleans = {"tire.unilateral": True} if variant == "unilateral" else None
    out = run_fmu(model, parameters, t, h, ["tire.total_force", "tire.force"], booleans=booleans)
    total, force = out[:, 0], out[:, 1]
    w = load * g
    assert np.allclose(total, w + force, rtol=0, atol=1e-9 * w)
    assert total[0] == w
    if model == "QuarterCar2DOF":
        assert (total.min() >= 0.0) == (variant == "unilateral"), total.min()


def test_lift_off_and_landing():
    """A weak damper (300 Ns/m) on a 10 cm, 0.6 m bump at 20 m/s: the wheel leaves the road
    (tire.contact 0, total tire force exactly 0), lands again, and no total tire force is
    negative at any communication point; the time without contact adds up the flight."""
    t, h = bump_knots(1.0, h0=0.1, length=0.6, speed=20.0)
    names = ["tire.total_force", "tire.airborne", "tire.time_without_contact", "tire.force"]
    out = run_fmu("QuarterCar2DOF", {"damping_coefficient": 300.0}, t, h, names,
                  booleans={"tire.unilateral": True})
    total, airborne, flight = out[:, 0], out[:, 1], out[:, 2]
    assert np.all(total >= 0.0)
    air = airborne == 1.0
    assert air.sum() > 10
    assert np.all(total[air] == 0.0)
    assert np.allclose(out[air, 3], -(250.0 + 25.0) * 9.81, rtol=1e-12)
    assert airborne[-1] == 0.0
    assert abs(flight[-1] - air.sum() * DT) < 2 * DT


@pytest.mark.parametrize("case", ["missing", "non-monotone", "malformed"])
def test_bad_damper_table_is_refused_at_initialization(tmp_path, case):
    """fmi2ExitInitializationMode fails and the message names the file and the line."""
    path = tmp_path / "damper.csv"
    if case == "missing":
        path = tmp_path / "no_such_damper.csv"
        expected = [str(path)]
    elif case == "non-monotone":
        path.write_text("velocity,force\n-1,-900\n0,0\n1,700\n0.5,800\n")
        expected = [str(path), ":5:", "velocities must increase"]
    else:
        path.write_text("velocity,force\n-1,-900\n0,zero\n")
        expected = [str(path), ":3:", "'zero' is not a number"]
    s = RecordingSlave("QuarterCar1DOF")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["damper.kind"]], [3])
    s.fmu.setString([s.vr["damper.table"]], [str(path)])
    errors = s.initialization_errors()
    for text in expected:
        assert text in errors, errors


TABLE = ROOT / "fmus" / "QuarterCar1DOF" / "resources" / "example_damper.csv"


def scipy_table_1dof(t, h, table):
    """Eq. 26.132 with the piecewise-linear table damper F(v), v = h' - z', on the same
    piecewise-linear road: the segment of the table is the mode (its line continued), and
    solve_ivp restarts at every breakpoint crossing (events at the breakpoints), one piece
    of road at a time."""
    vel, force = table[:, 0], table[:, 1]
    slopes = np.diff(force) / np.diff(vel)
    last = len(vel) - 2
    y = np.zeros(2)
    out = [y.copy()]
    seg = int(np.clip(np.searchsorted(vel, 0.0, side="right") - 1, 0, last))
    for i in range(len(t) - 1):
        slope = (h[i + 1] - h[i]) / (t[i + 1] - t[i])
        road = lambda tau: h[i] + slope * (tau - t[i])  # noqa: E731
        a, b = t[i], t[i + 1]
        v = slope - y[1]  # the road's slope jumps at the knot: the mode follows v
        seg = int(np.clip(np.searchsorted(vel, v, side="right") - 1, 0, last))
        while a < b:
            def rhs(tau, y, j=seg):
                v = slope - y[1]
                return [y[1], (K * (road(tau) - y[0]) + force[j] + slopes[j] * (v - vel[j])) / M]

            # 1e-13 m/s inside the segment: a car at rest on a breakpoint (g = 0 throughout)
            # is no event for solve_ivp, which counts 0 -> 0 as one
            def below(tau, y, j=seg):
                return (slope - y[1]) - vel[j] + 1e-13 if j > 0 else 1.0

            def above(tau, y, j=seg):
                return vel[j + 1] - (slope - y[1]) + 1e-13 if j < last else 1.0

            for e in (below, above):
                e.terminal, e.direction = True, -1
            sol = solve_ivp(rhs, (a, b), y, method="DOP853", rtol=1e-12, atol=1e-15,
                            events=(below, above))
            y = sol.y[:, -1]
            if sol.status == 1 and sol.t[-1] < b - 1e-14:
                seg += -1 if len(sol.t_events[0]) else 1
                a = sol.t[-1]
            else:
                a = b
        out.append(y.copy())
    return np.array(out)


@pytest.mark.parametrize("dt", [DT, 10 * DT])
def test_table_damper_against_scipy_with_events_at_the_breakpoints(dt):
    """The shipped digressive table (breakpoints at +-0.1, 0.2, 0.5, 1 m/s) on a 10 cm, 3 m
    bump at 15 m/s (road rates up to 1.6 m/s): the FMU, whose integrator locates every
    breakpoint crossing as an event, agrees with the independent scipy integration (events at
    the breakpoints) to 1e-7 m at 1 ms and at 10 ms communication steps over the same road
    (piecewise linear in 10 ms pieces): the result does not depend on the communication step
    beyond the tolerance (1e-10)."""
    coarse_t, coarse_h = bump_knots(0.6, h0=0.1, length=3.0, speed=15.0)
    coarse_t, coarse_h = coarse_t[::10], coarse_h[::10]
    t = np.arange(int(round(0.6 / dt)) + 1) * dt
    h = np.interp(t, coarse_t, coarse_h)
    out = run_fmu("QuarterCar1DOF", {"damper.kind": 3}, t, h,
                  ["body.z", "body.v", "suspension.deflection_rate"], dt=dt)
    table = np.loadtxt(TABLE, delimiter=",", comments="#", skiprows=4)
    ref = scipy_table_1dof(t, h, table)
    assert np.max(np.abs(out[:, 2])) > 0.5, "the run crosses several breakpoints"
    assert np.max(np.abs(out[:, 0] - ref[:, 0])) < 1e-7
    assert np.max(np.abs(out[:, 1] - ref[:, 1])) < 1e-6


def test_shipped_damper_table_runs():
    """damper.kind = 3 with the default damper.table, the example in the FMU's resources."""
    t, h = bump_knots(0.5)
    out = run_fmu("QuarterCar2DOF", {"damper.kind": 3}, t, h, ["body.z", "suspension.damper_force"])
    assert np.all(np.isfinite(out)) and np.max(np.abs(out[:, 1])) > 100.0


COMFORT_FIGURES = [
    "comfort.body.a_w", "comfort.body.a_w_rms", "comfort.body.mtvv", "comfort.body.vdv",
    "comfort.body.a_rms", "comfort.body.crest_factor", "comfort.body.a_wf", "comfort.body.msdv",
    "tire.force_rms", "tire.force_rms_ratio", "tire.load_min", "tire.lift_off_margin",
    "suspension.travel_accumulated", "suspension.travel_max_jounce",
    "suspension.travel_max_rebound",
]


# Maxima and minima on the integrated path are trackers of the integrated solution (their
# switch is integrated to first order, comfort::ode: ~1e-5 relative); the exact path locates
# them by Newton on the exact solution.
TRACKED_FIGURES = ("mtvv", "crest_factor", "travel_max_jounce", "travel_max_rebound", "load_min",
                   "lift_off_margin")
TRACKED = 3e-5


@pytest.mark.parametrize("model", ["QuarterCar1DOF", "QuarterCar2DOF"])
def test_comfort_figures_of_the_nonlinear_path_equal_the_exact_ones(model):
    """comfort.enabled with a nonlinearity: the ISO 2631-1 filters and accumulators are
    integrated with the car (crate::comfort::ode). A bump stop whose clearance is never reached
    switches to the integrated path without changing the physics, so every figure must equal
    the exact step's (Van Loan integrals, located maxima) to the tolerance of the integration:
    1e-6 relative to the figure's scale for the integrals, TRACKED for the tracked extremes,
    at every communication point of a bump and its decay (the start included), rtol 1e-10."""
    t, h = bump_knots(1.0)
    starts = {"body.z": 0.01, "body.v": -0.05}
    inert_stop = {"bump_stop.clearance": 10.0, "bump_stop.stiffness": 1e6}
    exact = run_fmu(model, dict(starts), t, h, COMFORT_FIGURES, {"comfort.enabled": True})
    integrated = run_fmu(model, {**starts, **inert_stop}, t, h, COMFORT_FIGURES,
                         {"comfort.enabled": True})
    assert np.max(np.abs(exact[-1])) > 0.0
    scale = np.maximum(np.max(np.abs(exact), axis=0), 1e-12)
    error = np.max(np.abs(integrated - exact), axis=0) / scale
    bound = np.array([TRACKED if name.endswith(TRACKED_FIGURES) else 1e-6
                      for name in COMFORT_FIGURES])
    worst = int(np.argmax(error / bound))
    assert error[worst] < bound[worst], (COMFORT_FIGURES[worst], error[worst])


def test_step_budget_exhausted_is_a_discard_at_the_last_successful_time():
    """An undamped switching oscillator at tolerance 1e-12 over a 5000 s step needs more steps
    than one doStep may take: fmi2Discard with a message, fmi2LastSuccessfulTime and the
    outputs unchanged (FMI 2.0 4.2.3: then the master may only terminate or restore a state)."""
    s = RecordingSlave("QuarterCar1DOF")
    s.fmu.setupExperiment(tolerance=1e-12, startTime=0.0)
    s.fmu.setInteger([s.vr["damper.kind"]], [1])
    s.set(**{"damping_coefficient": 0.0, "body.z": 0.05})
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    s.step(0.1)
    before = s.get("body.z", "body.v")
    status = s.fmu.dll.fmi2DoStep(s.fmu.component, ctypes.c_double(0.1), ctypes.c_double(5000.0), 1)
    assert status == 2, status  # fmi2Discard
    assert any(st == 2 and "steps" in m for st, _, m in s.log.messages), s.log.messages
    last = ctypes.c_double()
    assert s.fmu.dll.fmi2GetRealStatus(s.fmu.component, 2, ctypes.byref(last)) == 0
    assert last.value == 0.1
    assert s.get("body.z", "body.v") == before
    s.fmu.terminate()
    s.fmu.freeInstance()


# Example 26.13: m_s = 240 kg, m_u = 25 kg, K = 20.8 kN/m, P = 125 kN/m, c = 1.8 kNs/m,
# mu = 0.65, f_o = 60 sgn(z') N.
EX13 = {"sprung_mass": 240.0, "unsprung_mass": 25.0, "spring_stiffness": 20.8e3,
        "tire_stiffness": 125e3, "damping_coefficient": 1800.0, "damper.asymmetry": 0.65,
        "friction.force": 60.0}
MS, MU, KS, P, C, MU_A, FF = 240.0, 25.0, 20.8e3, 125e3, 1800.0, 0.65, 60.0


def harmonic(h0, f, periods):
    t = np.arange(int(round(periods / f / DT)) + 1) * DT
    return t, h0 * np.sin(2 * np.pi * f * t)


def scipy_ex13(t, h):
    """Eq. 26.152 with friction, written independently in z_s, z_u: bilinear damper and Coulomb
    friction on v = z_u' - z_s' (positive in jounce), stick while the friction needed to move
    as one body, m_s P (h - z_u) / (m_s + m_u) - K d, is within F_f. The road is the same
    piecewise-linear one the FMU gets (np.interp), resolved with max_step = the piece length."""
    road = lambda tau: np.interp(tau, t, h)  # noqa: E731
    y = np.zeros(4)
    mode = {"stick": False, "side": 1.0}

    def needed(tau, y):
        a = P * (road(tau) - y[2]) / (MS + MU)
        return MS * a - KS * (y[2] - y[0])

    def rhs(tau, y):
        ft = P * (road(tau) - y[2])
        if mode["stick"]:
            a = ft / (MS + MU)
            return [y[1], a, y[3], a]
        d, v, s = y[2] - y[0], y[3] - y[1], mode["side"]
        f = KS * d + C * v * (1 - MU_A * s) + FF * s
        return [y[1], f / MS, y[3], (ft - f) / MU]

    def event(tau, y):
        if mode["stick"]:
            return FF - abs(needed(tau, y))
        return mode["side"] * (y[3] - y[1])

    event.terminal, event.direction = True, -1
    mode["stick"] = abs(needed(t[0], y)) <= FF  # at rest: stick if friction holds
    a, out = t[0], []
    while a < t[-1]:
        sol = solve_ivp(rhs, (a, t[-1]), y, method="DOP853", rtol=1e-10, atol=1e-13,
                        max_step=DT, events=event, dense_output=True)
        inside = (t >= a) & (t <= sol.t[-1])
        out.append((t[inside], sol.sol(t[inside])))
        y, a = sol.y[:, -1].copy(), sol.t[-1]
        if sol.status == 1:
            if mode["stick"]:
                mode["stick"], mode["side"] = False, np.sign(needed(a, y))
            elif abs(needed(a, y)) <= FF:
                mode["stick"] = True
                y[1] = y[3] = (MS * y[1] + MU * y[3]) / (MS + MU)
            else:
                mode["side"] = -mode["side"]
    z = np.zeros((len(t), 4))
    for ti, yi in out:
        z[np.searchsorted(t, ti)] = yi.T
    return z


def last_period(t, z, f):
    keep = t >= t[-1] - 1.0 / f - 1e-9
    return 0.5 * (z[keep].max() - z[keep].min()), 0.5 * (z[keep].max() + z[keep].min())


@pytest.mark.parametrize("h0,f", [(0.1, 2.0), (0.1, 5.0), (0.01, 1.5)])
def test_example_26_13_steady_state_against_scipy(h0, f):
    """Harmonic road, 8 periods (the transient decays): the FMU (tolerance 1e-10) and the
    independent scipy integration agree on the body and wheel motion to 1e-7 m. At 100 mm the
    body amplitude is close to the linear model's (within 10 %, Fig. 26.42a) with the centre of
    oscillation shifted down (the damper is stiffer in rebound: mean deflection in jounce), as
    the chapter says; with friction 0 the first-harmonic shift z_20 = -2 c w z_21 mu / (pi K)
    (Eq. 26.143 on z_2 of Eq. 26.151) predicts it within 10 %."""
    t, h = harmonic(h0, f, 8)
    names = ["body.z", "wheel.z", "friction.sticking"]
    fmu = run_fmu("QuarterCar2DOF", {**EX13, "damper.kind": 1}, t, h, names)
    ref = scipy_ex13(t, h)
    for k, i in ((0, 0), (1, 2)):
        err = np.max(np.abs(fmu[:, k] - ref[:, i]))
        assert err < 1e-7, f"{names[k]}: {err}"
    if h0 == 0.1:
        linear = run_fmu("QuarterCar2DOF", {k: v for k, v in EX13.items()
                                            if k not in ("damper.asymmetry", "friction.force")},
                         t, h, names[:2])
        amp, centre = last_period(t, fmu[:, 0], f)
        amp_lin, centre_lin = last_period(t, linear[:, 0], f)
        assert abs(amp / amp_lin - 1) < 0.1, (amp, amp_lin)
        assert abs(centre_lin) < 1e-3 and centre < -1e-2, (centre, centre_lin)
        # Eq. 26.143 on z_2 = z_s - z_u (Eq. 26.151): the first-harmonic centre shift, within
        # 10 % (measured 4 % at 2 and 5 Hz; the 60 N of friction is not in the formula).
        z21, z20 = last_period(t, fmu[:, 0] - fmu[:, 1], f)
        predicted = -2 * C * 2 * np.pi * f * z21 * MU_A / (np.pi * KS)
        assert abs(z20 / predicted - 1) < 0.1, (z20, predicted)


def test_example_26_13_locks_at_low_frequency_with_10_mm():
    """10 mm at 0.5 Hz: the inertia force of the body, m_s w^2 h_0 ~ 24 N, is of the order of
    the 60 N of friction: the suspension is locked (friction.sticking 1) more than 95 % of the
    time after the transient and its deflection moves by less than 1/100 of the linear
    model's: the car rides on its tire alone (Fig. 26.42b, the low-frequency difference). The
    body agrees with the independent scipy integration to 1e-7 m."""
    t, h = harmonic(0.01, 0.5, 4)
    out = run_fmu("QuarterCar2DOF", {**EX13, "damper.kind": 1}, t, h,
                  ["friction.sticking", "suspension.deflection", "body.z", "wheel.z"])
    linear = run_fmu("QuarterCar2DOF", {k: v for k, v in EX13.items()
                                        if k not in ("damper.asymmetry", "friction.force")},
                     t, h, ["suspension.deflection"])
    late = t > 2.0
    assert out[late, 0].mean() > 0.95
    assert np.ptp(out[late, 1]) < 1e-2 * np.ptp(linear[late, 0])
    ref = scipy_ex13(t, h)
    assert np.max(np.abs(out[:, 2] - ref[:, 0])) < 1e-7


def test_fmu_state_keeps_the_mode():
    """fmi2GetFMUstate / fmi2SetFMUstate with friction and a unilateral tire: the mode (stick,
    contact, damper side) is part of the state, so a replay from a saved state is bit for bit
    the run after it, through lift-off and sticking."""
    t, h = bump_knots(0.6, h0=0.1, length=0.6, speed=20.0)
    s = Slave("QuarterCar2DOF")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["damper.kind"]], [1])
    s.set(**{"damping_coefficient": 300.0, "damper.asymmetry": 0.3, "friction.force": 80.0})
    s.fmu.setBoolean([s.vr["tire.unilateral"]], [True])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    names = ["body.z", "wheel.z", "tire.airborne", "friction.sticking", "tire.total_force"]

    def drive(first, last):
        out = []
        for i in range(first, last):
            s.set(**{"road.h": h[i], "road.h_dot": (h[i + 1] - h[i]) / DT})
            s.time = t[i]
            s.step(DT)
            out.append(read(s, names))
        return out

    drive(0, 60)  # on the bump, before the flight
    state = s.fmu.getFMUstate()
    after = drive(60, len(t) - 1)
    s.fmu.setFMUstate(state)
    assert drive(60, len(t) - 1) == after
    assert any(o[2] == 1.0 for o in after)
    s.fmu.freeFMUstate(state)
    s.close()
