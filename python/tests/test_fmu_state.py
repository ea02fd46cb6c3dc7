"""fmi2Get/SetFMUstate and (de)serialization reproduce the continuation bit for bit, in the
same instance, another instance and another process; corrupted blobs are refused."""
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import master
from conftest import RecordingSlave, Slave, model_identifiers
from fmu_info import Info

DT, N = 1e-2, 50  # 0.5 s: the kinked road acts on both halves


def drive(slave, info, k0, n):
    """n steps from step k0 along the kinked roads (heights and rate inputs as values)."""
    roads, rows = master.kinked_roads(info), []
    for k in range(k0, k0 + n):
        t0, t1 = k * DT, (k + 1) * DT
        for road, h in zip(roads, info.heights):
            slave.set_named({h: road(t0)})
            if info.rate_of(h):
                slave.set_named({info.rate_of(h): (road(t1) - road(t0)) / DT})
        slave.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=DT)
        rows.append(slave.get(*info.outputs))
    return np.array(rows)


def started(model_identifier, cls=Slave):
    info = Info(model_identifier)
    slave = cls(model_identifier).initialize()
    drive(slave, info, 0, N)
    return slave, info


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_set_state_reproduces_continuation(model_identifier):
    slave, info = started(model_identifier)
    try:
        state = slave.fmu.getFMUstate()
        first = drive(slave, info, N, N)
        slave.fmu.setFMUstate(state)
        again = drive(slave, info, N, N)
        assert np.array_equal(first, again)
        assert np.any(first != 0)
        slave.fmu.freeFMUstate(state)
    finally:
        slave.close()


def serialized(model_identifier):
    slave, info = started(model_identifier)
    try:
        blob = slave.fmu.serializeFMUstate(slave.fmu.getFMUstate())
        return blob, drive(slave, info, N, N)
    finally:
        slave.close()


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_deserialized_state_continues_in_another_instance(model_identifier):
    blob, expected = serialized(model_identifier)
    info = Info(model_identifier)
    other = Slave(model_identifier, instance_name="other")
    try:
        other.fmu.setFMUstate(other.fmu.deSerializeFMUstate(blob))
        assert np.array_equal(drive(other, info, N, N), expected)
    finally:
        other.close()


CHILD = """
import sys
import numpy as np
sys.path.insert(0, {tests!r})
from conftest import Slave
from fmu_info import Info
from test_fmu_state import drive, N
slave = Slave({model!r}, instance_name="child")
slave.fmu.setFMUstate(slave.fmu.deSerializeFMUstate(open({blob!r}, "rb").read()))
np.save({out!r}, drive(slave, Info({model!r}), N, N))
slave.close()
"""


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_deserialized_state_continues_in_another_process(model_identifier):
    blob, expected = serialized(model_identifier)
    with tempfile.TemporaryDirectory() as tmp:
        blob_file, out = pathlib.Path(tmp, "state.bin"), str(pathlib.Path(tmp, "out.npy"))
        blob_file.write_bytes(blob)
        tests = str(pathlib.Path(__file__).parent)
        script = CHILD.format(tests=tests, model=model_identifier, blob=str(blob_file), out=out)
        subprocess.run([sys.executable, "-c", script], check=True, cwd=tests, timeout=120)
        assert np.array_equal(np.load(out), expected)


def corrupted_blobs(model_identifier, blob):
    flipped = bytearray(blob)
    flipped[len(blob) // 2] ^= 0x01
    yield "truncated", blob[:-1]
    yield "flipped", bytes(flipped)
    for other in model_identifiers():
        if other != model_identifier:
            yield f"from {other}", serialized(other)[0]


@pytest.mark.parametrize("model_identifier", model_identifiers())
def test_corrupted_blobs_are_refused(model_identifier):
    blob, _ = serialized(model_identifier)
    cases = list(corrupted_blobs(model_identifier, blob))
    assert len(cases) >= 2
    for label, bad in cases:
        slave = RecordingSlave(model_identifier)
        try:
            with pytest.raises(FMICallException) as refused:
                slave.fmu.deSerializeFMUstate(bad)
            assert refused.value.status == 3, label
            assert any("fmi2DeSerializeFMUstate" in m for m in slave.log.errors()), label
            slave.fmu.reset()  # the process and the instance survive
            slave.initialize()
            slave.step(DT)
        finally:
            slave.close()
