"""The time-domain r.m.s. values of ride_studies studies (RoadProfile -> vehicle through fmpy, on
a 2-worker LocalCluster) against the frequency-domain values of `ride-comfort analyze` (Eqs.
26.5, 26.6: the integral of |H|^2 S over the same band 0.01-10 cycles/m), class C, 20 m/s, for
a quarter car, a half car and a roll model:

- QuarterCar2DOF (comfort.enabled): body.a, tire.force, and the ISO 2631-1 W_k-weighted
  comfort.body.a_w of the FMU against the CLI's a_w (|W_k|^2 in the integral);
- HalfCarPitch4DOF: seat.a, body.pitch_acceleration and both tire loads; RoadProfile feeds each
  axle the centreline (h_L + h_R)/2 of two isotropic tracks track_width apart, the rear one
  wheelbase later in distance, which the CLI models as S (1 + gamma)/2 with the delay e^{-iwl/V};
- Roll3DOF: the passenger's lateral and the roll acceleration and both tire moments; the axle
  slopes (h_L - h_R)/t have 2 S (1 - gamma)/t^2 (isotropic coherence gamma, `--tracks
  isotropic`, the CLI's default).
The road's geometry is fixed (RoadProfile's track_width 1.5 m and wheelbase 2.66 m, set on
the road for every vehicle) and given to the CLI (`--track`, `--wheelbase`).

Statistical tolerance. The road is a sum of normal random harmonics, so every response is a
Gaussian process. The time mean m of x^2 over a duration T has, for T much longer than the
correlation time, variance (2/T) int R(tau)^2 dtau (Isserlis: cov(x^2(t), x^2(t + tau)) =
2 R(tau)^2), and int R^2 dtau = (1/2) int G^2 df (Parseval, G the one-sided PSD in Hz): a relative
standard error sqrt(1/(B_e T)) with the effective bandwidth B_e = (int G df)^2 / int G^2 df
(B_e = B for a flat band of width B). N independent seeds of duration T each: 1/sqrt(B_e N T)
on the pooled mean square, half that on the r.m.s. B_e is estimated from a separate run's
Welch PSD; the periodogram noise inflates int G^2 (by about 1 + 1/K for K averaged segments),
so B_e comes out low and the bound wider: conservative. The bound is 4.5 sigma plus the
deterministic errors: 2e-3 for the settling (see SETTLE) and the road's synthesis on bins of
1/819 cycles/m, plus the communication step.

The step. The vehicle follows each road input as the tangent line h + h_dot (tau - t) over a
step dt (README, "Road-input semantics"): a deterministic error of order dt^2 for a given road.
It is measured, not guessed: the PSD run's road (same seed) is run again at dt/2 over STEP_CHECK
seconds and both are compared at the same instants (every other fine sample), so the road's
randomness cancels. With e(dt) = q e(dt/2) (q = 4 for dt^2), the difference is e (1 - 1/q) and
e = 4/3 of it; the bound takes twice that, which covers e for any q >= 1.6 (measured here: q =
4.2-5 for the quarter and half cars, 11 for Roll3DOF). Measured errors at 1 ms, against a
0.25 ms run: 0.02-0.05 % (quarter and half cars), 0.05-0.09 % (Roll3DOF); 0.07-0.2 % and
0.6-1.1 % at 2 ms. (The estimate used before, twice the PSD-weighted (2 pi f dt)^2 / 6 of the
response, was 20-50 times the measured error for the tire loads and the roll model, whose
outputs take the exact road height at the communication points.) The segment stitching of the
road keeps the variance at every point (docs/road.md).

Cost. Every run is an fmpy loop of one communication step per dt (with its comfort statistics
QuarterCar2DOF costs three to five times as much per simulated second, whatever the step).
Each vehicle gets the record length and step its outputs need (RUNS): the statistical term falls as
1/sqrt(B_e N T), so the half car's seat.a (B_e 4 Hz) needs the longest record and the roll
model's outputs (B_e 40-80 Hz: the slope of two tracks that decorrelate at short wavelengths)
the shortest; 2 ms where the step error stays below 0.2 %. Whatever the lengths, every bound
stays below POWER, so an expected value off by 10 % fails the test (asserted).
"""
import concurrent.futures
import dataclasses
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description
from scipy.signal import welch

from conftest import FMU_DIR, ROOT, fmu_path

# This repository's package first (an installed one may be another checkout's), also for the
# LocalCluster's worker processes.
SOURCE = str(ROOT / "python" / "ride_studies")
sys.path.insert(0, SOURCE)
os.environ["PYTHONPATH"] = os.pathsep.join([SOURCE] + [p for p in [os.environ.get("PYTHONPATH")] if p])

from ride_studies import Study, run, simulate

ROAD_CLASS, SPEED = "C", 20.0
SIGMAS, DETERMINISTIC = 4.5, 2e-3
# Every bound below this: a 10 % error of the expected value (x 1.1: -9.1 %) is outside it by
# more than twice the largest sigma (1.2 %).
POWER = 0.065
# Unevaluated start [s]: the response to the road's initial height from a car at rest decays
# with the slowest pole (rate r = zeta 2 pi f_n, or 1/tau: 1.9/s for Roll3DOF's roll, 2.3/s and
# 3.0/s for the half and quarter cars); r SETTLE >= 6 is asserted, so a transient of even 10
# r.m.s. at the start is down to 10 e^-6 = 2.5 % of the r.m.s., whose square lasts 1/(2r)
# < 0.3 s of T >= 10 s: < 2e-5 of the mean square, and its cross term with the response at
# worst 2 x 2.5 % / (r T) < 2.6e-3 of it, 1.3e-3 on the r.m.s. (inside DETERMINISTIC).
SETTLE = 3.5
ROAD_GEOMETRY = {"track_width": 1.5, "wheelbase": 2.66}  # RoadProfile's start values


@dataclasses.dataclass(frozen=True)
class Runs:
    """Per vehicle: the seeds, each evaluated over `duration` [s] after SETTLE, at the
    communication step `step` [s]."""
    seeds: tuple
    duration: float
    step: float


SEEDS = tuple(range(1, 9))  # 8 seeds: 7 degrees of freedom for the spread check
RUNS = {
    "QuarterCar2DOF": Runs(SEEDS, 25.0, 2e-3),
    "HalfCarPitch4DOF": Runs(SEEDS, 60.0, 2e-3),
    "Roll3DOF": Runs(SEEDS, 10.0, 1e-3),
}
# The PSD run (seed 1000, at the vehicle's step): Welch segments of 8.192 s (0.12 Hz, finer
# than the half-power width 2 zeta f_n >= 0.6 Hz of the body modes), K = 8.8 Hann segments at
# 50 % overlap over 40 s: B_e low by about 1/K (conservative).
PSD_DURATION, PSD_SEGMENT = 40.0, 8.192
STEP_CHECK = 10.0  # [s] of the PSD run's road again at half the step

# Per vehicle: fixed vehicle settings, and {time-domain output: (CLI output, weighted?)}.
CASES = {
    "QuarterCar2DOF": ({"comfort.enabled": True},
                       {"body.a": ("body.a", False), "tire.force": ("tire.force", False),
                        "comfort.body.a_w": ("body.a", True)}),
    "HalfCarPitch4DOF": ({}, {n: (n, False) for n in ("seat.a", "body.pitch_acceleration",
                                                      "tire.front.force", "tire.rear.force")}),
    "Roll3DOF": ({}, {n: (n, False) for n in ("passenger.lateral_acceleration",
                                              "body.roll_acceleration", "tire.front.moment",
                                              "tire.rear.moment")}),
}
ROAD_VALUES = {"random.class": 2, "vehicle.speed": SPEED, **ROAD_GEOMETRY}


def frequency_domain(model, track, wheelbase):
    """({output: (r.m.s., a_w)}, slowest pole decay rate [1/s]) of `ride-comfort analyze` on
    the study's road."""
    args = ["cargo", "run", "--release", "-q", "--bin", "ride-comfort", "--", "analyze", model,
            "--road", ROAD_CLASS, "--speed", str(SPEED), "--track", str(track),
            "--wheelbase", str(wheelbase), "--json"]
    done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, check=True)
    report = json.loads(done.stdout)
    assert report["integration"]["converged"] and report["road"]["band"] == [0.01, 10.0]
    if report["road"]["track"] is not None:  # two axles: the study's road geometry
        assert report["road"]["coherence"] == "isotropic"
        assert report["road"]["wheelbase"] == wheelbase, report["road"]["wheelbase"]
    rates = [p["damping_ratio"] * 2 * math.pi * p["natural_frequency_hz"]
             if p["time_constant"] is None else 1.0 / p["time_constant"] for p in report["poles"]]
    return {r["name"]: (r["rms"], r["weighted_rms"]) for r in report["rms"]}, min(rates)


def psd(x, step):
    return welch(x, fs=1.0 / step, nperseg=round(PSD_SEGMENT / step))


def effective_bandwidth(f, g):
    """(int G df)^2 / int G^2 df [Hz] from a Welch PSD with 0.12 Hz resolution."""
    df = f[1] - f[0]
    return (g.sum() * df) ** 2 / ((g ** 2).sum() * df)


def step_error(coarse, fine):
    """Relative r.m.s. error at the step dt (Richardson, dt^2): 4/3 of the difference between
    the r.m.s. at dt (`coarse`) and at dt/2 (`fine`) over the same STEP_CHECK seconds of the
    same road, both at the instants of the coarse steps."""
    fine = fine[::2]
    coarse = coarse[:len(fine)]
    rms = lambda x: math.sqrt(np.mean(np.square(x)))  # noqa: E731
    return 4.0 / 3.0 * abs(rms(coarse) / rms(fine) - 1.0)


def study(model):
    vehicle_values, _ = CASES[model]
    runs = RUNS[model]
    fixed = {"road_class": ROAD_CLASS, "speed": SPEED, **vehicle_values,
             **{f"road:{k}": v for k, v in ROAD_GEOMETRY.items()}}
    return Study(model, axes={"seed": list(runs.seeds)}, fixed=fixed, duration=runs.duration,
                 settle=SETTLE, step=runs.step, fmu_dir=str(FMU_DIR))


@pytest.fixture(scope="module")
def results():
    """{model: (study DataFrame, {output: (Welch PSD, step error)}, CLI values, slowest decay
    rate)}: one LocalCluster for the module; the PSD runs, their half-step checks and the three
    studies share its two workers (the studies from threads, the costliest first), the CLI
    runs meanwhile."""
    from dask.distributed import Client, LocalCluster

    for model in list(CASES) + ["RoadProfile"]:
        fmu_path(model)  # fails with a clear message when the FMUs are not built
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        def psd_run(model, duration, step):
            return client.submit(simulate, fmu_path(model), fmu_path("RoadProfile"),
                                 CASES[model][0], {**ROAD_VALUES, "random.seed": 1000},
                                 duration, step, SETTLE, pure=False)

        psd_runs = {model: (psd_run(model, PSD_DURATION, RUNS[model].step),
                            psd_run(model, STEP_CHECK, RUNS[model].step / 2)) for model in CASES}
        with concurrent.futures.ThreadPoolExecutor(len(CASES)) as pool:
            frames = {model: pool.submit(run, study(model), client=client, progress=False)
                      for model in CASES}
            # The road's geometry is set explicitly (not taken from Roll3DOF's front.track).
            expected = {model: frequency_domain(model, ROAD_GEOMETRY["track_width"],
                                                ROAD_GEOMETRY["wheelbase"]) for model in CASES}
            frames = {model: f.result() for model, f in frames.items()}
        series = {model: (coarse.result()[1], fine.result()[1])
                  for model, (coarse, fine) in psd_runs.items()}
    spectra = {model: {n: (psd(coarse[n], RUNS[model].step), step_error(coarse[n], fine[n]))
                       for n in CASES[model][1]}
               for model, (coarse, fine) in series.items()}
    return {model: (frames[model], spectra[model]) + expected[model] for model in CASES}


@pytest.fixture(params=list(CASES))
def case(request, results):
    model = request.param
    df, spectra, expected, rate = results[model]
    assert df["error"].isna().all(), df["error"]
    return model, df, spectra, expected, rate


def test_settling_outlasts_the_slowest_pole(case):
    model, _, _, _, rate = case
    assert rate * SETTLE >= 6.0, (model, rate)


def test_time_domain_rms_agrees_with_frequency_domain(case):
    model, df, spectra, expected, _ = case
    runs = RUNS[model]
    for output, (cli_name, weighted) in CASES[model][1].items():
        rms, a_w = expected[cli_name]
        value = a_w if weighted else rms
        (f, g), step = spectra[output]
        b_e = effective_bandwidth(f, g)
        assert 0.3 < b_e < 300.0, (output, b_e)
        mean_squares = df[f"rms[{output}]"].to_numpy() ** 2
        pooled = math.sqrt(mean_squares.mean())
        sigma = 0.5 / math.sqrt(b_e * len(runs.seeds) * runs.duration)  # relative, on the r.m.s.
        bound = SIGMAS * sigma + DETERMINISTIC + 2.0 * step
        error = pooled / value - 1.0
        print(f"{model} {output}: time {pooled:.5g}, frequency {value:.5g}, error {error:+.2%}, "
              f"bound {bound:.2%} (sigma {sigma:.2%}, B_e {b_e:.3g} Hz, step {step:.3%})")
        assert bound < POWER, (output, bound)  # the comparison can still fail
        assert abs(error) < bound, (output, pooled, value, error, sigma, bound)
        # The spread over seeds is what the tolerance assumes (an upper bound: 2.5x the
        # predicted standard deviation on 7 degrees of freedom has probability < 1e-6).
        spread = mean_squares.std(ddof=1) / mean_squares.mean()
        assert spread < 2.5 / math.sqrt(b_e * runs.duration), (output, spread, b_e)


def test_comfort_figures(case):
    model, df, _, _, _ = case
    comfort = {"QuarterCar2DOF": "body.a", "HalfCarPitch4DOF": "seat.a",
               "Roll3DOF": "passenger.lateral_acceleration"}[model]
    assert df["comfort_output"].eq(comfort).all()
    assert np.array_equal(df["a_rms"], df[f"rms[{comfort}]"])
    if model == "QuarterCar2DOF":
        # a_w_rms is the FMU's exact accumulator over the window, rms[] the 1 ms samples' mean
        # square: they differ by the rectangle rule's error, (2 pi f dt)^2/12 = 3e-4 at 10 Hz.
        assert np.allclose(df["a_w_rms"], df["rms[comfort.body.a_w]"], rtol=1e-3, atol=0)
        # Example 26.3's masses on the tire times the FMU's own `gravity` parameter (its start)
        gravity = next(float(v.start) for v in read_model_description(str(fmu_path(model)))
                       .modelVariables if v.name == "gravity")
        assert gravity == pytest.approx(9.81)
        static = (250.0 + 25.0) * gravity
        ratio = df["rms[tire.force]"] / static
        assert np.allclose(df["load_ratio[tire.force]"], ratio, rtol=1e-15, atol=0)
    else:  # comfort.enabled is false for these (test_studies.py has them with it)
        assert df["a_w_rms"].isna().all()
