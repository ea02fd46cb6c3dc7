"""Shared helpers for the fmpy-based tests: where the packaged FMUs are, and a small
co-simulation master written on fmpy's FMU2Slave (so tests can call every FMI function)."""
import pathlib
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


class Slave:
    """One instance of an FMU, with variables by name."""

    def __init__(self, model_identifier, instance_name="instance", directory=None):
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
        self.fmu.instantiate()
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
        return self.fmu.getReal([self.vr[n] for n in names])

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
