"""The same sweep here, on `local:2` and on an external Dask scheduler with two workers
(started by the test on 127.0.0.1, killed at the end) gives the same designs.csv, byte for
byte; killing a worker mid-run loses no row and duplicates none; a re-run resumes."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from nutarm.design import ResumeError, sweep

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
TIMEOUT = 60.0

SWEEP = f"""[family]
kind = "nut_arm"
[variables]
L0 = [0.3, 0.7]
L1 = [0.8, 1.4]
travel = [0.4, 1.2]
[sampling]
method = "sobol"
count = 12
seed = 3
[tasks]
scenes = ["{ROOT}/scenes/flange.toml", "{ROOT}/scenes/under_shelf.toml"]
"""


@pytest.fixture
def sweep_file(tmp_path) -> Path:
    p = tmp_path / "sweep.toml"
    p.write_text(SWEEP)
    return p


@pytest.fixture(scope="module")
def local_csv(tmp_path_factory) -> bytes:
    folder = tmp_path_factory.mktemp("local")
    p = folder / "sweep.toml"
    p.write_text(SWEEP)
    sweep(p, out=folder / "out", chunk=2)
    return (folder / "out" / "designs.csv").read_bytes()


def _wait_for(path: Path, proc: subprocess.Popen) -> dict:
    end = time.monotonic() + TIMEOUT
    while time.monotonic() < end:
        if proc.poll() is not None:
            raise RuntimeError(f"dask scheduler exited with {proc.returncode}")
        if path.exists() and path.stat().st_size:
            try:
                return json.loads(path.read_text())
            except json.JSONDecodeError:
                pass
        time.sleep(0.1)
    raise TimeoutError("the scheduler wrote no scheduler file")


@pytest.fixture
def cluster(tmp_path):
    """A `dask scheduler` and two `dask worker`s (no nanny: killing one kills its
    process) on 127.0.0.1; every process is ended at the end."""
    from dask.distributed import Client

    info = tmp_path / "scheduler.json"
    common = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "cwd": tmp_path}
    procs = [
        subprocess.Popen(
            [
                BIN / "dask",
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                "0",
                "--no-dashboard",
                "--scheduler-file",
                info,
            ],
            **common,
        )
    ]
    try:
        address = _wait_for(info, procs[0])["address"]
        for _ in range(2):
            procs.append(
                subprocess.Popen(
                    [
                        BIN / "dask",
                        "worker",
                        address,
                        "--nthreads",
                        "1",
                        "--no-nanny",
                        "--no-dashboard",
                        "--host",
                        "127.0.0.1",
                    ],
                    **common,
                )
            )
        with Client(address, timeout=TIMEOUT) as c:
            c.wait_for_workers(2, timeout=TIMEOUT)
        yield address, procs[1:]
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
            p.wait(timeout=TIMEOUT)


def test_local_cluster_gives_the_same_table(sweep_file, tmp_path, local_csv):
    sweep(sweep_file, out=tmp_path / "out", dask="local:2", chunk=2)
    assert (tmp_path / "out" / "designs.csv").read_bytes() == local_csv


def test_external_scheduler_gives_the_same_table(sweep_file, tmp_path, local_csv, cluster):
    address, _ = cluster
    sweep(sweep_file, out=tmp_path / "out", dask=address, chunk=2)
    assert (tmp_path / "out" / "designs.csv").read_bytes() == local_csv


def test_a_killed_worker_loses_no_row_and_duplicates_none(sweep_file, tmp_path, local_csv, cluster):
    address, workers = cluster
    killed = []

    def kill_after_first_chunk(p):
        if not killed:
            os.kill(workers[0].pid, signal.SIGKILL)
            killed.append(p.chunks_done)

    result = sweep(
        sweep_file, out=tmp_path / "out", dask=address, chunk=1, progress=kill_after_first_chunk
    )
    assert killed and workers[0].wait(timeout=TIMEOUT) == -signal.SIGKILL
    text = (tmp_path / "out" / "designs.csv").read_bytes()
    assert text == local_csv
    ids = [line.split(b",")[0] for line in text.splitlines()[1:]]
    assert ids == [str(i).encode() for i in range(12)] and len(result.rows) == 12


def test_a_rerun_resumes_from_the_finished_chunks(sweep_file, tmp_path, local_csv):
    out = tmp_path / "out"
    sweep(sweep_file, out=out, chunk=2)
    chunks = sorted((out / "chunks").glob("*.npy"))
    assert len(chunks) == 6
    # Lose two chunks (a run stopped early); mark the others to see that they are kept.
    chunks[1].unlink()
    chunks[4].unlink()
    stamp = {p: p.stat().st_mtime_ns for p in chunks if p.exists()}
    done = []
    sweep(sweep_file, out=out, chunk=2, progress=lambda p: done.append(p.chunks_done))
    assert done == [5, 6]  # only the two missing chunks ran
    assert all(p.stat().st_mtime_ns == t for p, t in stamp.items())
    assert (out / "designs.csv").read_bytes() == local_csv
    # Another sweep into the same folder is refused, not mixed in.
    sweep_file.write_text(SWEEP.replace("seed = 3", "seed = 4"))
    with pytest.raises(ResumeError, match="another sweep"):
        sweep(sweep_file, out=out, chunk=2)
    np.testing.assert_equal(len(list((out / "chunks").glob("*.npy"))), 6)
