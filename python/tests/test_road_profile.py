"""RoadProfile FMU through fmpy: validation, the profiles against their closed forms
(Eq. 26.19 bump, Eq. 26.125-26.126 ramp with errata, harmonic, the shipped CSV), the rear axle one
wheelbase behind, h_dot = V dh/dx against differences, output derivatives, independence of the
communication step, String parameters, FMU states and refusals."""
import math
import pathlib
import zipfile

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import RecordingSlave, fmu_path

KIND = {"flat": 0, "random": 1, "bump": 2, "ramp": 3, "harmonic": 4, "measured": 5}
ROOT = pathlib.Path(__file__).resolve().parents[2]


def road(parameters=None, integers=None, strings=None, booleans=None, start=0.0, stop=None):
    s = RecordingSlave("RoadProfile")
    s.fmu.setupExperiment(startTime=start, stopTime=stop)
    for name, value in (integers or {}).items():
        s.fmu.setInteger([s.vr[name]], [int(value)])
    for name, value in (booleans or {}).items():
        s.fmu.setBoolean([s.vr[name]], [bool(value)])
    for name, value in (strings or {}).items():
        s.fmu.setString([s.vr[name]], [value])
    if parameters:
        s.set(**{k: v for k, v in parameters.items()})
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    s.time = start
    return s


def drive(s, names, dt, steps):
    out = [s.get(*names)]
    for _ in range(steps):
        s.step(dt)
        out.append(s.get(*names))
    return np.array(out)


def test_validates_and_ships_the_example_profile():
    assert validate_fmu(fmu_path("RoadProfile")) == []
    with zipfile.ZipFile(fmu_path("RoadProfile")) as z:
        assert "resources/example_profile.csv" in z.namelist()


def test_bump_of_example_26_2_in_time():
    """Eq. 26.19 at 30 m/s: h = h0 sin(pi (Vt - x1)/l) on the bump, h_dot its exact derivative;
    the rear axle sees it wheelbase/V later. Round-off only (1e-12)."""
    s = road({"vehicle.speed": 30.0, "wheelbase": 2.5}, integers={"profile.kind": KIND["bump"]})
    names = ["road.front.left.h", "road.front.left.h_dot", "road.rear.right.h", "road.h"]
    dt = 1e-3
    data = drive(s, names, dt, 300)
    t = np.arange(301) * dt
    u = (30.0 * t - 3.0) / 0.3
    on = (u >= 0) & (u < 1)
    h = np.where(on, 0.1 * np.sin(np.pi * u), 0.0)
    h_dot = np.where(on, 0.1 * np.pi * 30.0 / 0.3 * np.cos(np.pi * u), 0.0)
    ur = (30.0 * t - 2.5 - 3.0) / 0.3
    rear = np.where((ur >= 0) & (ur < 1), 0.1 * np.sin(np.pi * ur), 0.0)
    # away from the ends, where round-off of t could put a sample on the other side
    inside = (np.abs(u) > 1e-6) & (np.abs(u - 1) > 1e-6) & (np.abs(ur) > 1e-6) & (np.abs(ur - 1) > 1e-6)
    assert np.max(np.abs(data[inside, 0] - h[inside])) < 1e-12
    assert np.max(np.abs(data[inside, 1] - h_dot[inside])) < 1e-9
    assert np.max(np.abs(data[inside, 2] - rear[inside])) < 1e-12
    assert np.array_equal(data[:, 3], data[:, 0])
    s.close()


def test_ramp_of_example_26_11():
    """Eq. 26.125 with errata: alpha_1 = alpha_t V t / l_r on the ramp, alpha_2 starts at l/V and
    ends at (l_r + l)/V; Eq. 26.126: alpha_dot = alpha_t V/l_r on the ramp, 0 after."""
    alpha_t, l_r, v, l = math.radians(5.0), 10.0, 30.0, 2.66
    s = road({"vehicle.speed": v, "wheelbase": l, "track_width": 1.4}, integers={"profile.kind": KIND["ramp"]})
    names = ["road.front.alpha", "road.front.alpha_dot", "road.rear.alpha", "road.rear.alpha_dot",
             "road.front.left.h", "road.front.right.h"]
    dt = 1e-3
    data = drive(s, names, dt, 600)
    t = np.arange(601) * dt
    a1 = alpha_t * np.clip(t * v / l_r, 0, 1)
    a2 = alpha_t * np.clip((t - l / v) * v / l_r, 0, 1)
    rate = lambda tt: np.where((tt > 1e-9) & (tt < l_r / v - 1e-9), alpha_t * v / l_r, 0.0)
    assert np.max(np.abs(data[:, 0] - a1)) < 1e-12
    assert np.max(np.abs(data[:, 2] - a2)) < 1e-12
    ends = lambda tt: (np.abs(tt) > 1e-6) & (np.abs(tt - l_r / v) > 1e-6)
    m1, m2 = ends(t), ends(t - l / v)
    assert np.max(np.abs(data[m1, 1] - rate(t)[m1])) < 1e-12
    assert np.max(np.abs(data[m2, 3] - rate(t - l / v)[m2])) < 1e-12
    # the tracks at +-alpha*track/2
    assert np.max(np.abs(data[:, 4] - data[:, 5] - 1.4 * data[:, 0])) < 1e-15
    s.close()


def test_random_road_is_independent_of_the_communication_step():
    """Same seed, same road: steps of 10 ms against 1 ms and an irregular pattern, compared at
    common times. The distance sums differ by round-off (~1e-14 m over 40 m), the heights by
    |h'|·1e-14: bound 1e-12 m."""
    names = ["road.front.left.h", "road.rear.right.h", "road.axle3.alpha", "travelled_distance"]
    a = road({"vehicle.speed": 20.0}, integers={"random.seed": 7, "axle_count": 3})
    b = road({"vehicle.speed": 20.0}, integers={"random.seed": 7, "axle_count": 3})
    coarse = drive(a, names, 0.01, 200)
    fine = drive(b, names, 0.001, 2000)[::10]
    assert np.max(np.abs(coarse - fine)) < 1e-12
    c = road({"vehicle.speed": 20.0}, integers={"random.seed": 8, "axle_count": 3})
    other = drive(c, names, 0.01, 200)
    assert np.max(np.abs(other[:, 0] - coarse[:, 0])) > 1e-3
    for s in (a, b, c):
        s.close()


def test_accelerating_vehicle_distance_and_rear_axle():
    """Speed 5 m/s + 3 m/s^2 (fmi2SetRealInputDerivatives): the distance is 5t + 1.5t^2 to
    round-off; the rear axle of a car with wheelbase l equals the front wheel of a second
    instance started l behind (start_distance = -l), at every time (bound 1e-12 m)."""
    l = 2.66
    a = road({"vehicle.speed": 5.0, "wheelbase": l}, integers={"random.seed": 3})
    b = road({"vehicle.speed": 5.0, "wheelbase": 0.0, "start_distance": -l}, integers={"random.seed": 3})
    for s in (a, b):
        s.fmu.setRealInputDerivatives([s.vr["vehicle.speed"]], [1], [3.0])
    dt = 0.01
    for k in range(1, 301):
        a.step(dt)
        b.step(dt)
        t = k * dt
        x, rear, rear_dot = a.get("travelled_distance", "road.rear.left.h", "road.rear.left.h_dot")
        front, front_dot = b.get("road.front.left.h", "road.front.left.h_dot")
        assert abs(x - (5.0 * t + 1.5 * t * t)) < 1e-11
        assert abs(rear - front) < 1e-12 and abs(rear_dot - front_dot) < 1e-10
    a.close()
    b.close()


def test_rates_and_output_derivatives_against_differences():
    """h_dot = V dh/dx and the output derivatives (orders 1, 2) against central differences in
    time of the FMU's own outputs, at V = 25 m/s with a = -2 m/s^2. Steps of 2e-6 s (0.05 mm
    of road): truncation V^3 |h'''| dt^2 / 6 = 1e-8 |h'''| m/s (at 1e-5 s: 2.6e-7 |h'''|, found
    4.5e-5 m/s, 2e-4 relative: |h'''| ~ 170 m^-2 at this point of the class E road); round-off
    1e-16 |h| / dt ~ 1e-12; bounds 1e-4 relative to scale."""
    s = road({"vehicle.speed": 25.0}, integers={"random.seed": 5, "random.class": 4})
    s.fmu.setRealInputDerivatives([s.vr["vehicle.speed"]], [1], [-2.0])
    names = ["road.front.right.h", "road.front.right.h_dot", "road.rear.alpha", "road.rear.alpha_dot"]
    vrs = [s.vr[n] for n in names]
    dt = 2e-6
    s.step(0.5)
    prev = np.array(s.get(*names))
    d1 = np.array(s.fmu.getRealOutputDerivatives(vrs, [1] * 4))
    d2 = np.array(s.fmu.getRealOutputDerivatives(vrs, [2] * 4))
    s.step(dt)
    mid = np.array(s.get(*names))
    m1 = np.array(s.fmu.getRealOutputDerivatives(vrs, [1] * 4))
    m2 = np.array(s.fmu.getRealOutputDerivatives(vrs, [2] * 4))
    s.step(dt)
    nxt = np.array(s.get(*names))
    fd = (nxt - prev) / (2 * dt)
    # h_dot output equals the first output derivative of h, and the differences of h
    assert abs(mid[1] - m1[0]) < 1e-15 and abs(mid[3] - m1[2]) < 1e-15
    for i, j in [(0, 1), (2, 3)]:
        assert abs(fd[i] - mid[j]) < 1e-4 * max(abs(mid[j]), 1e-2), (names[i], fd[i], mid[j])
    # second derivative of h = first derivative of h_dot, against differences of h_dot
    assert np.allclose(d2[[0, 2]], d1[[1, 3]], rtol=1e-14, atol=0)
    for i, j in [(0, 1), (2, 3)]:
        assert abs(fd[j] - m2[i]) < 1e-3 * max(abs(m2[i]), 1.0), (names[j], fd[j], m2[i])
    s.close()


def test_measured_profile_from_resources_and_absolute_path(tmp_path):
    """The shipped CSV (default measured.file) read from resources/ via fmuResourceLocation,
    interpolated linearly (np.interp); an absolute path to a one-column file; the String
    parameter read back with fmi2GetString."""
    csv = ROOT / "fmus" / "RoadProfile" / "resources" / "example_profile.csv"
    table = np.loadtxt(csv, delimiter=",", comments="#", skiprows=4)
    s = road({"vehicle.speed": 13.0, "wheelbase": 2.0}, integers={"profile.kind": KIND["measured"]})
    assert s.fmu.getString([s.vr["measured.file"]]) == [b"example_profile.csv"]
    dt = 0.01
    data = drive(s, ["travelled_distance", "road.front.left.h", "road.rear.right.h"], dt, 1000)
    x = data[:, 0]
    assert np.max(np.abs(data[:, 1] - np.interp(x, table[:, 0], table[:, 1]))) < 1e-12
    assert np.max(np.abs(data[:, 2] - np.interp(x - 2.0, table[:, 0], table[:, 2]))) < 1e-12
    s.close()
    path = tmp_path / "one column.csv"
    path.write_text("0,0\n10,0.05\n20,0\n")
    s = road({"vehicle.speed": 1.0}, integers={"profile.kind": KIND["measured"]},
             strings={"measured.file": str(path)})
    s.step(5.0)
    left, right = s.get("road.front.left.h", "road.front.right.h")
    assert abs(left - 0.025) < 1e-15 and left == right
    assert s.fmu.getString([s.vr["measured.file"]]) == [str(path).encode()]
    s.close()


@pytest.mark.parametrize("text, expected", [
    (None, "cannot read the road profile file"),
    ("0,0\n1,zero\n", ":2: 'zero' is not a number"),
    ("0,0\n0,1\n", ":2: distances must increase"),
])
def test_bad_profile_files_are_refused_at_initialization(tmp_path, text, expected):
    path = tmp_path / "road.csv"
    if text is not None:
        path.write_text(text)
    s = RecordingSlave("RoadProfile")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([s.vr["profile.kind"]], [KIND["measured"]])
    s.fmu.setString([s.vr["measured.file"]], [str(path)])
    s.fmu.enterInitializationMode()
    with pytest.raises(Exception):
        s.fmu.exitInitializationMode()
    errors = " ".join(s.log.errors())
    assert str(path) in errors and expected in errors, errors
    s.close()


def refused(setup, init_fails=False):
    s = RecordingSlave("RoadProfile")
    s.fmu.setupExperiment(startTime=0.0)
    if init_fails:
        setup(s)
        s.fmu.enterInitializationMode()
        with pytest.raises(Exception):
            s.fmu.exitInitializationMode()
    else:
        with pytest.raises(Exception):
            setup(s)
    message = " ".join(s.log.errors())
    s.close()
    return message


def test_bad_parameters_are_refused_with_a_message():
    assert "outside" in refused(lambda s: s.fmu.setInteger([s.vr["random.class"]], [8]))
    assert "outside" in refused(lambda s: s.fmu.setInteger([s.vr["profile.kind"]], [6]))
    assert "outside" in refused(lambda s: s.set(**{"vehicle.speed": -1.0}))
    assert "outside" in refused(lambda s: s.fmu.setInteger([s.vr["axle_count"]], [5]))
    assert "band" in refused(lambda s: s.set(**{"random.band_low": 5.0, "random.band_high": 1.0}), True)
    msg = refused(lambda s: s.fmu.setInteger([s.vr["random.class"], s.vr["random.class_level"]], [0, 0]), True)
    assert "no Lower bound" in msg
    assert "String" in refused(lambda s: s.fmu.setString([s.vr["track_width"]], ["x"]))
    def get_string_of_a_real(s):
        s.fmu.enterInitializationMode()
        s.fmu.getString([s.vr["road.h"]])
    assert "not String" in refused(get_string_of_a_real)


def test_speed_that_would_turn_negative_is_refused():
    """fmi2Discard (the master may retry a shorter step) with a message."""
    s = road({"vehicle.speed": 1.0})
    s.fmu.setRealInputDerivatives([s.vr["vehicle.speed"]], [1], [-10.0])
    with pytest.raises(Exception):
        s.step(0.5)
    assert any(status == 2 and "negative" in m for status, _, m in s.log.messages)
    s.close()


def test_fmu_state_keeps_distance_and_strings(tmp_path):
    """fmi2Get/SetFMUstate and serialization bring back the distance and the String
    parameter: the replayed outputs are identical."""
    s = road({"vehicle.speed": 17.0}, integers={"random.seed": 4})
    s.step(1.0)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    names = ["travelled_distance", "road.front.left.h", "road.rear.alpha_dot"]
    s.step(0.5)
    after = s.get(*names)
    s.fmu.setFMUstate(state)
    s.time = 1.0
    s.step(0.5)
    assert s.get(*names) == after
    restored = s.fmu.deSerializeFMUstate(blob)
    s.fmu.setFMUstate(restored)
    s.time = 1.0
    s.step(0.5)
    assert s.get(*names) == after
    assert s.fmu.getString([s.vr["measured.file"]]) == [b"example_profile.csv"]
    s.fmu.freeFMUstate(state)
    s.fmu.freeFMUstate(restored)
    s.close()


def test_string_parameter_checks_and_fmu_state():
    """fmi2SetString: a NULL string is refused, a fixed parameter cannot change after
    initialization, a refused call changes nothing; an FMU state brings the text back."""
    s = RecordingSlave("RoadProfile")
    vr = s.vr["measured.file"]
    s.fmu.setupExperiment(startTime=0.0)
    with pytest.raises(Exception):
        s.fmu.setString([vr, vr], ["first.csv", None])
    assert any("NULL" in m for m in s.log.errors())
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.fmu.getString([vr]) == [b"example_profile.csv"]  # the refused call wrote nothing
    s.fmu.setString([vr], ["a.csv"])
    state = s.fmu.getFMUstate()
    s.fmu.setString([vr], ["b.csv"])
    assert s.fmu.getString([vr, vr]) == [b"b.csv", b"b.csv"]
    s.fmu.setFMUstate(state)
    assert s.fmu.getString([vr]) == [b"a.csv"]
    s.fmu.exitInitializationMode()  # profile.kind is random: the file is not read
    with pytest.raises(Exception):
        s.fmu.setString([vr], ["c.csv"])
    assert any("cannot be set in state" in m for m in s.log.errors())
    s.fmu.freeFMUstate(state)
    s.close()


def test_directional_derivatives_of_the_rates_with_respect_to_the_speed():
    """d(h_dot)/dV = dh/dx = h_dot / V (the rates are V dh/dx); heights and the distance do not
    depend on the speed input directly (ModelStructure: dependencies only for the rates)."""
    s = road({"vehicle.speed": 18.0}, integers={"random.seed": 2})
    s.step(0.7)
    speed = s.vr["vehicle.speed"]
    rates = ["road.front.left.h_dot", "road.rear.h_dot", "road.rear.alpha_dot"]
    unknowns = [s.vr[n] for n in rates] + [s.vr["road.front.left.h"], s.vr["travelled_distance"]]
    got = s.fmu.getDirectionalDerivative(unknowns, [speed], [1.0])
    values = s.get(*rates)
    for g, v in zip(got[:3], values):
        assert abs(g - v / 18.0) <= 1e-15 * max(abs(v), 1.0)
    assert got[3:] == [0.0, 0.0]
    s.close()


def test_golden_car_suspension_travel_over_distance_equals_the_road_iri():
    """Issue 10: QuarterCar2DOF with the golden-car parameters (section 26.4.3, m_s = 250 kg),
    comfort.enabled, on its built-in class C road at 80 km/h: suspension.travel_accumulated /
    distance over 1 km equals RoadProfile's road.front.left.iri on the same road (same seed)
    driven at another speed (20 m/s: the IRI does not depend on it). What separates them: the
    IRI's 250 mm moving average (the car also feels the waves shorter than 0.5 m) and 11 m
    initial slope against the car's raw profile from rest: found 2.2 % (deterministic: a fixed
    seed), tolerance 3 %."""
    ms, seed, length = 250.0, 3, 1000.0
    car = RecordingSlave("QuarterCar2DOF")
    car.fmu.setupExperiment(startTime=0.0)
    car.fmu.setInteger([car.vr["road.source"], car.vr["road.random.class"], car.vr["road.random.seed"]],
                       [1, 2, seed])
    car.fmu.setBoolean([car.vr["comfort.enabled"]], [True])
    car.set(**{"road.speed": 80.0 / 3.6, "sprung_mass": ms, "unsprung_mass": 0.15 * ms,
               "spring_stiffness": 63.3 * ms, "damping_coefficient": 6.0 * ms,
               "tire_stiffness": 653.0 * ms, "tire_damping": 0.0})
    car.fmu.enterInitializationMode()
    car.fmu.exitInitializationMode()
    dt = 2e-3
    for _ in range(int(round(length / (80.0 / 3.6) / dt))):
        car.step(dt)
    travel_iri = 1000.0 * car.get("suspension.travel_accumulated")[0] / length
    s = road({"vehicle.speed": 20.0}, integers={"profile.kind": KIND["random"], "random.class": 2,
                                                  "random.seed": seed, "axle_count": 1})
    for _ in range(int(round(length / 20.0 / 0.01))):
        s.step(0.01)
    assert abs(s.get("travelled_distance")[0] - length) < 1e-6
    road_iri = s.get("road.front.left.iri")[0]
    assert 4.0 < road_iri < 11.0  # class C: the usual range (tests/comfort_iri.rs)
    print("IRI from the car", travel_iri, "from RoadProfile", road_iri)
    assert abs(travel_iri - road_iri) < 0.03 * road_iri, (travel_iri, road_iri)
    car.close()
    s.close()


def test_iri_is_part_of_the_fmu_state():
    s = road({"vehicle.speed": 25.0}, integers={"profile.kind": KIND["random"], "random.class": 3})
    for _ in range(400):
        s.step(0.01)
    state = s.fmu.getFMUstate()
    t0, first = s.time, []
    for _ in range(200):
        s.step(0.01)
        first.append(s.get("road.front.left.iri", "road.front.right.iri"))
    s.fmu.setFMUstate(state)
    s.time = t0
    again = []
    for _ in range(200):
        s.step(0.01)
        again.append(s.get("road.front.left.iri", "road.front.right.iri"))
    assert np.array_equal(np.array(first), np.array(again))
    assert first[-1][0] > 0.0 and first[-1][0] != first[-1][1]


def test_harmonic_profile_closed_form():
    """profile.kind 4: h = A sin(2 pi x / lambda) on both tracks, x the axle's distance, away
    from every default (A = 0.02 m, lambda = 7.3 m, start 1.234 m, wheelbase 2.3 m, a speed of
    17 m/s growing at 2 m/s^2): x = x0 + 17 t + t^2 (exact, round-off 1e-11 m over the run),
    h_dot = A (2 pi / lambda) cos(2 pi x / lambda) dx/dt; the rear axle at x - l; left = right,
    so the transverse slope is 0. Bounds: round-off, 1e-12 m on h (|h'| 1e-11 m), 1e-10 m/s on
    h_dot."""
    amplitude, wavelength, x0, l, v, acc = 0.02, 7.3, 1.234, 2.3, 17.0, 2.0
    s = road({"vehicle.speed": v, "wheelbase": l, "start_distance": x0,
              "harmonic.amplitude": amplitude, "harmonic.wavelength": wavelength},
             integers={"profile.kind": KIND["harmonic"]})
    s.fmu.setRealInputDerivatives([s.vr["vehicle.speed"]], [1], [acc])
    names = ["road.front.left.h", "road.front.right.h", "road.front.left.h_dot",
             "road.front.right.h_dot", "road.rear.left.h", "road.rear.right.h_dot",
             "road.front.alpha", "road.h", "travelled_distance"]
    dt = 1e-3
    data = drive(s, names, dt, 1500)
    s.close()
    t = np.arange(1501) * dt
    x = x0 + v * t + acc * t * t / 2
    k = 2 * np.pi / wavelength
    speed = v + acc * t
    assert np.max(np.abs(data[:, 8] - x)) < 1e-11
    h, h_dot = amplitude * np.sin(k * x), amplitude * k * np.cos(k * x) * speed
    assert np.max(np.abs(data[:, 0] - h)) < 1e-12
    assert np.array_equal(data[:, 0], data[:, 1]) and np.array_equal(data[:, 2], data[:, 3])
    assert np.max(np.abs(data[:, 2] - h_dot)) < 1e-10
    assert np.max(np.abs(data[:, 4] - amplitude * np.sin(k * (x - l)))) < 1e-12
    assert np.max(np.abs(data[:, 5] - amplitude * k * np.cos(k * (x - l)) * speed)) < 1e-10
    assert np.all(data[:, 6] == 0.0)
    assert np.array_equal(data[:, 7], data[:, 0])
    # the run covers several wavelengths at either sign of the slope
    assert np.ptp(data[:, 0]) > 1.99 * amplitude
