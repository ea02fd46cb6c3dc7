"""One co-simulation: RoadProfile -> vehicle FMU, stepped with fmpy's FMU2Slave.

Every vehicle input is connected to the RoadProfile output of the same name (as the SSP systems
of `target/ssp/` connect them): at each communication point the road's outputs are read and set
on the vehicle, then both FMUs step over [t, t + dt]. The vehicle sees each road input as the
line h(t) + h_dot(t)(tau - t) over the step (README, "Road-input semantics").
"""
import shutil
import tempfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

from .figures import figures, recorded_outputs

ROAD = "RoadProfile"


class FmuError(RuntimeError):
    """An FMI call failed; the message carries what the FMU logged."""


class _Log:
    """fmi2CallbackFunctions whose logger keeps the messages of status >= fmi2Error."""

    def __init__(self):
        self.errors = []

        def log(_env, _name, status, _category, message):
            if status >= 3:
                self.errors.append(message.decode("utf-8", "replace").replace("%%", "%"))

        self._logger = fmi2CallbackLoggerTYPE(log)  # keep a reference against GC
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger


class Instance:
    """One FMU instance with its variables by name; FMI failures raise FmuError."""

    def __init__(self, path, name):
        self.name = name
        self.md = read_model_description(path)
        self.var = {v.name: v for v in self.md.modelVariables}
        self._tmp = tempfile.mkdtemp(prefix=f"ride_studies_{name}_")
        self.log = _Log()
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(path, self._tmp),
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate(callbacks=self.log.callbacks)

    def call(self, what, function, *args, **kwargs):
        try:
            return function(*args, **kwargs)
        except Exception as error:
            logged = "; ".join(self.log.errors) or str(error)
            raise FmuError(f"{self.name}: {what}: {logged}") from None

    def vrs(self, names):
        return [self.var[n].valueReference for n in names]

    def set(self, name, value):
        """Sets one variable by name, with the FMI type of its declaration."""
        if name not in self.var:
            raise FmuError(f"{self.name}: no variable named '{name}'")
        var = self.var[name]
        vr = [var.valueReference]
        setter = {"Real": (self.fmu.setReal, float), "Integer": (self.fmu.setInteger, int),
                  "Enumeration": (self.fmu.setInteger, int),
                  "Boolean": (self.fmu.setBoolean, _boolean),
                  "String": (self.fmu.setString, str)}[var.type]
        self.call(f"setting {name} = {value!r}", setter[0], vr, [setter[1](value)])

    def get_real(self, name):
        return self.call(f"reading {name}", self.fmu.getReal, self.vrs([name]))[0]

    def close(self):
        for step in (self.fmu.terminate, self.fmu.freeInstance):
            try:
                step()
            except Exception:
                pass
        shutil.rmtree(self._tmp, ignore_errors=True)


def _boolean(value):
    if isinstance(value, str):
        if value.lower() not in ("true", "false", "1", "0"):
            raise ValueError(f"'{value}' is not a Boolean")
        return value.lower() in ("true", "1")
    return bool(value)


# Road geometry taken from the vehicle when the study does not set it: the road's parameter is
# set to the vehicle's (calculated) parameter of the same meaning.
GEOMETRY = {"wheelbase": "wheelbase", "track_width": "front.track"}


def cosimulate(vehicle_path, road_path, vehicle_values, road_values, duration, step, settle):
    """Runs one co-simulation and returns its figures (see figures.py); arguments as simulate."""
    return simulate(vehicle_path, road_path, vehicle_values, road_values, duration, step, settle)[0]


def simulate(vehicle_path, road_path, vehicle_values, road_values, duration, step, settle):
    """Runs one co-simulation; returns (figures, {output name: evaluated time series}).

    vehicle_values, road_values: {variable name: start value} set before initialization.
    The first `settle` seconds (the response to the road's initial height from a car at rest)
    are simulated but not evaluated; the figures are over the following `duration` seconds.
    """
    vehicle = road = None
    try:
        vehicle = Instance(vehicle_path, "vehicle")
        road = Instance(road_path, "road")
        stop = settle + duration
        _initialize(vehicle, vehicle_values, stop)
        geometry = {r: vehicle.get_real(v) for r, v in GEOMETRY.items()
                    if r not in road_values and v in vehicle.var}
        _initialize(road, {**geometry, **road_values}, stop)
        inputs = [v.name for v in vehicle.md.modelVariables if v.causality == "input"]
        missing = [n for n in inputs if road.var.get(n) is None or road.var[n].causality != "output"]
        if missing:
            raise FmuError(f"RoadProfile has no output for the vehicle inputs {missing}")
        outputs = recorded_outputs(vehicle.md)
        series = _run(vehicle, road, inputs, outputs, stop, step)
        skip = int(round(settle / step))
        values = {n: series[skip:, i] for i, n in enumerate(outputs)}
        end = int(round(stop / step)) * step  # the last communication point
        return figures(vehicle.md, vehicle, values, settle=skip * step, duration=end - skip * step), values
    finally:
        for instance in (road, vehicle):
            if instance is not None:
                instance.close()


def _initialize(instance, values, stop):
    instance.call("fmi2SetupExperiment", instance.fmu.setupExperiment, startTime=0.0, stopTime=stop)
    for name, value in values.items():
        instance.set(name, value)
    instance.call("fmi2EnterInitializationMode", instance.fmu.enterInitializationMode)
    instance.call("fmi2ExitInitializationMode", instance.fmu.exitInitializationMode)


def _run(vehicle, road, inputs, outputs, stop, step):
    """Steps both FMUs to `stop`; returns the outputs at every communication point (rows)."""
    n_steps = int(round(stop / step))
    road_vr, input_vr, output_vr = road.vrs(inputs), vehicle.vrs(inputs), vehicle.vrs(outputs)
    series = np.empty((n_steps + 1, len(outputs)))
    get_road, set_vehicle, get_vehicle = road.fmu.getReal, vehicle.fmu.setReal, vehicle.fmu.getReal
    set_vehicle(input_vr, get_road(road_vr))
    series[0] = get_vehicle(output_vr)
    for k in range(n_steps):
        t = k * step  # no accumulated round-off in the communication points
        vehicle.call(f"fmi2DoStep at t = {t}", vehicle.fmu.doStep, t, step)
        road.call(f"fmi2DoStep at t = {t}", road.fmu.doStep, t, step)
        set_vehicle(input_vr, get_road(road_vr))
        series[k + 1] = get_vehicle(output_vr)
    return series
