"""Issue 10's frequency-domain check for the half car and the roll model: on their built-in
ISO 8608 class C road (road.source = 1, geometric mean, docs/road.md), the FMU's own weighted
r.m.s. of a long run (HalfCarPitch4DOF: seat W_k comfort.seat.a_w_rms with the seat off the
centre of mass and pitch W_e comfort.pitch.a_w_rms; Roll3DOF: passenger lateral W_d
comfort.passenger.lateral.a_w_rms and roll W_e comfort.roll.a_w_rms) equals the a_w of
`ride-comfort analyze --json` (Eq. 26.6 with |W|^2, the wheelbase delay and the isotropic
coherence of the two tracks, as the built-in road synthesises them) on the same road and band.

Statistical tolerance (as test_comfort_builtin_road). The road is a sum of normal random
harmonics, so a_w is Gaussian and the time mean of a_w^2 over T has relative standard error
1/sqrt(B_e T), B_e = (int G df)^2 / int G^2 df its effective bandwidth; halved on the r.m.s.
B_e is estimated from a Welch PSD of the sampled a_w output (5 ms steps: 200 Hz, above twice
the band's top frequency, 10 and 80 Hz); the estimate's noise raises int G^2 and so lowers
B_e: the bound is conservative. Bound: 4.5 sigma plus 3e-3 for the deterministic errors (the
built-in road's chord over substeps of 1/32 of the shortest wavelength departs from a
component by at most (pi/32)^2/2 = 0.48 % at the top of the band, far less where the
weighted power is, and the integration tolerance 1e-8 of Roll3DOF's integrated path). The
run lengths keep the test near a minute here (the half car's nine exact channels cost ~1 ms
per road substep): the half car at 5 m/s on 0.01-2 cycles/m (0.05-10 Hz, 320 substeps/s)
for 55 s, Roll3DOF at 20 m/s on 0.01-4 cycles/m for 95 s; 5 s of settling first (the
slowest pole, the filters' 0.4 Hz high pass at -2 pi 0.4 / sqrt 2 = -1.78 /s, leaves e^-8.9 =
1.4e-4 of the start's transient in amplitude, nothing against the bounds), the mean square
over the rest from the accumulated r.m.s. at the two instants. Seen (seeds 31, 41): seat
-0.1 % and pitch +1.2 % against bounds of 11 % and 26 %, lateral -4.7 % and roll -6.8 %
against 15 % and 19 % (the pitch and roll a_w have B_e of only 1.6 Hz, hence the wide
bounds; about 50 s for both here)."""
import json
import subprocess

import numpy as np
import pytest
from scipy.signal import welch

from conftest import ROOT, Slave

SIGMAS, DETERMINISTIC, STEP, SETTLE = 4.5, 3e-3, 5e-3, 5.0
CASES = {
    "HalfCarPitch4DOF": dict(
        speed=5.0, band_high=2.0, duration=55.0, seeds=[31], parameters={"seat.position": 0.8},
        figures={"comfort.seat": "seat.a", "comfort.pitch": "body.pitch_acceleration"}),
    "Roll3DOF": dict(
        speed=20.0, band_high=4.0, duration=95.0, seeds=[41], parameters={},
        figures={"comfort.passenger.lateral": "passenger.lateral_acceleration",
                 "comfort.roll": "body.roll_acceleration"}),
}


def frequency_domain(model, case):
    """{output: a_w} of `ride-comfort analyze --json` on the built-in road's geometry."""
    args = ["cargo", "run", "--release", "-q", "--bin", "ride-comfort", "--", "analyze", model,
            "--road", "C", "--speed", str(case["speed"]), "--band-high", str(case["band_high"]),
            "--json"]
    for name, value in case["parameters"].items():
        args += ["--set", f"{name}={value}"]
    done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, check=True)
    report = json.loads(done.stdout)
    road = report["road"]
    assert report["integration"]["converged"] and road["band"] == [0.01, case["band_high"]]
    assert road["coherence"] == "isotropic" and road["wheelbase"] == 2.66, road
    return {r["name"]: r["weighted_rms"] for r in report["rms"]}


def simulate(model, case, seed):
    """(mean square over [SETTLE, end] per figure, sampled a_w after SETTLE per figure)."""
    slave = Slave(model, instance_name=f"{model}{seed}")
    figures = list(case["figures"])
    try:
        slave.fmu.setupExperiment(startTime=0.0)
        slave.fmu.setInteger([slave.vr["road.source"], slave.vr["road.random.seed"]], [1, seed])
        slave.set(**{"road.speed": case["speed"], "road.random.band_high": case["band_high"]})
        slave.set_named(case["parameters"])
        slave.fmu.setBoolean([slave.vr["comfort.enabled"]], [True])
        slave.fmu.enterInitializationMode()
        slave.fmu.exitInitializationMode()
        rms = [slave.vr[f"{f}.a_w_rms"] for f in figures]
        signals = [slave.vr[f"{f}.a_w"] for f in figures]
        settle, steps = round(SETTLE / STEP), round(case["duration"] / STEP)
        at_settle, samples = None, []
        for k in range(steps):
            slave.fmu.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
            if k + 1 == settle:
                at_settle = np.array(slave.fmu.getReal(rms))
            if k + 1 > settle:
                samples.append(slave.fmu.getReal(signals))
        at_end = np.array(slave.fmu.getReal(rms))
    finally:
        slave.close()
    duration = case["duration"]
    mean_square = (at_end**2 * duration - at_settle**2 * SETTLE) / (duration - SETTLE)
    return mean_square, np.array(samples)


def effective_bandwidth(x):
    """(int G df)^2 / int G^2 df [Hz] from a Welch PSD (8 s segments, 0.125 Hz)."""
    f, g = welch(x, fs=1.0 / STEP, nperseg=1600)
    df = f[1] - f[0]
    return (g.sum() * df) ** 2 / ((g**2).sum() * df)


@pytest.mark.parametrize("model", CASES)
def test_weighted_rms_on_the_built_in_iso_road_equals_the_frequency_domain(model):
    case = CASES[model]
    expected = frequency_domain(model, case)
    runs = [simulate(model, case, seed) for seed in case["seeds"]]
    pooled = np.mean([r[0] for r in runs], axis=0)
    length = len(runs) * (case["duration"] - SETTLE)
    for i, (figure, output) in enumerate(case["figures"].items()):
        bandwidth = min(effective_bandwidth(r[1][:, i]) for r in runs)
        sigma = 0.5 / np.sqrt(bandwidth * length)
        tolerance = SIGMAS * sigma + DETERMINISTIC
        got, reference = np.sqrt(pooled[i]), expected[output]
        assert got == pytest.approx(reference, rel=tolerance), (
            figure, got, reference, (got - reference) / reference, tolerance, bandwidth)
