"""Comfort statistics in every vehicle FMU (issue 10, opt-in with comfort.enabled): FMU state
continuation bit for bit and zero outputs when disabled for all of them; the tire-load figures
(r.m.s. ratio, minimum total load, lift-off margin) against the static load computed here from
the masses; the crest factor against the sampled peak; MSDV of a sine against its closed form
through |W_f|; the integrated (ODE) statistics of the roll models independent of the
communication step to the integration tolerance."""
import contextlib

import numpy as np
import pytest

from conftest import INTEGRATED, Slave, model_identifiers
from test_comfort import kinked

OFF = "while comfort.enabled is false"


def comfort_outputs(slave):
    return [v.name for v in slave.md.modelVariables
            if v.causality == "output" and v.description and v.description.endswith(OFF)]


def road_inputs(slave):
    """(value, rate) input pairs: road.h / road.h_dot, road.front.alpha / ..._dot, ..."""
    names = [v.name for v in slave.md.modelVariables if v.causality == "input"]
    return [(n, n + "_dot") for n in names if n + "_dot" in names]


# The roll models' passenger off the symmetry plane: its vertical acceleration (W_f, MSDV) then
# has the linear term y_p phi'' (0 on the plane for the linear Roll3DOF).
OFF_PLANE = {"passenger.offset": 0.4}


def is_roll(model):
    return model.startswith("Roll")


def initialize(slave, model, enabled=True, parameters=None):
    """setupExperiment at 0, comfort.enabled, the roll models' passenger off the plane, the
    given parameters, then through initialization mode."""
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.setBoolean([slave.vr["comfort.enabled"]], [enabled])
    slave.set(**(OFF_PLANE if is_roll(model) else {}))
    slave.set(**(parameters or {}))
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()


@contextlib.contextmanager
def started(model, enabled=True, name="instance", parameters=None):
    """An initialized instance of `model`, closed when the block ends."""
    slave = Slave(model, instance_name=name)
    try:
        initialize(slave, model, enabled, parameters)
        yield slave
    finally:
        slave.close()


def scale(model):
    """Road amplitude: heights in m, transverse slopes in rad (the kinked road is ~1-5 cm)."""
    return 2.0 if is_roll(model) else 1.0


def drive(slave, dt, k0, k1, names, record=None):
    """Steps k0..k1-1 along the piecewise-linear kinked road on every road input (the rear a
    little later than the front), returning `names` at the end; `record` names are sampled at
    every communication point into a list."""
    model, inputs, samples = slave.md.coSimulation.modelIdentifier, road_inputs(slave), []

    def road(j, t):
        return scale(model) * kinked(max(t - 0.05 * j, 0.0))

    for k in range(k0, k1):
        t0, t1 = k * dt, (k + 1) * dt
        for j, (h, rate) in enumerate(inputs):
            h0, h1 = road(j, t0), road(j, t1)
            slave.set_named({h: h0, rate: (h1 - h0) / dt})
        if record:
            samples.append(slave.get(*record))
        slave.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=dt)
    for j, (h, _) in enumerate(inputs):
        slave.set_named({h: road(j, k1 * dt)})
    if record:
        samples.append(slave.get(*record))
    return np.array(slave.get(*names)), np.array(samples)


def statistics(model, dt, steps, enabled=True, parameters=None):
    """(comfort output names, their values) after `steps` steps of `dt` on the kinked road from
    a fresh instance."""
    with started(model, enabled, parameters=parameters) as slave:
        names = comfort_outputs(slave)
        values, _ = drive(slave, dt, 0, steps, names)
    return names, values


@pytest.mark.parametrize("model", model_identifiers())
def test_every_vehicle_has_comfort_outputs(model):
    with contextlib.closing(Slave(model)) as slave:
        names = comfort_outputs(slave)
        assert "gravity" in slave.vr and "comfort.enabled" in slave.vr
    assert any(n.endswith("a_w_rms") for n in names)
    assert any(n.endswith("crest_factor") for n in names)
    assert any(n.endswith("msdv") for n in names)


@pytest.mark.parametrize("model", model_identifiers())
def test_continued_run_equals_uninterrupted(model):
    """Get, serialize and restore the FMU state (in another instance that ran elsewhere) mid-run:
    the continued run equals the uninterrupted one bit for bit, every comfort output included;
    the statistics of the motion are not 0."""
    dt, half = 1e-3, 300
    with started(model) as slave:
        names = comfort_outputs(slave)
        drive(slave, dt, 0, half, names)
        blob = slave.fmu.serializeFMUstate(slave.fmu.getFMUstate())
        expected, _ = drive(slave, dt, half, 2 * half, names)
    with started(model, name="other") as other:
        drive(other, dt, 0, 7, names)
        other.fmu.setFMUstate(other.fmu.deSerializeFMUstate(blob))
        again, _ = drive(other, dt, half, 2 * half, names)
    assert np.array_equal(again, expected)
    motion = [v for n, v in zip(names, expected) if n.endswith(("_rms", "vdv", "msdv"))]
    assert np.all(np.array(motion) > 0), dict(zip(names, expected))


@pytest.mark.parametrize("model", model_identifiers())
def test_disabled_outputs_are_zero(model):
    _, values = statistics(model, 1e-3, 100, enabled=False)
    assert np.all(values == 0)


def static_loads(model, p):
    """The static tire loads written independently of the crate: the masses on each tire times g
    (half cars: the sprung mass split by the lever rule, Eq. 26.78)."""
    g = p["gravity"]
    if model == "QuarterCar1DOF":
        return {"tire": p["sprung_mass"] * g}
    if model == "QuarterCar2DOF":
        return {"tire": (p["sprung_mass"] + p["unsprung_mass"]) * g}
    if model == "QuarterCar3DOF":
        return {"tire": (p["sprung_mass"] + p["frame_mass"] + p["unsprung_mass"]) * g}
    if model == "QuarterCarAbsorber":
        return {"tire": (p["sprung_mass"] + p["absorber_mass"] + p["unsprung_mass"]) * g}
    if model == "QuarterCarTire":
        rings = p["tire.ring_count"] * p["tire.ring_mass"]
        return {"tire": (p["sprung_mass"] + p["unsprung_mass"] + rings) * g}
    a, b = p["front.axle_distance"], p["rear.axle_distance"]
    front, rear = p["sprung_mass"] * b / (a + b), p["sprung_mass"] * a / (a + b)
    if model == "HalfCarPitch4DOF":
        front, rear = front + p["front.unsprung_mass"], rear + p["rear.unsprung_mass"]
    return {"tire.front": front * g, "tire.rear": rear * g}


LOADED = ["QuarterCar1DOF", "QuarterCar2DOF", "QuarterCar3DOF", "QuarterCarAbsorber",
          "QuarterCarTire", "HalfCarPitch2DOF", "HalfCarPitch4DOF"]


@pytest.mark.parametrize("model", LOADED)
def test_tire_load_figures(model):
    """On the kinked road at 1 ms steps, g = 9.5 (away from the default): force_rms_ratio =
    force_rms / static load, lift_off_margin = load_min / static load (round-off); load_min is
    the static load plus the smallest tire force: at most the smallest sampled one (exact
    minimum between samples, round-off) and at most 2 % of the force range below it (the
    samples are 1 ms apart on a road kinked every 10 ms); force_rms agrees with the trapezoidal
    r.m.s. of the samples within 1 %."""
    gravity = 9.5
    with started(model, parameters={"gravity": gravity}) as slave:
        p = {v.name: float(v.start) for v in slave.md.modelVariables
             if v.causality == "parameter" and v.type in ("Real", "Integer")}
        p["gravity"] = gravity
        loads = static_loads(model, p)
        names = [f"{t}.{f}" for t in loads for f in
                 ("force_rms", "force_rms_ratio", "load_min", "lift_off_margin")]
        forces = [f"{t}.force" for t in loads]
        values, samples = drive(slave, 1e-3, 0, 1000, names, record=forces)
    got = dict(zip(names, values))
    for j, (tire, load) in enumerate(loads.items()):
        f = samples[:, j]
        rms, ratio = got[f"{tire}.force_rms"], got[f"{tire}.force_rms_ratio"]
        low, margin = got[f"{tire}.load_min"], got[f"{tire}.lift_off_margin"]
        assert ratio == pytest.approx(rms / load, rel=1e-12)
        assert margin == pytest.approx(low / load, rel=1e-12)
        assert low <= load + f.min() + 1e-9 * load
        assert low >= load + f.min() - 0.02 * (f.max() - f.min())
        trapezoid = np.sqrt(np.trapezoid(f**2, dx=1e-3) / 1.0)
        assert rms == pytest.approx(trapezoid, rel=1e-2)
        assert 0 < margin < 1


@pytest.mark.parametrize("model", model_identifiers())
def test_crest_factor_against_the_sampled_peak(model):
    """crest_factor * a_w_rms is the peak |a_w|: at least the largest sampled |a_w| (the exact
    or tracked maximum between samples; 1e-6 for the integrated models' tolerance) and within
    2 % of it (samples 1 ms apart)."""
    with started(model) as slave:
        prefixes = sorted({n.rsplit(".", 1)[0] for n in comfort_outputs(slave)
                           if n.endswith(".crest_factor")})
        names = [f"{p}.{f}" for p in prefixes for f in ("crest_factor", "a_w_rms")]
        values, samples = drive(slave, 1e-3, 0, 1000, names,
                                record=[f"{p}.a_w" for p in prefixes])
    got = dict(zip(names, values))
    slack = 1e-6 if model in INTEGRATED else 1e-9
    for j, prefix in enumerate(prefixes):
        peak = got[f"{prefix}.crest_factor"] * got[f"{prefix}.a_w_rms"]
        sampled = np.abs(samples[:, j]).max()
        assert sampled > 0, prefix
        assert peak >= sampled * (1 - slack), prefix
        assert peak <= sampled * 1.02, prefix


def wf(f):
    """|W_f| of ISO 2631-1 Annex A (Table A.2), written independently of the crate: band limit
    (high pass 0.08 Hz, low pass 0.63 Hz, Q = 1/sqrt 2), a-v transition (f4 = 0.25 Hz,
    Q4 = 0.86, no f3) and upward step (f5 = 0.0625 Hz, Q5 = 0.80, f6 = 0.1 Hz, Q6 = 0.80)."""
    s = 2j * np.pi * np.asarray(f, dtype=float)
    w = lambda hz: 2 * np.pi * hz  # noqa: E731
    q1 = 1 / np.sqrt(2)
    w1, w2, w4, w5, w6 = w(0.08), w(0.63), w(0.25), w(0.0625), w(0.1)
    high = s**2 / (s**2 + w1 / q1 * s + w1**2)
    low = w2**2 / (s**2 + w2 / q1 * s + w2**2)
    transition = w4**2 / (s**2 + w4 / 0.86 * s + w4**2)
    step = (s**2 + w5 / 0.80 * s + w5**2) / (s**2 + w6 / 0.80 * s + w6**2)
    return np.abs(high * low * transition * step)


def test_wf_formula_matches_the_table():
    """The W_f formula against ISO 2631-1 Table 3 (W_f column) at four nominal one-third-octave
    frequencies (0.5 %, the table's three digits)."""
    bands = {0.1: 0.695, 0.16: 1.006, 0.2: 0.992, 0.4: 0.384}
    for f, tabulated in bands.items():
        assert wf(f) == pytest.approx(tabulated, rel=5e-3), f


@pytest.mark.parametrize("f", [0.2, 0.5])
def test_msdv_of_a_sine(f):
    """QuarterCar1DOF on h = A sin(2 pi f t) at steps of 0.01 s (linear in between: at these
    frequencies the interpolant's aliases at f + k/dt are below 1e-8 of the main term after
    the car and W_f, whose low pass falls as f^-4 from 0.63 Hz): MSDV^2 accumulated over
    [200, 300] s equals |W_f H_a|^2 A'^2 / 2 * 100 s, with A' = A sinc^2(f dt) the main
    harmonic of the interpolant and H_a = s^2 (c s + K)/(m s^2 + c s + K) (Eq. 26.7). The start
    transient decays with W_f's slowest pole (0.0625 Hz, Q 0.8: e^-0.25 t) to 1e-20 by 200 s.
    Tolerance 1e-6: the aliases and round-off of 30 000 exact steps."""
    amplitude, dt, t0, t1 = 0.05, 1e-2, 200, 300
    mass, stiffness, damping = 400.0, 30000.0, 1500.0
    s = 2j * np.pi * f
    h_a = s**2 * (damping * s + stiffness) / (mass * s**2 + damping * s + stiffness)
    main = amplitude * np.sinc(f * dt) ** 2
    expected = (wf(f) * np.abs(h_a) * main) ** 2 / 2 * (t1 - t0)
    with started("QuarterCar1DOF", parameters={
            "sprung_mass": mass, "spring_stiffness": stiffness,
            "damping_coefficient": damping}) as slave:
        def run(k0, k1):
            for k in range(k0, k1):
                h0 = amplitude * np.sin(2 * np.pi * f * k * dt)
                h1 = amplitude * np.sin(2 * np.pi * f * (k + 1) * dt)
                slave.set_named({"road.h": h0, "road.h_dot": (h1 - h0) / dt})
                slave.fmu.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
            return slave.get("comfort.body.msdv")[0]

        first = run(0, round(t0 / dt))
        second = run(round(t0 / dt), round(t1 / dt))
    assert second**2 - first**2 == pytest.approx(expected, rel=1e-6)


@pytest.mark.parametrize("model", sorted(INTEGRATED))
def test_integrated_statistics_step_size_independent(model):
    """Roll1DOF and Roll3DOF (default: the ODE path, filters and accumulators integrated with
    the model): the statistics at t = 1 s for steps 1e-3 and 1e-2 s on the road linear between
    the 1e-2 s knots agree within the integration tolerance (rtol 1e-8 by default; 1e-6
    relative as for the models' own outputs, 1e-5 for the tracked maxima, whose kinks the step
    control resolves to the tolerance only; 1e-3 for the largest suspension travel, whose
    turning points the integrated tracker (src/comfort/ode.rs, tau_c = 10 ms) follows with a lag
    that depends on where the integrator's steps fall: seen 3e-6 to 1.3e-4 between these two
    steps, a known limit of the tracker)."""
    (names, fine), (_, coarse) = (statistics(model, dt, round(1.0 / dt)) for dt in [1e-3, 1e-2])
    for name, a, b in zip(names, fine, coarse):
        tracked = name.endswith(("mtvv", "crest_factor"))
        tolerance = 1e-3 if "travel_max" in name else 1e-5 if tracked else 1e-6
        assert b == pytest.approx(a, rel=tolerance, abs=1e-12), name


# Roll3DOF with both unsprung roll inertias positive: the exact linear path (Eq. 26.127).
LINEAR_ROLL = {"front.unsprung_roll_inertia": 40.0, "rear.unsprung_roll_inertia": 35.0}
EXACT = [(m, {}) for m in model_identifiers() if m not in INTEGRATED] + [("Roll3DOF", LINEAR_ROLL)]


@pytest.mark.parametrize("model,parameters", EXACT, ids=[m for m, p in EXACT[:-1]] + ["Roll3DOF-linear"])
def test_exact_statistics_step_size_independent(model, parameters):
    """The linear models: every comfort output at t = 1 s for steps 1e-4, 1e-3 and 1e-2 s on the
    road linear between 1e-2 s knots (front and rear alike) agree to 1e-9 relative (issue 10):
    exact over each step up to round-off (10 000 steps) and the located maxima (Newton)."""
    (names, reference), *others = (statistics(model, dt, round(1.0 / dt), parameters=parameters)
                                   for dt in [1e-4, 1e-3, 1e-2])
    for _, other in others:
        for name, a, b in zip(names, reference, other):
            assert b == pytest.approx(a, rel=1e-9, abs=1e-12), name


@pytest.mark.parametrize("model", ["QuarterCar3DOF", "HalfCarPitch4DOF", "Roll1DOF", "Roll3DOF"])
def test_reset_clears_the_accumulators(model):
    """fmi2Reset after a run, then the same initialization and road: the comfort outputs equal
    those of a fresh instance bit for bit (filters and accumulators start over)."""
    dt, steps = 1e-3, 200
    names, expected = statistics(model, dt, steps)
    with started(model, name="reused") as slave:
        drive(slave, dt, 0, 150, names)
        slave.fmu.reset()
        initialize(slave, model)
        again, _ = drive(slave, dt, 0, steps, names)
    assert np.array_equal(again, expected)


@pytest.mark.parametrize("model", ["QuarterCar2DOF", "HalfCarPitch2DOF", "HalfCarPitch4DOF"])
def test_travel_maxima_against_the_sampled_deflection(model):
    """suspension[.axle].travel_max_jounce / _rebound are the largest deflection either way,
    located on the exact solution: at least the largest sampled value and within 1e-3 relative
    of it (samples 0.1 ms apart along a road that bends every 10 ms)."""
    axles = ["suspension"] if model.startswith("Quarter") else ["suspension.front", "suspension.rear"]
    with started(model) as slave:
        names = [f"{a}.travel_max_{w}" for a in axles for w in ("jounce", "rebound")]
        values, samples = drive(slave, 1e-4, 0, 10_000, names,
                                record=[f"{a}.deflection" for a in axles])
    got = dict(zip(names, values))
    for j, axle in enumerate(axles):
        for way, sampled in (("jounce", samples[:, j].max()), ("rebound", -samples[:, j].min())):
            located = got[f"{axle}.travel_max_{way}"]
            assert sampled > 0, (axle, way)
            assert located >= sampled * (1 - 1e-12), (axle, way, located, sampled)
            assert located <= sampled * (1 + 1e-3), (axle, way, located, sampled)
