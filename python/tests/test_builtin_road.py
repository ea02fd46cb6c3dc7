"""The built-in road of the vehicle FMUs (road.source, docs/road.md): the README's fmpy snippet
runs with no input, equals RoadProfile -> QuarterCar2DOF at a fine step, the half car's rear
axle sees the front profile one wheelbase later, a restored FMU state continues bit for bit, bad
road parameters are refused with clear messages, and off it is the FMU as before."""
import re

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, RecordingSlave, fmu_path, run_readme_snippet

CLASS_C = {"road.source": 1, "road.random.class": 2}


def vehicle(model, integers=None, reals=None):
    s = RecordingSlave(model)
    s.fmu.setupExperiment(startTime=0.0)
    for name, value in (integers or {}).items():
        s.fmu.setInteger([s.vr[name]], [int(value)])
    if reals:
        s.set(**reals)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    return s


def test_readme_snippet_runs_without_input():
    text = run_readme_snippet("road.source")
    rms = float(re.search(r"r.m.s. body acceleration \[m/s2\]: ([0-9.e-]+)", text).group(1))
    # class C at 20 m/s under the Example 26.3 car: some tenths of a m/s^2 (0.1 ... 2)
    assert 0.1 < rms < 2.0, text


def test_off_by_default_the_inputs_drive():
    """road.source = 0: the FMU follows road.h as before (a held step of 1 cm moves the body)."""
    s = vehicle("QuarterCar2DOF")
    s.set(**{"road.h": 0.01})
    for _ in range(2000):
        s.step(1e-3)
    assert abs(s.get("body.z")[0] - 0.01) < 1e-3
    s.close()


def test_equals_road_profile_co_simulation_at_a_fine_step():
    """Built-in road at a 1 ms step against RoadProfile -> QuarterCar2DOF connected by a master
    at 0.05 ms (RoadProfile's exact h and V dh/dx as lines): same seed, same road; the
    difference is the reference's first-order hold error (the Rust test measures 3e-5 relative
    r.m.s.), tolerance 1e-3 of the r.m.s. over 0.2-1 s."""
    seed, speed = 7, 20.0
    car = vehicle("QuarterCar2DOF", {**CLASS_C, "road.random.seed": seed}, {"road.speed": speed})
    ref = vehicle("QuarterCar2DOF")
    road = RecordingSlave("RoadProfile")
    road.fmu.setupExperiment(startTime=0.0)
    road.fmu.setInteger([road.vr[n] for n in ("profile.kind", "random.class", "random.seed", "axle_count")],
                        [1, 2, seed, 1])
    road.set(**{"vehicle.speed": speed, "track_width": 1.5})
    road.fmu.enterInitializationMode()
    road.fmu.exitInitializationMode()
    fine, ratio, out = 5e-5, 20, []
    for step in range(1000):
        for _ in range(ratio):
            h, h_dot = road.get("road.h", "road.h_dot")
            ref.set(**{"road.h": h, "road.h_dot": h_dot})
            ref.step(fine)
            road.step(fine)
        car.step(fine * ratio)
        if step >= 200:
            h, h_dot = road.get("road.h", "road.h_dot")
            ref.set(**{"road.h": h, "road.h_dot": h_dot})
            out.append(car.get("body.a", "tire.force") + ref.get("body.a", "tire.force"))
    out = np.array(out)
    for k in range(2):
        a, b = out[:, k], out[:, 2 + k]
        assert np.sqrt(np.mean((a - b) ** 2) / np.mean(b ** 2)) < 1e-3
    for s in (car, ref, road):
        s.close()


def test_rear_axle_sees_the_front_profile_one_wheelbase_later():
    """HalfCarPitch4DOF on its built-in harmonic road (A = 1 cm, wavelength 3 m, 10 m/s) against
    the same car fed by hand at 0.05 ms with h_front = A sin(2 pi x/lambda) and h_rear the same
    one wheelbase a + b later in distance (with their exact rates): equal to 1e-3 of the
    r.m.s. pitch and heave; with the rear not delayed the pitch differs by far more."""
    amplitude, wavelength, speed = 0.01, 3.0, 10.0
    k = 2 * np.pi / wavelength
    car = vehicle("HalfCarPitch4DOF", {"road.source": 4},
                  {"road.speed": speed, "road.harmonic.wavelength": wavelength,
                   "road.harmonic.amplitude": amplitude})
    a, b = car.get("front.axle_distance", "rear.axle_distance")

    def run(delay):
        ref = vehicle("HalfCarPitch4DOF")
        fine, out = 5e-5, []
        for step in range(40000):
            x = speed * step * fine
            ref.set(**{"road.front.h": amplitude * np.sin(k * x),
                       "road.front.h_dot": amplitude * k * speed * np.cos(k * x),
                       "road.rear.h": amplitude * np.sin(k * (x - delay)),
                       "road.rear.h_dot": amplitude * k * speed * np.cos(k * (x - delay))})
            ref.step(fine)
            if step % 20 == 19:
                out.append(ref.get("body.pitch", "body.z"))
        ref.close()
        return np.array(out)

    built_in = []
    for _ in range(2000):
        car.step(1e-3)
        built_in.append(car.get("body.pitch", "body.z"))
    built_in = np.array(built_in)
    car.close()
    delayed, undelayed = run(a + b), run(0.0)
    rms = lambda v: np.sqrt(np.mean(v ** 2))
    for c in range(2):
        assert rms(built_in[:, c] - delayed[:, c]) < 1e-3 * rms(delayed[:, c])
    assert rms(built_in[:, 0] - undelayed[:, 0]) > 0.1 * rms(delayed[:, 0])


def test_restored_state_continues_bit_for_bit():
    s = vehicle("HalfCarPitch4DOF", CLASS_C)
    for _ in range(500):
        s.step(1e-3)
    state = s.fmu.serializeFMUstate(s.fmu.getFMUstate())
    t0 = s.time
    first = []
    for _ in range(300):
        s.step(1e-3)
        first.append(s.get("body.a", "seat.a"))
    s.fmu.setFMUstate(s.fmu.deSerializeFMUstate(state))
    s.time = t0
    again = []
    for _ in range(300):
        s.step(1e-3)
        again.append(s.get("body.a", "seat.a"))
    assert np.array_equal(np.array(first), np.array(again))
    assert np.abs(np.array(first)).max() > 0.0
    s.close()


@pytest.mark.parametrize("integers,reals,expected", [
    ({"road.source": 1}, {"road.random.band_low": 0.0}, "road.random"),
    ({"road.source": 2}, {"road.bump.length": 0.0}, "road.bump.length"),
    ({"road.source": 5}, {}, "road.measured.file"),
    ({"road.source": 1, "road.random.class": 0, "road.random.class_level": 0}, {}, "Lower bound"),
])
def test_bad_road_parameters_are_refused(integers, reals, expected):
    s = RecordingSlave("QuarterCar2DOF")
    s.fmu.setupExperiment(startTime=0.0)
    for name, value in integers.items():
        s.fmu.setInteger([s.vr[name]], [value])
    if reals:
        s.set(**reals)
    with pytest.raises(Exception):
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
    assert any(expected in m for m in s.log.errors()), s.log.messages
    s.fmu.freeInstance()


VEHICLES = ("QuarterCar1DOF", "QuarterCar2DOF", "QuarterCar3DOF", "QuarterCarAbsorber",
            "QuarterCarTire", "HalfCarPitch2DOF", "HalfCarPitch4DOF", "Roll1DOF", "Roll3DOF")


def measured_run(model, name, steps=400):
    """The vehicle on the measured profile `name` (road.source = 5) at 20 m/s for 0.8 s: the
    first Real output (body.z or body.roll) at every step."""
    s = RecordingSlave(model)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["road.source"]], [5])
    s.fmu.setString([s.vr["road.measured.file"]], [name])
    s.set(**{"road.speed": 20.0})
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    first = next(v.name for v in s.md.modelVariables if v.causality == "output" and v.type == "Real")
    out = []
    for _ in range(steps):
        s.step(2e-3)
        out.append(s.get(first)[0])
    s.close()
    return np.array(out)


@pytest.mark.parametrize("model", VEHICLES)
def test_measured_profile_by_name_is_the_one_shipped_in_resources(model):
    """road.measured.file = "example_profile.csv" (relative): every vehicle FMU ships RoadProfile's
    example profile in its resources/ and reads it from there; the run is bit for bit the one
    with the absolute path of the same file, and the road moves the car."""
    by_name = measured_run(model, "example_profile.csv")
    absolute = ROOT / "fmus" / "RoadProfile" / "resources" / "example_profile.csv"
    assert np.array_equal(by_name, measured_run(model, str(absolute)))
    assert np.all(np.isfinite(by_name)) and np.max(np.abs(by_name)) > 1e-4, model


def test_a_missing_relative_profile_is_refused_naming_the_resources_folder():
    s = RecordingSlave("QuarterCar2DOF")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["road.source"]], [5])
    s.fmu.setString([s.vr["road.measured.file"]], ["no_such_profile.csv"])
    with pytest.raises(Exception):
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
    text = " ".join(s.log.errors())
    assert "no_such_profile.csv" in text and "resources" in text, s.log.messages
    s.fmu.freeInstance()


def test_every_vehicle_runs_on_its_built_in_road():
    for model in ("QuarterCar1DOF", "QuarterCar3DOF", "QuarterCarAbsorber", "QuarterCarTire",
                  "HalfCarPitch2DOF", "Roll1DOF", "Roll3DOF"):
        fmu_path(model)
        s = vehicle(model, CLASS_C)
        for _ in range(200):
            s.step(2e-3)
        outputs = [v.name for v in s.md.modelVariables if v.causality == "output" and v.type == "Real"]
        values = s.get(*outputs)
        assert all(np.isfinite(values)) and any(v != 0.0 for v in values), model
        s.close()
