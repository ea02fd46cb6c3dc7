"""Every bad call returns fmi2Error, logs a message naming the function, leaves the instance
in the Error state from which fmi2Reset recovers; the process survives. Raw ctypes calls
(fmpy has set the argtypes on the dll's functions) so the status itself is checked."""
import ctypes
import math

import pytest
from fmpy.fmi2 import fmi2CoSimulation, fmi2ModelExchange

from conftest import LogRecorder, RecordingSlave, model_identifiers
from fmu_info import Info

ERROR = 3
U, D, I = ctypes.c_uint, ctypes.c_double, ctypes.c_int


def arr(ctype, *values):
    return (ctype * len(values))(*values)


def first_real(info, causality, **attrs):
    for v in info.variables:
        if v.causality == causality and v.type == "Real" and all(
                getattr(v, k) == x for k, x in attrs.items()):
            return v
    return None


def cases(info):
    """(name, phase, function, args builder) with args built from the component c."""
    param = first_real(info, "parameter")
    calc = first_real(info, "calculatedParameter")
    calc_out = first_real(info, "output", initial="calculated")
    out = info.by_name[info.outputs[0]]
    inp = info.by_name[info.heights[0]]
    with_min = next(v for v in info.variables if v.causality == "parameter" and v.min is not None)
    vr = lambda v: arr(U, v.valueReference)  # noqa: E731
    one = arr(D, 1.0)
    c_list = [
        ("vr NULL", "init", "fmi2GetReal", lambda c: (c, None, 1, arr(D, 0.0))),
        ("value NULL get", "init", "fmi2GetReal", lambda c: (c, vr(out), 1, None)),
        ("value NULL set", "init", "fmi2SetReal", lambda c: (c, vr(inp), 1, None)),
        ("FMUstate NULL set", "init", "fmi2SetFMUstate", lambda c: (c, None)),
        ("FMUstate NULL get", "init", "fmi2GetFMUstate", lambda c: (c, None)),
        ("unknown vr", "init", "fmi2GetReal", lambda c: (c, arr(U, 987654), 1, arr(D, 0.0))),
        ("getInteger on Real", "init", "fmi2GetInteger", lambda c: (c, vr(out), 1, arr(I, 0))),
        ("fixed parameter after init", "init", "fmi2SetReal", lambda c: (c, vr(param), 1, one)),
        ("calculated parameter before init", "inst", "fmi2SetReal", lambda c: (c, vr(calc), 1, one)),
        ("calculated parameter after init", "init", "fmi2SetReal", lambda c: (c, vr(calc), 1, one)),
        ("calculated output before init", "inst", "fmi2SetReal", lambda c: (c, vr(calc_out), 1, one)),
        ("output after init", "init", "fmi2SetReal", lambda c: (c, vr(out), 1, one)),
        ("NaN input", "init", "fmi2SetReal", lambda c: (c, vr(inp), 1, arr(D, math.nan))),
        ("Inf input", "init", "fmi2SetReal", lambda c: (c, vr(inp), 1, arr(D, math.inf))),
        ("below min", "inst", "fmi2SetReal",
         lambda c: (c, vr(with_min), 1, arr(D, float(with_min.min) - 1.0))),
        ("zero step", "init", "fmi2DoStep", lambda c: (c, 0.0, 0.0, 1)),
        ("negative step", "init", "fmi2DoStep", lambda c: (c, 0.0, -1e-3, 1)),
        ("NaN step", "init", "fmi2DoStep", lambda c: (c, 0.0, math.nan, 1)),
        ("wrong communication point", "init", "fmi2DoStep", lambda c: (c, 0.5, 1e-3, 1)),
        ("past stopTime", "stop", "fmi2DoStep", lambda c: (c, 0.0, 0.02, 1)),
        ("doStep before init", "inst", "fmi2DoStep", lambda c: (c, 0.0, 1e-3, 1)),
        ("setupExperiment after init", "init", "fmi2SetupExperiment",
         lambda c: (c, 0, 0.0, 0.0, 0, 0.0)),
        ("exitInitializationMode twice", "init", "fmi2ExitInitializationMode", lambda c: (c,)),
        ("getReal when instantiated", "inst", "fmi2GetReal",
         lambda c: (c, vr(out), 1, arr(D, 0.0))),
        ("terminate twice", "terminated", "fmi2Terminate", lambda c: (c,)),
        ("unknown log category", "inst", "fmi2SetDebugLogging",
         lambda c: (c, 1, 1, arr(ctypes.c_char_p, b"noSuchCategory"))),
        ("cancelStep", "init", "fmi2CancelStep", lambda c: (c,)),
    ]
    return c_list


def bring_to(slave, phase):
    if phase == "inst":
        return
    slave.fmu.setupExperiment(startTime=0.0, stopTime=0.01 if phase == "stop" else None)
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()
    if phase == "terminated":
        slave.fmu.terminate()


CASES = [(m, name) for m in model_identifiers() for name, *_ in cases(Info(m))]


@pytest.mark.parametrize("model_identifier,case", CASES)
def test_bad_call_returns_error_and_reset_recovers(model_identifier, case):
    info = Info(model_identifier)
    _, phase, function, args = next(x for x in cases(info) if x[0] == case)
    slave = RecordingSlave(model_identifier)
    try:
        bring_to(slave, phase)
        slave.log.clear()
        status = getattr(slave.fmu.dll, function)(*args(slave.fmu.component))
        assert status == ERROR, (case, status)
        assert any(function in m for m in slave.log.errors()), slave.log.messages
        # Error state (FMI 2.0 section 4.2.4): fmi2DoStep is refused until fmi2Reset.
        assert slave.fmu.dll.fmi2DoStep(slave.fmu.component, slave.time, 1e-3, 1) == ERROR
        assert slave.fmu.dll.fmi2Reset(slave.fmu.component) == 0
        slave.initialize()
        slave.step(1e-3)
    finally:
        slave.close()


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_round_off_in_communication_point_is_accepted(model_identifier):
    slave = RecordingSlave(model_identifier).initialize()
    try:
        dll, c = slave.fmu.dll, slave.fmu.component
        assert dll.fmi2DoStep(c, 0.0, 1e-3, 1) == 0
        assert dll.fmi2DoStep(c, 1e-3 + 1e-15, 1e-3, 1) == 0
        assert slave.log.errors() == []
    finally:
        slave.close()


def instantiate(slave, name, fmu_type, guid, log):
    return slave.fmu.dll.fmi2Instantiate(name, fmu_type, guid, b"", ctypes.byref(log.callbacks),
                                         0, 0)


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_bad_instantiation_returns_null(model_identifier):
    slave = RecordingSlave(model_identifier)
    try:
        guid = slave.md.guid.encode()
        for name, kind, g in [(b"x", fmi2CoSimulation, b"{not-the-guid}"),
                              (b"x", fmi2ModelExchange, guid), (b"", fmi2CoSimulation, guid)]:
            log = LogRecorder()
            assert instantiate(slave, name, kind, g, log) is None
            assert any("fmi2Instantiate" in m for m in log.errors()), log.messages
        slave.fmu.dll.fmi2FreeInstance(None)  # a no-op
        slave.initialize()
        slave.step(1e-3)
    finally:
        slave.close()
