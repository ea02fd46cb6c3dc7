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
correlation time, variance (2/T) int R(tau)^2 dtau (Isserlis), i.e. a relative standard error
sqrt(1/(B_e T)) with the effective bandwidth B_e = (int G df)^2 / int G^2 df (G the one-sided
PSD in Hz; Parseval). N independent seeds of duration T each: 1/sqrt(B_e N T) on the pooled mean
square, half that on the r.m.s. B_e is estimated here from a separate run's Welch PSD; the
periodogram noise inflates int G^2 (by about 1 + 1/K for K averaged segments), so B_e comes out
low and the bound wider: conservative. The bound is 4.5 sigma plus the deterministic errors:
2e-3 for the 5 s settling (the slowest pole decays by e^-15 or more) and the road's synthesis
on bins of 1/819 cycles/m, plus the tangent-line road over a step dt: each harmonic of the input
is followed with a relative error of order (2 pi f dt)^2 / 6 (7e-4 at the 10 Hz wheel hop at 1 ms),
bounded here by twice the PSD-weighted mean of (2 pi f dt)^2 / 6 of the response itself (the
roll models' accelerations reach far up the band). The segment stitching of the road keeps the
variance at every point (docs/road.md).
"""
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
SEEDS, DURATION, SETTLE, STEP = list(range(1, 9)), 100.0, 5.0, 1e-3
SIGMAS, DETERMINISTIC = 4.5, 2e-3
ROAD_GEOMETRY = {"track_width": 1.5, "wheelbase": 2.66}  # RoadProfile's start values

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


def frequency_domain(model, track, wheelbase):
    """{output: (r.m.s., a_w)} of `ride-comfort analyze` on the study's road."""
    args = ["cargo", "run", "--release", "-q", "--bin", "ride-comfort", "--", "analyze", model,
            "--road", ROAD_CLASS, "--speed", str(SPEED), "--track", str(track),
            "--wheelbase", str(wheelbase), "--json"]
    done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, check=True)
    report = json.loads(done.stdout)
    assert report["integration"]["converged"] and report["road"]["band"] == [0.01, 10.0]
    if report["road"]["track"] is not None:  # two axles: the study's road geometry
        assert report["road"]["coherence"] == "isotropic"
        assert report["road"]["wheelbase"] == wheelbase, report["road"]["wheelbase"]
    return {r["name"]: (r["rms"], r["weighted_rms"]) for r in report["rms"]}


def psd(x, step):
    return welch(x, fs=1.0 / step, nperseg=8192)


def effective_bandwidth(f, g):
    """(int G df)^2 / int G^2 df [Hz] from a Welch PSD with 0.12 Hz resolution."""
    df = f[1] - f[0]
    return (g.sum() * df) ** 2 / ((g ** 2).sum() * df)


def tangent_line_error(f, g, step):
    """Twice the PSD-weighted mean of (2 pi f dt)^2 / 6: the relative r.m.s. error bound of the
    road followed as a tangent line over each communication step."""
    return 2.0 * float((g * (2 * math.pi * f * step) ** 2 / 6).sum() / g.sum())


@pytest.fixture(scope="module", params=list(CASES))
def case(request):
    from dask.distributed import Client, LocalCluster

    model = request.param
    vehicle_values, outputs = CASES[model]
    road_values = {"random.class": 2, "vehicle.speed": SPEED, "random.seed": 1000}
    _, series = simulate(fmu_path(model), fmu_path("RoadProfile"), vehicle_values,
                         {**road_values, **ROAD_GEOMETRY}, DURATION, STEP, SETTLE)
    spectra = {n: psd(series[n], STEP) for n in outputs}
    fixed = {"road_class": ROAD_CLASS, "speed": SPEED, **vehicle_values,
             **{f"road:{k}": v for k, v in ROAD_GEOMETRY.items()}}
    study = Study(model, axes={"seed": SEEDS}, fixed=fixed, duration=DURATION, settle=SETTLE,
                  step=STEP, fmu_dir=str(FMU_DIR))
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        df = run(study, client=client, progress=False)
    assert df["error"].isna().all(), df["error"]
    # The road's geometry is set explicitly (not taken from Roll3DOF's front.track).
    expected = frequency_domain(model, ROAD_GEOMETRY["track_width"], ROAD_GEOMETRY["wheelbase"])
    return model, df, spectra, expected


def test_time_domain_rms_agrees_with_frequency_domain(case):
    model, df, spectra, expected = case
    for output, (cli_name, weighted) in CASES[model][1].items():
        rms, a_w = expected[cli_name]
        value = a_w if weighted else rms
        f, g = spectra[output]
        b_e = effective_bandwidth(f, g)
        assert 0.3 < b_e < 300.0, (output, b_e)
        mean_squares = df[f"rms[{output}]"].to_numpy() ** 2
        pooled = math.sqrt(mean_squares.mean())
        sigma = 0.5 / math.sqrt(b_e * len(SEEDS) * DURATION)  # relative, on the r.m.s.
        bound = SIGMAS * sigma + DETERMINISTIC + tangent_line_error(f, g, STEP)
        error = pooled / value - 1.0
        print(f"{model} {output}: time {pooled:.5g}, frequency {value:.5g}, error {error:+.2%}, "
              f"bound {bound:.2%} (sigma {sigma:.2%}, B_e {b_e:.3g} Hz)")
        assert abs(error) < bound, (output, pooled, value, error, sigma, bound)
        # The spread over seeds is what the tolerance assumes (an upper bound: 2.5x the
        # predicted standard deviation on 7 degrees of freedom has probability < 1e-6).
        spread = mean_squares.std(ddof=1) / mean_squares.mean()
        assert spread < 2.5 / math.sqrt(b_e * DURATION), (output, spread, b_e)


def test_comfort_figures(case):
    model, df, _, _ = case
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
