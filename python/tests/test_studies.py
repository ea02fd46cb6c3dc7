"""ride_studies on a 2-worker Dask LocalCluster: each grid point's figures equal, bit for bit,
those of a serial run of the same co-simulation; refused points are reported in their rows with
the FMU's message while the others complete; the CLI against a scheduler address."""
import math
import os
import re
import shlex
import subprocess
import sys

import pandas as pd
import pytest

from conftest import FMU_DIR, ROOT, fmu_path

try:
    import ride_studies
except ImportError:  # not installed (scripts/setup.sh --python installs it): use the source
    sys.path.insert(0, str(ROOT / "python" / "ride_studies"))
    import ride_studies

from ride_studies import Study, run, run_serial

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


def test_readme_study_command_runs(client, tmp_path):
    """The README's example command, shortened (later options win in argparse) and sent to the
    test's cluster: every point completes and the CSV has the figures the README lists."""
    readme = (ROOT / "README.md").read_text()
    line = re.search(r"^    (\.venv/bin/python -m ride_studies run .*)$", readme, re.M).group(1)
    args = shlex.split(line)[1:] + ["--duration", "0.3", "--settle", "0.1", "--no-progress",
                                    "--scheduler", client.cluster.scheduler_address,
                                    "--out", str(tmp_path / "example.csv")]
    done = subprocess.run([sys.executable] + args, capture_output=True, text=True, cwd=ROOT,
                          env={**os.environ, "PYTHONPATH": str(ROOT / "python" / "ride_studies")})
    assert done.returncode == 0, done.stderr
    df = pd.read_csv(tmp_path / "example.csv")
    assert len(df) == 24 and df["error"].isna().all()
    for column in ("a_rms", "load_ratio[tire.force]", "max_abs[suspension.deflection]", "a_w_rms"):
        assert column in df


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
