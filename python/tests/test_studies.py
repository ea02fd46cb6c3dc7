"""ride_studies on a 2-worker Dask LocalCluster: each grid point's figures equal, bit for bit,
those of a serial run of the same co-simulation; refused points are reported in their rows with
the FMU's message while the others complete; the CLI against a scheduler address."""
import math
import os
import re
import shlex
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from scipy import integrate, signal

from conftest import FMU_DIR, ROOT, fmu_path

# This repository's package first (an installed one may be another checkout's), also for the
# LocalCluster's worker processes.
SOURCE = str(ROOT / "python" / "ride_studies")
sys.path.insert(0, SOURCE)
os.environ["PYTHONPATH"] = os.pathsep.join([SOURCE] + [p for p in [os.environ.get("PYTHONPATH")] if p])

import ride_studies  # noqa: E402

from ride_studies import Study, run, run_serial  # noqa: E402

MODELS = ["QuarterCar2DOF", "HalfCarPitch4DOF", "Roll3DOF"]
DAMPERS = {"QuarterCar2DOF": "damping_coefficient", "HalfCarPitch4DOF": "front.damping_coefficient",
           "Roll3DOF": "front.axle_damping"}


@pytest.fixture(scope="module")
def client():
    from dask.distributed import Client, LocalCluster

    for model in MODELS + ["RoadProfile"]:
        fmu_path(model)  # fails with a clear message when the FMUs are not built
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as c:
        yield c


def study(model):
    # damping_scale -1 makes every damper negative: refused by fmi2SetReal (min = 0).
    return Study(model, axes={"damping_scale": [0.5, 1.0, -1.0], "seed": [1, 2]},
                 fixed={"speed": 25.0, "road_class": "D"}, duration=1.5, settle=0.5, step=2e-3,
                 fmu_dir=str(FMU_DIR))


@pytest.mark.parametrize("model", MODELS)
def test_distributed_equals_serial_bit_for_bit(client, model):
    distributed = run(study(model), client=client, progress=False)
    serial = run_serial(study(model))
    # Same FMU binary, same inputs, same operations: identical doubles, not merely close.
    pd.testing.assert_frame_equal(distributed, serial, check_exact=True)
    done = distributed[distributed["error"].isna()]
    assert len(done) == 4
    figures = [c for c in done.columns if c.startswith("rms[")]
    assert figures and done[figures].notna().all().all() and (done[figures] >= 0).all().all()
    assert (done["a_rms"] > 0).all()  # (Roll3DOF's passenger.vertical_acceleration is 0: offset 0)
    # comfort.enabled is false: QuarterCar2DOF's comfort.body.a_w is 0 throughout, no a_w figure.
    assert done["a_w_rms"].isna().all()
    # The grid really varies: other seeds and other dampers give other figures.
    assert done["a_rms"].nunique() == 4


@pytest.mark.parametrize("model", MODELS)
def test_refused_point_reported_others_complete(client, model):
    df = run(study(model), client=client, progress=False)
    failed = df[df["damping_scale"] == -1.0]
    assert len(failed) == 2 and failed["a_rms"].isna().all()
    for message in failed["error"]:
        assert DAMPERS[model] in message and "outside" in message, message
    assert df[df["damping_scale"] != -1.0]["error"].isna().all()


def test_road_refusal_and_unknown_names_reported(client):
    points = Study("QuarterCar2DOF", axes={"speed": [20.0, -5.0], "road_class": ["C", "Z"]},
                   duration=0.2, settle=0.1, fmu_dir=str(FMU_DIR))
    df = run(points, client=client, progress=False).set_index(["speed", "road_class"])
    assert pd.isna(df.loc[(20.0, "C"), "error"]) and math.isfinite(df.loc[(20.0, "C"), "a_rms"])
    assert "road" in df.loc[(-5.0, "C"), "error"], df.loc[(-5.0, "C"), "error"]
    assert "'Z'" in df.loc[(20.0, "Z"), "error"]
    unknown = run_serial(Study("QuarterCar2DOF", axes={"no_such_parameter": [1.0]},
                               fmu_dir=str(FMU_DIR)))
    assert "no_such_parameter" in unknown["error"][0]


def test_cli_on_a_scheduler_address(client, tmp_path):
    out = tmp_path / "study.csv"
    args = [sys.executable, "-m", "ride_studies", "run", "--fmu", "QuarterCar2DOF",
            "--grid", "damping_coefficient=1500,-1", "--grid", "seed=1,2", "--duration", "0.5",
            "--settle", "0.1", "--fmu-dir", str(FMU_DIR), "--scheduler", client.cluster.scheduler_address,
            "--out", str(out), "--no-progress"]
    env_path = str(ROOT / "python" / "ride_studies")
    done = subprocess.run(args, capture_output=True, text=True, cwd=ROOT,
                          env={**os.environ, "PYTHONPATH": env_path})
    assert done.returncode == 1, done.stderr  # 1: some points failed
    df = pd.read_csv(out)
    assert list(df["damping_coefficient"]) == [1500, 1500, -1, -1]
    assert df["error"][:2].isna().all() and df["error"][2:].str.contains("outside").all()
    serial = run_serial(Study("QuarterCar2DOF", axes={"damping_coefficient": [1500], "seed": [1]},
                              duration=0.5, settle=0.1, fmu_dir=str(FMU_DIR)))
    # CSV round trip of a double: repr-exact in pandas' default float format.
    assert df["a_rms"][0] == serial["a_rms"][0]
    assert "2 of 4 points done" in done.stdout


def test_readme_study_command_runs(tmp_path):
    """The README's example command exactly as written (its own LocalCluster, its --out), from
    a scratch directory holding the README's `.venv` and `target/`: every point completes and
    the CSV has the figures the README lists."""
    readme = (ROOT / "README.md").read_text()
    line = re.search(r"^    (\.venv/bin/python -m ride_studies run .*)$", readme, re.M).group(1)
    (tmp_path / ".venv").symlink_to(ROOT / ".venv")
    (tmp_path / "target").mkdir()
    done = subprocess.run(shlex.split(line), capture_output=True, text=True, cwd=tmp_path,
                          env={**os.environ, "PYTHONPATH": SOURCE})
    assert done.returncode == 0, done.stderr
    df = pd.read_csv(tmp_path / "target" / "study.csv")
    assert len(df) == 24 and df["error"].isna().all()
    for column in ("a_rms", "load_ratio[tire.force]", "max_abs[suspension.deflection]", "a_w_rms"):
        assert column in df
    assert (df["a_rms"] > 0).all() and df["a_rms"].nunique() == 24


def test_readme_python_api_snippet_runs(tmp_path):
    """The README's Python API example, run as a script (its own LocalCluster) in a scratch
    directory: it writes the half-car study with every point done and seat.a as comfort output."""
    readme = (ROOT / "README.md").read_text()
    snippet = next(s for s in re.findall(r"```python\n(.*?)```", readme, re.S) if "ride_studies" in s)
    (tmp_path / "target").mkdir()
    script = tmp_path / "example.py"
    script.write_text(snippet)
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                          cwd=tmp_path, env={**os.environ,
                                             "PYTHONPATH": str(ROOT / "python" / "ride_studies")})
    assert done.returncode == 0, done.stderr
    df = pd.read_csv(tmp_path / "target" / "half_car.csv")
    assert len(df) == 9 and df["error"].isna().all() and (df["comfort_output"] == "seat.a").all()
    # More damping than Example 26.10's gives a harsher ride on this road (Remark 26.5).
    by_scale = df.groupby("damping_scale")["a_rms"].mean()
    assert by_scale[2.0] > by_scale[1.0]


def _second_order(numerator, hz, q):
    """(numerator, s^2 + w/q s + w^2) with w = 2 pi hz."""
    w = 2 * np.pi * hz
    return np.asarray(numerator, dtype=float), np.array([1.0, w / q, w * w])


def iso_weighting(f3, f4, q4, step=None):
    """ISO 2631-1 Annex A as a scipy system, written here from Table A.2 (not the crate's code):
    band limit (high pass 0.4 Hz, low pass 100 Hz, Q = 1/sqrt 2), a-v transition
    (s + w3) w4^2 / (w3 (s^2 + w4/q4 s + w4^2)), optionally the upward step (f5, Q5, f6, Q6)."""
    q1, w2, w3, w4 = 1 / math.sqrt(2), 2 * np.pi * 100, 2 * np.pi * f3, 2 * np.pi * f4
    parts = [_second_order([1.0, 0.0, 0.0], 0.4, q1), _second_order([w2 * w2], 100, q1),
             _second_order(np.array([1.0, w3]) * w4 * w4 / w3, f4, q4)]
    if step:
        f5, q5, f6, q6 = step
        parts.append(_second_order(_second_order([], f5, q5)[1], f6, q6))
    num, den = np.array([1.0]), np.array([1.0])
    for n, d in parts:
        num, den = np.polymul(num, n), np.polymul(den, d)
    return signal.lti(num, den)


# The comfort output of each model and its weighting: W_k on the half car's seat, W_d on the
# roll model's lateral passenger acceleration (ISO 2631-1 Table A.2).
WEIGHTED_CASES = {
    "HalfCarPitch4DOF": ("seat.a", iso_weighting(12.5, 12.5, 0.63, (2.37, 0.91, 3.35, 0.91))),
    "Roll3DOF": ("passenger.lateral_acceleration", iso_weighting(2.0, 2.0, 0.63)),
}


@pytest.mark.parametrize("model", WEIGHTED_CASES)
def test_weighted_figure_of_a_half_car_and_a_roll_model(model):
    """With comfort.enabled, a_w_rms is finite and is the r.m.s. over [settle, settle + duration]
    of the comfort output weighted here with scipy (lsim of the Annex A filter from rest on the
    sampled output of a run from t = 0, trapezoid). Tolerance 3e-3: lsim interpolates the 1 ms
    samples linearly, a relative error of order (2 pi f dt)^2 / 12 per harmonic (3e-4 at 10 Hz,
    1.3e-3 at 20 Hz, where the roll model's lateral acceleration still has content)."""
    comfort, weighting = WEIGHTED_CASES[model]
    settle, duration, step = 1.0, 3.0, 1e-3
    road = {"random.class": 3, "vehicle.speed": 25.0, "random.seed": 7}
    paths = (fmu_path(model), fmu_path("RoadProfile"))
    row, _ = ride_studies.simulate(*paths, {"comfort.enabled": True}, road, duration, step, settle)
    _, full = ride_studies.simulate(*paths, {"comfort.enabled": True}, road, settle + duration,
                                    step, 0.0)
    t = np.arange(len(full[comfort])) * step
    _, a_w, _ = signal.lsim(weighting, full[comfort], t)
    window = t >= settle - step / 2
    expected = math.sqrt(integrate.trapezoid(a_w[window] ** 2, t[window]) / duration)
    whole_run = math.sqrt(integrate.trapezoid(a_w ** 2, t) / (settle + duration))
    print(f"{model}: a_w_rms {row['a_w_rms']:.6g}, scipy {expected:.6g}, "
          f"error {row['a_w_rms'] / expected - 1:+.2e}; with the settling {whole_run:.6g}")
    assert row["comfort_output"] == comfort
    assert math.isfinite(row["a_w_rms"]) and row["a_w_rms"] > 0
    assert row["a_w_rms"] == pytest.approx(expected, rel=3e-3)
    # the weighting matters here (the test would see a figure of the unweighted output)
    assert abs(row["a_rms"] / expected - 1) > 0.1
