"""The shipped SSP systems (target/ssp/*.ssp): valid SSP 1.0 (fmpy's schema check), run in
libcosim (libcosimpy, CosimExecution.from_ssp_file) and in fmpy's SSP master, each equal to a
co-simulation of the same connected system written here on fmpy's FMU2Slave; and, for the
deterministic profiles, the chapter's results (Example 26.2 bump, Example 26.11 ramp, driven
with the exact road in test_bump / test_roll) within the co-simulation's hold error."""
import pathlib
import zipfile

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

import chapter
import test_bump
import test_roll
from conftest import Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
SSP_DIR = ROOT / "target" / "ssp"
SYSTEMS = {  # the outputs compared are the vehicle outputs each SSD declares (src/ssp)
    "RoadQuarterCar2DOF": ("QuarterCar2DOF", ["body.z", "body.a", "tire.force"], 0.6),
    "RoadHalfCarPitch4DOF": ("HalfCarPitch4DOF", ["body.z", "body.pitch", "seat.a"], 2.0),
    "RoadRoll3DOF": ("Roll3DOF", ["body.roll", "passenger.lateral_acceleration"], 1.5),
}


def ssp(name):
    path = SSP_DIR / f"{name}.ssp"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build.sh first")
    return str(path)


def bindings(name):
    """(component, connections, parameters) of the system, read back from its .ssd."""
    ssd = read_ssd(ssp(name))  # validates against the SSP 1.0 schema
    parameters = {}
    for component in ssd.system.elements:
        values = {}
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    values[p.name] = (p.type, p.value)
        parameters[component.name] = values
    connections = [(c.startElement, c.startConnector, c.endElement, c.endConnector)
                   for c in ssd.system.connections]
    return parameters, connections


def instance(model, name, parameters):
    s = Slave(model, instance_name=name)
    s.fmu.setupExperiment(startTime=0.0)
    for var, (kind, value) in parameters.items():
        vr = [s.vr[var]]
        if kind == "Real":
            s.fmu.setReal(vr, [float(value)])
        elif kind == "Integer":
            s.fmu.setInteger(vr, [int(value)])
        else:
            s.fmu.setBoolean(vr, [value == "true"])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    return s


def reference(name, dt, stop, outputs, initial_transfer=True, clock="libcosim"):
    """The connected system stepped here: at every communication point the vehicle's inputs
    are the road's outputs, then both step (a fixed-step Jacobi master, as libcosim's).
    `initial_transfer=False` starts the inputs at 0, as fmpy's SSP master does; clock "fmpy"
    forms the times as fmpy's SSP master does (t += dt, every step of size dt)."""
    parameters, connections = bindings(name)
    road = instance("RoadProfile", "road", parameters.get("road", {}))
    car = instance(SYSTEMS[name][0], "vehicle", parameters.get("vehicle", {}))
    pairs = [(road.vr[o], car.vr[i]) for _, o, _, i in connections]

    def transfer():
        values = road.fmu.getReal([a for a, _ in pairs])
        car.fmu.setReal([b for _, b in pairs], values)

    if initial_transfer:
        transfer()
    out = [car.get(*outputs)]
    # times as libcosim forms them: integer nanoseconds, converted to seconds at each point, so
    # the step is t_{k+1} - t_k in doubles (the distances then agree bit for bit, which matters
    # where a communication point falls on a kink of the road: the end of the bump)
    ns = int(round(dt * 1e9))
    t = 0.0
    for k in range(int(round(stop / dt))):
        if clock == "fmpy":
            t0, h = t, dt
            t += dt
        else:
            t0, h = k * ns / 1e9, (k + 1) * ns / 1e9 - k * ns / 1e9
        road.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=h)
        car.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=h)
        out.append(car.get(*outputs))  # sampled after the step, before the new inputs (libcosim)
        transfer()
    road.close()
    car.close()
    return np.array(out)


def libcosim(name, dt, stop, outputs):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)

    execution = CosimExecution.from_ssp_file(ssp(name), step_size=int(round(dt * 1e9)))
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    car = execution.slave_index_from_instance_name("vehicle")
    names = {v.name.decode(): v.reference for v in execution.slave_variables(car)}
    vrs = [names[o] for o in outputs]
    rows = []
    for _ in range(int(round(stop / dt))):
        assert execution.step(), f"libcosim step failed in {name}"
        rows.append(observer.last_real_values(car, vrs))
    return np.array(rows)


def test_packages_hold_the_ssd_and_the_fmus():
    for name, (model, _, _) in SYSTEMS.items():
        with zipfile.ZipFile(ssp(name)) as z:
            assert set(z.namelist()) == {"SystemStructure.ssd", "resources/RoadProfile.fmu",
                                         f"resources/{model}.fmu"}
        _, connections = bindings(name)
        assert connections and all(o == i for _, o, _, i in connections)


@pytest.mark.parametrize("name", SYSTEMS)
def test_libcosim_equals_the_reference_master(name):
    """libcosim's run of the package and the reference master agree to round-off (1e-9 of
    the largest value: the same FMUs see the same inputs at the same times)."""
    _, outputs, stop = SYSTEMS[name]
    dt = 1e-3
    cosim = libcosim(name, dt, stop, outputs)
    ref = reference(name, dt, stop, outputs)[1:]
    scale = np.max(np.abs(ref), axis=0)
    assert np.all(scale > 0)
    assert np.max(np.abs(cosim - ref) / scale) < 1e-9


@pytest.mark.parametrize("name", SYSTEMS)
def test_fmpy_ssp_master_equals_the_reference_master(name):
    """fmpy's SSP master on the package records the connectors: the road's outputs and the
    vehicle outputs the SSD declares as observed (the results a user of the SSP sees). They
    equal, to 1e-9 of the largest value (round-off), the reference master's run started and
    clocked as fmpy's master: the inputs at 0 (fmpy does no initial transfer) and the times
    accumulated t += dt. The clock matters: the bump ends (a kink, h_dot jumps from -31 m/s to
    0) exactly on the communication point 0.06 s, so a step whose summed distance falls a
    round-off short of the end holds the bump's slope for one step (1e-4 m in body.z, seen
    with libcosim's integer-nanosecond clock)."""
    _, outputs, stop = SYSTEMS[name]
    dt = 1e-3
    parameters, _ = bindings(name)
    from fmpy.ssp.ssd import Parameter, ParameterSet

    pset = ParameterSet(name="all")
    for component, values in parameters.items():
        for var, (kind, value) in values.items():
            p = Parameter(name=f"{component}.{var}")
            p.type, p.value = kind, (value == "true" if kind == "Boolean" else value)
            pset.parameters.append(p)
    result = simulate_ssp(ssp(name), stop_time=stop, step_size=dt, parameter_set=pset)
    ref = reference(name, dt, stop, outputs, initial_transfer=False, clock="fmpy")[1:]
    steps = int(round(stop / dt))
    # fmpy steps while t < stop with t accumulated: the step count or one more
    assert steps <= len(result) <= steps + 1, (len(result), steps)
    for j, o in enumerate(outputs):
        got = result[f"vehicle.{o}"][:steps]  # KeyError: not an observed connector
        scale = np.max(np.abs(ref[:, j]))
        assert scale > 0 and np.all(np.isfinite(got)), o
        assert np.max(np.abs(got - ref[:, j])) < 1e-9 * scale, o
    assert any(c.startswith("road.") for c in result.dtype.names)


def test_bump_system_matches_example_26_2_within_the_hold_error():
    """Co-simulated over the Example 26.2 bump, QuarterCar2DOF's body displacement converges to
    the exact-road solution (scipy, test_bump.reference) as the step shrinks: the road reaches
    the car as h(t_k) + h_dot(t_k)(t - t_k) over each step (first-order hold), an error of
    h''(V t) dt²/2 with |h''| = h0 (pi V / l)² = 9870 m/s². Bounds: 1 % of the peak at 0.1 ms,
    and at least a factor 3 smaller when the step halves (second order in dt)."""
    stop = 0.6
    errors = []
    for dt in (2e-4, 1e-4):
        z = libcosim("RoadQuarterCar2DOF", dt, stop, ["body.z"])[:, 0]
        times = (np.arange(len(z)) + 1) * dt
        exact = test_bump.reference(chapter.MODELS["QuarterCar2DOF"](), times)[:, 0]
        errors.append(np.max(np.abs(z - exact)) / np.max(np.abs(exact)))
    assert errors[1] < 0.01, errors
    assert errors[1] < errors[0] / 3, errors


def test_ramp_system_matches_example_26_11_within_the_hold_error():
    """Over the Example 26.11 ramp the road is piecewise linear, so the hold is exact except on
    the steps that contain one of its kinks (l/V, l_r/V, (l_r + l)/V are off the grid): there the
    slope alpha_t V / l_r = 0.26 rad/s is wrong for part of one step, an error in alpha of at most
    0.26 dt over dt. The roll angle must match the exact-input drive of test_roll (itself checked
    against scipy on Eq. 26.128) within 1e-5 of its peak times (dt / 1 ms)^2: the O(dt^2) of the
    four kink steps, whose size also depends on where each kink falls in its step (measured:
    4.2e-6 at 2 ms, 3.4e-6 at 1 ms)."""
    stop = 1.5
    for dt in (2e-3, 1e-3):
        phi = libcosim("RoadRoll3DOF", dt, stop, ["body.roll"])[:, 0]
        t, exact, _ = test_roll.simulate(dt=dt, stop=stop, tolerance=1e-10, model="Roll3DOF")
        on_grid = np.isin(np.round(t, 12), np.round((np.arange(len(phi)) + 1) * dt, 12))
        exact = exact[on_grid]
        error = np.max(np.abs(phi - exact)) / np.max(np.abs(exact))
        assert error < 1e-5 * (dt / 1e-3) ** 2, (dt, error)
