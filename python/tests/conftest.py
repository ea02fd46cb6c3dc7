"""Shared helpers for the fmpy-based tests: where the packaged FMUs are, and a small
co-simulation master written on fmpy's FMU2Slave (so tests can call every FMI function)."""
import contextlib
import io
import os
import pathlib
import re
import shutil
import tempfile

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"


def fmu_path(model_identifier):
    path = FMU_DIR / f"{model_identifier}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build.sh first")
    return str(path)


def all_fmus():
    paths = sorted(FMU_DIR.glob("*.fmu"))
    assert paths, f"no FMUs in {FMU_DIR}: run scripts/build.sh first"
    return [str(p) for p in paths]


def run_readme_snippet(marker):
    """Runs the README's first ```python block that contains `marker`, as written, from the
    repository root (its FMU paths are relative to it); returns what it printed."""
    readme = (ROOT / "README.md").read_text()
    snippet = next((b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if marker in b),
                   None)
    assert snippet is not None, f"no ```python block with {marker!r} in README.md"
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(snippet, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    return out.getvalue()


class Slave:
    """One instance of an FMU, with variables by name."""

    def __init__(self, model_identifier, instance_name="instance", directory=None, callbacks=None):
        self.path = fmu_path(model_identifier)
        self.md = read_model_description(self.path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.name: v for v in self.md.modelVariables}
        self._tmp = directory or tempfile.mkdtemp()
        self._owns_dir = directory is None
        unzipdir = extract(self.path, self._tmp)
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate(callbacks=callbacks)
        self.time = 0.0

    def initialize(self, start=0.0, parameters=None, stop=None):
        self.fmu.setupExperiment(startTime=start, stopTime=stop)
        if parameters:
            self.set(**parameters)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.time = start
        return self

    def set(self, **values):
        for name, value in values.items():
            self.fmu.setReal([self.vr[name]], [float(value)])

    def set_named(self, values):
        for name, value in values.items():
            self.fmu.setReal([self.vr[name]], [float(value)])

    def get(self, *names):
        """The outputs `names` in the order given: Reals with fmi2GetReal, Boolean flags (e.g.
        friction.sticking, tire.airborne) with fmi2GetBoolean, as 0.0 / 1.0."""
        kinds = [self.var[n].type for n in names]
        if "Boolean" not in kinds:
            return self.fmu.getReal([self.vr[n] for n in names])
        reals = iter(self.fmu.getReal([self.vr[n] for n, k in zip(names, kinds) if k != "Boolean"]))
        flags = iter(self.fmu.getBoolean([self.vr[n] for n, k in zip(names, kinds) if k == "Boolean"]))
        return [float(next(flags)) if k == "Boolean" else next(reals) for k in kinds]

    def step(self, dt):
        status = self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=dt)
        self.time += dt
        return status

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()
        if self._owns_dir:
            shutil.rmtree(self._tmp, ignore_errors=True)


# --- Additions for the generic and quarter-car tests (pytests branch) ---------------------------

from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE  # noqa: E402


# FMUs that, with their default parameters, are integrated by the error-controlled method
# (Roll1DOF: sin(phi) of Eq. 26.119; Roll3DOF: massless axles, Eq. 26.128) rather than stepped
# exactly: step-size independence holds to the integration tolerance (1e-8 by default), not to
# round-off. Mirrors INTEGRATED in tests/common/mod.rs.
INTEGRATED = {"Roll1DOF", "Roll3DOF"}


def step_independence(model_identifier):
    """Relative agreement expected between runs that differ only in the communication step."""
    return 1e-6 if model_identifier in INTEGRATED else 1e-10


# Not a vehicle: RoadProfile's input is the speed, not a road, and its outputs are no states;
# the generic vehicle tests drive arbitrary road signals into every input, so it has its own
# tests (test_road_profile.py: validation, profiles, FMU states, Strings, refusals).
SOURCES = {"RoadProfile"}


def model_identifiers():
    """modelIdentifier of every packaged vehicle FMU (file stem of target/fmu/*.fmu)."""
    return [pathlib.Path(p).stem for p in all_fmus() if pathlib.Path(p).stem not in SOURCES]


class LogRecorder:
    """fmi2CallbackFunctions whose logger records (status, category, message) tuples."""

    def __init__(self):
        self.messages = []

        def log(_env, _name, status, category, message):
            text = message.decode("utf-8", "replace").replace("%%", "%")
            self.messages.append((status, category.decode(), text))

        self._logger = fmi2CallbackLoggerTYPE(log)  # keep a reference against GC
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger

    def errors(self):
        return [m for s, _, m in self.messages if s >= 3]

    def clear(self):
        self.messages.clear()


class RecordingSlave(Slave):
    """A Slave whose FMU logs into `self.log` (a LogRecorder); same API otherwise."""

    def __init__(self, model_identifier, instance_name="instance", directory=None):
        self.log = LogRecorder()
        super().__init__(model_identifier, instance_name, directory, callbacks=self.log.callbacks)

    def initialization_errors(self):
        """Enters initialization mode, checks that fmi2ExitInitializationMode fails, frees the
        instance and returns the errors it logged, joined by spaces."""
        self.fmu.enterInitializationMode()
        with pytest.raises(Exception):
            self.fmu.exitInitializationMode()
        errors = " ".join(self.log.errors())
        self.fmu.freeInstance()
        return errors


def directional_derivatives(s, inputs):
    """(output name, input name, derivative, declared) for every Real output of Slave `s` and
    every name of `inputs`: fmi2GetDirectionalDerivative of the output with respect to the input
    and whether ModelStructure declares that dependency."""
    for out in s.md.outputs:
        if out.variable.type != "Real":
            continue  # fmi2GetDirectionalDerivative is defined for Real variables only
        declared = {d.name for d in (out.dependencies or [])}
        for name in inputs:
            d = s.fmu.getDirectionalDerivative([out.variable.valueReference], [s.vr[name]],
                                               [1.0])[0]
            yield out.variable.name, name, d, name in declared
