"""Input derivatives (order 1 used, order 2 warned), output derivatives (z' = v, v' = a,
z'' = a) and directional derivatives (= central differences; exactly 0 where ModelStructure
declares no dependency). Generic over every packaged FMU."""
import ctypes

import numpy as np
import pytest

import master
from conftest import INTEGRATED, Slave, model_identifiers
from fmu_info import Info
from test_fmu_state import drive

WARNING = 1


def slopes(info):
    return {h: 0.3 * (1 + j) for j, h in enumerate(info.heights)}


def run_with(model_identifier, use_derivative):
    info = Info(model_identifier)
    slave = Slave(model_identifier).initialize()
    try:
        for k in range(30):
            for h, r in slopes(info).items():
                if use_derivative:
                    slave.fmu.setRealInputDerivatives([slave.vr[h]], [1], [r])
                elif info.rate_of(h):
                    slave.set_named({info.rate_of(h): r})
            slave.step(1e-2)
        return np.array(slave.get(*info.outputs))
    finally:
        slave.close()


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_order_one_input_derivative_is_the_slope(model_identifier):
    # The same lines reach the FMU either way: identical results up to round-off (1e-13).
    if not Info(model_identifier).rates:
        pytest.skip("no rate inputs")
    a, b = run_with(model_identifier, True), run_with(model_identifier, False)
    assert np.allclose(a, b, rtol=1e-13, atol=0) and np.any(a != 0)


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_order_two_input_derivative_warns(model_identifier):
    info = Info(model_identifier)
    slave = Slave(model_identifier).initialize()
    try:
        vr = (ctypes.c_uint * 1)(slave.vr[info.heights[0]])
        status = slave.fmu.fmi2SetRealInputDerivatives(
            slave.fmu.component, vr, 1, (ctypes.c_int * 1)(2), (ctypes.c_double * 1)(5.0))
        assert status == WARNING
    finally:
        slave.close()


def moving(model_identifier):
    """An initialized slave mid-way over the kinked road, with road slopes set as rates."""
    info = Info(model_identifier)
    slave = Slave(model_identifier).initialize()
    drive(slave, info, 0, 22)
    return slave, info


def kinematic_triples(info):
    """(position, velocity, acceleration) output names: body.z, body.v, body.a, or angles
    named x, x_rate, x_acceleration (body.roll, body.roll_rate, body.roll_acceleration)."""
    names = set(info.outputs)
    linear = [(z, z[:-1] + "v", z[:-1] + "a") for z in info.outputs if z.endswith(".z")]
    angular = [(x, x + "_rate", x + "_acceleration") for x in info.outputs]
    return [t for t in linear + angular if {t[1], t[2]} <= names]


@pytest.mark.parametrize("model_identifier", model_identifiers())
@pytest.mark.parametrize("by_derivative", [False, True])
def test_output_derivatives_are_velocity_and_acceleration(model_identifier, by_derivative):
    slave, info = moving(model_identifier)
    try:
        if by_derivative:  # the slope from fmi2SetRealInputDerivatives instead of the rate
            for h in info.heights:
                slave.fmu.setRealInputDerivatives([slave.vr[h]], [1], [0.7])
        triples = kinematic_triples(info)
        assert triples
        # exact for linear and analytic models; integrated models without analytic output
        # derivatives use central differences along the flow (~1e-6, src/fmus/ode_slave.rs)
        rel = 1e-5 if model_identifier in INTEGRATED else 1e-12
        for z, v, a in triples:
            vz, av = slave.vr[z], slave.vr[v]
            dz, dv, ddz = slave.fmu.getRealOutputDerivatives([vz, av, vz], [1, 1, 2])
            vel, acc = slave.get(v, a)
            assert dz == pytest.approx(vel, rel=rel, abs=1e-15)
            assert dv == pytest.approx(acc, rel=rel, abs=1e-15)
            assert ddz == pytest.approx(acc, rel=rel, abs=1e-15)
    finally:
        slave.close()


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_directional_derivatives_match_finite_differences(model_identifier):
    # The outputs are linear in the inputs, so the central difference is exact but for
    # round-off: |y| eps / delta, about 1e-12 |y| here; tolerance 1e-9 relative.
    slave, info = moving(model_identifier)
    delta = 1e-3
    try:
        for inp in info.inputs:
            base = slave.get(inp)[0]
            slave.set_named({inp: base + delta})
            plus = np.array(slave.get(*info.outputs))
            slave.set_named({inp: base - delta})
            minus = np.array(slave.get(*info.outputs))
            slave.set_named({inp: base})
            scale = np.maximum(np.abs(plus), np.abs(minus))
            fd = (plus - minus) / (2 * delta)
            for k, out in enumerate(info.outputs):
                dd = slave.fmu.getDirectionalDerivative([slave.vr[out]], [slave.vr[inp]], [1.0])[0]
                if inp in info.dependencies(out):
                    assert abs(dd - fd[k]) <= 1e-9 * abs(dd) + 1e-12 * scale[k] / delta, (out, inp)
                else:
                    assert dd == 0.0 and abs(fd[k]) <= 1e-12 * scale[k] / delta, (out, inp, fd[k])
    finally:
        slave.close()
