"""The frequency responses of `ride-comfort analyze` (Rust, second-order form) against the
steady state of each packaged FMU driven by sines through fmpy, at three frequencies per model:
1.1 Hz (near the body modes), 3.3 Hz (between body and wheel hop) and 7.7 Hz (towards the wheel
hop).

Each road input j of each model is driven alone by the sum of the three sines (the models are
linear: superposition), h_j = A sum_k sin(w_k t), with road.*_dot its derivative at every
communication point (the FMU then sees the tangent line over each step). After the transients
have decayed (exp(-r T) for the slowest pole decay rate r of the analysis), one common period
(1/1.1 s: the frequencies are 1, 3 and 7 times 1.1 Hz) sampled at N points gives each output's
complex amplitude at each frequency by a discrete Fourier sum, exact for a sum of sinusoids
of those harmonics. Error budget, relative to each output's amplitude at each frequency:
- the tangent-line input differs from the sines by O((w dt)^2): its saw-tooth error reaches
  the accelerations through their direct dependence on the road, measured as 1.8 (w dt)^2 on
  wheel.a of QuarterCar2DOF; at FINE = 4000 steps per period of the highest frequency that is
  4.4e-6 at 7.7 Hz and less below (seen: at most 1.7e-6, Roll3DOF per road.rear.alpha; 4.3e-7
  with 8000 steps, the N^-2 of the estimate);
- the coarse start (250 steps per period of 7.7 Hz, mismatch 1.8 (2 pi / 250)^2 = 1.1e-3) then
  decays over the fine stage of 9/r: e^-9 of it, 1.4e-7;
- the integrated FMUs (Roll1DOF, Roll3DOF with massless axles) are run at tolerance 1e-11;
- Roll1DOF's sin(phi) ~ phi: phi^2/6 ~ 2e-9 at A = 1e-4 rad (its cubic term also mixes the
  three frequencies: 1.1 + 1.1 + 1.1 = 3.3 Hz, at the same order).
So TOLERANCE = 1e-5 holds with margin (2x on the estimate of the largest term). Outputs whose linear response
is exactly 0 (Roll1DOF's passenger.vertical_acceleration at zero offset, quadratic in the roll
rate) are skipped.
"""
import json
import math
import subprocess

import numpy as np
import pytest

from conftest import ROOT, Slave

MODELS = ["QuarterCar1DOF", "QuarterCar2DOF", "QuarterCar3DOF", "QuarterCarAbsorber",
          "QuarterCarTire", "HalfCarPitch2DOF", "HalfCarPitch4DOF", "Roll1DOF", "Roll3DOF"]
BASE = 1.1  # Hz: the common period is 1/BASE
HARMONICS = (1, 3, 7)
FREQUENCIES = tuple(BASE * k for k in HARMONICS)  # body modes, between, towards the wheel hop
FINE, COARSE = 4000, 250  # steps per period of the highest frequency
TOLERANCE = 1e-5


def analysis(model, frequencies):
    args = ["cargo", "run", "--release", "-q", "--bin", "ride-comfort", "--",
            "analyze", model, "--json"]
    for f in frequencies:
        args += ["--response-at", repr(f)]
    done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def slowest_decay(report):
    """Smallest decay rate [1/s] of the poles: zeta * 2 pi f_n, or 1 / time constant."""
    rates = []
    for p in report["poles"]:
        if p["damping_ratio"] is not None:
            rates.append(p["damping_ratio"] * 2 * math.pi * p["natural_frequency_hz"])
        else:
            rates.append(1.0 / p["time_constant"])
    return min(rates)


def steady_state(model, input_name, amplitude, decay, outputs):
    """{frequency: {output: complex amplitude per unit input}} from the FMU."""
    slave = Slave(model)
    try:
        slave.fmu.setupExperiment(tolerance=1e-11, startTime=0.0)
        slave.fmu.enterInitializationMode()
        slave.fmu.exitInitializationMode()
        omegas = [2 * math.pi * f for f in FREQUENCIES]
        period = 1.0 / BASE
        top = 1.0 / max(FREQUENCIES)  # period of the highest frequency
        coarse_periods = math.ceil(18.0 / decay / period)
        fine_periods = math.ceil(9.0 / decay / period) + 1
        h_vr, r_vr = slave.vr[input_name], slave.vr[input_name + "_dot"]
        out_vrs = [slave.vr[n] for n in outputs]
        t = 0.0
        samples = []
        plan = [(COARSE, coarse_periods, False), (FINE, fine_periods - 1, False), (FINE, 1, True)]
        for n, periods, record in plan:
            dt = top / n
            for _ in range(int(round(periods * period / dt))):
                h = sum(math.sin(w * t) for w in omegas)
                rate = sum(w * math.cos(w * t) for w in omegas)
                slave.fmu.setReal([h_vr, r_vr], [amplitude * h, amplitude * rate])
                if record:
                    samples.append((t, slave.fmu.getReal(out_vrs)))
                slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
                t += dt
        times = np.array([s[0] for s in samples])
        values = np.array([s[1] for s in samples])
        result = {}
        for f, omega in zip(FREQUENCIES, omegas):
            phase = np.exp(-1j * omega * times)
            result[f] = {name: 1j * 2.0 / len(times) * np.sum(values[:, i] * phase) / amplitude
                         for i, name in enumerate(outputs)}
        return result
    finally:
        slave.close()


@pytest.mark.parametrize("model", MODELS)
def test_frequency_response_is_the_fmu_steady_state(model):
    report = analysis(model, FREQUENCIES)
    assert [r["frequency_hz"] for r in report["frequency_response"]] == list(FREQUENCIES)
    decay = slowest_decay(report)
    amplitude = 1e-4 if "alpha" in report["inputs"][0] else 1e-3
    for j, input_name in enumerate(report["inputs"]):
        predicted = {r["frequency_hz"]: {o["name"]: complex(*o["per_input"][j])
                                         for o in r["outputs"]}
                     for r in report["frequency_response"]}
        names = [n for n, v in predicted[FREQUENCIES[0]].items() if v != 0]
        measured = steady_state(model, input_name, amplitude, decay, names)
        worst = max(abs(measured[f][n] - predicted[f][n]) / abs(predicted[f][n])
                    for f in FREQUENCIES for n in names)
        print(f"{model} per {input_name}: largest relative error {worst:.2e}")
        for f in FREQUENCIES:
            for name in names:
                p, m = predicted[f][name], measured[f][name]
                assert abs(m - p) <= TOLERANCE * abs(p), \
                    f"{model} {name} per {input_name} at {f} Hz: FMU {m} vs analysis {p} " \
                    f"({abs(m - p) / abs(p):.2e})"
