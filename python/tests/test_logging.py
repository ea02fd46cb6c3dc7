"""Logging through the master's callback: the instance name and componentEnvironment the master
gave are passed back, errors always reach the master, the debug categories follow
loggingOn and fmi2SetDebugLogging."""
import ctypes

import pytest
from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

from conftest import Slave, model_identifiers
from fmu_info import Info


class Recorder:
    """Callbacks recording (environment, instance name, status, category, message)."""

    def __init__(self, environment):
        self.records = []

        def log(env, name, status, category, message):
            self.records.append((env, name.decode(), status, category.decode(), message.decode()))

        self._logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.componentEnvironment = environment

    def categories(self):
        return [r[3] for r in self.records]


def started(model_identifier, recorder, name):
    slave = Slave(model_identifier, instance_name=name, callbacks=recorder.callbacks)
    return slave.initialize()


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_errors_reach_the_master_with_its_name_and_environment(model_identifier):
    recorder = Recorder(environment=0x1234)
    slave = started(model_identifier, recorder, "car-42")
    try:
        slave.step(0.01)
        assert recorder.records == []  # loggingOn = false: a successful step logs nothing
        status = slave.fmu.dll.fmi2DoStep(slave.fmu.component, 5.0, 0.01, 1)  # wrong time
        assert status == 3
        env, name, status, category, message = recorder.records[-1]
        assert (env, name, status, category) == (0x1234, "car-42", 3, "logStatusError")
        assert "fmi2DoStep" in message and "does not match" in message
    finally:
        slave.fmu.freeInstance()


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_debug_categories_follow_set_debug_logging(model_identifier):
    recorder = Recorder(environment=None)
    slave = started(model_identifier, recorder, "debug")
    info = Info(model_identifier)
    vr = (ctypes.c_uint * 1)(slave.vr[info.outputs[0]])
    value = (ctypes.c_double * 1)()
    try:
        categories = (ctypes.c_char_p * 1)(b"logCalls")
        assert slave.fmu.dll.fmi2SetDebugLogging(slave.fmu.component, 1, 1, categories) == 0
        recorder.records.clear()
        assert slave.fmu.dll.fmi2GetReal(slave.fmu.component, vr, 1, value) == 0
        assert recorder.categories() == ["logCalls"]
        assert "fmi2GetReal" in recorder.records[0][4]
        # loggingOn = false for all categories: silence again
        assert slave.fmu.dll.fmi2SetDebugLogging(slave.fmu.component, 0, 0, None) == 0
        recorder.records.clear()
        assert slave.fmu.dll.fmi2GetReal(slave.fmu.component, vr, 1, value) == 0
        assert recorder.records == []
        # a category list that is NULL but announced non-empty is refused
        assert slave.fmu.dll.fmi2SetDebugLogging(slave.fmu.component, 1, 1, None) == 3
        assert recorder.categories()[-1] == "logStatusError"
    finally:
        slave.fmu.freeInstance()
