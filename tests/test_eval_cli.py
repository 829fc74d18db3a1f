"""`amco eval scenarios` as a user runs it: real episodes on the process pool and on a local Ray instance."""

from __future__ import annotations

import csv
import json
import signal
import subprocess
import sys
import time

import numpy
import pytest
import yaml

from .conftest import ROOT, run_amco
from .test_cli import one_line_error

#: one pytest-xdist worker runs this module: its module fixtures are built once
pytestmark = pytest.mark.xdist_group("eval_cli")

TINY = ["eval", "scenarios", "--methods", "inbuilt,amco", "--scenarios", "two_patch", "--trials", "1", "--quick",
        "--set", "episode.time_limit_s=3", "--workers", "2"]


def check_outputs(out, executor: str) -> list[dict]:
    for name in ("config.yaml", "eval.yaml", "episodes.jsonl", "results.csv", "report.md", "figures/two_patch.png"):
        assert (out / name).is_file(), name
    recs = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert sorted(r["method"] for r in recs) == ["amco", "inbuilt"]
    for r in recs:
        assert r["scenario"] == "two_patch" and r["seed"] == 0 and r["error"] is None
        assert r["failure"] == "timeout" and r["success"] is False and r["time_limit_s"] == 3.0
        assert r["hash_seed"] == "0"  # the simulator's textures, hence the episode, are the same on every run
        for key in ("normalized_trajectory_length", "imu_energy_density", "vibration_cost", "wall_s", "track"):
            assert key in r
        assert len(r["track"]["x"]) == len(r["track"]["gait"]) == 31  # 151 steps, every 5th
    rows = list(csv.DictReader((out / "results.csv").open()))
    assert [(r["scenario"], r["method"], r["n"]) for r in rows] == [("two_patch", m, "1") for m in ("inbuilt", "amco")]
    report = (out / "report.md").read_text()
    assert "## two_patch" in report and "(figures/two_patch.png)" in report and "Quick run" in report
    assert f"{executor} × 2 ran 2" in report
    sw = yaml.safe_load((out / "eval.yaml").read_text())["runs"][-1]["software"]
    assert sw["numpy"] == numpy.__version__ and sw["pybullet"] and sw["scikit-learn"]  # what produced the episodes
    assert isinstance(sw["modified"], list)
    assert (out / "figures" / "two_patch.png").stat().st_size > 10_000
    assert not list(out.glob(".*.tmp*"))
    return recs


@pytest.fixture(scope="module")
def process_eval(tmp_path_factory):
    out = tmp_path_factory.mktemp("eval") / "process"
    proc = run_amco(*TINY, "--out", str(out))
    return out, proc


def test_tiny_eval_on_the_process_pool_then_resume(process_eval):
    out, proc = process_eval
    assert proc.returncode == 0, proc.stderr
    recs = check_outputs(out, "process")
    assert len({r["worker"] for r in recs}) == 2  # two workers, one episode each
    assert "AMCO" in proc.stdout and "2 episodes in" in proc.stdout
    again = run_amco("eval", "scenarios", "--resume", str(out))
    assert again.returncode == 0, again.stderr
    assert "0 episodes in" in again.stdout and "2 already recorded" in again.stdout
    assert len((out / "episodes.jsonl").read_text().splitlines()) == 2


def test_tiny_eval_on_a_local_ray_instance_gives_the_same_episodes(tmp_path, process_eval):
    pytest.importorskip("ray")
    out = tmp_path / "eval"
    proc = run_amco(*TINY, "--executor", "ray", "--out", str(out), timeout=300)  # Ray starts slowly on 2 cores
    assert proc.returncode == 0, proc.stderr
    recs = check_outputs(out, "ray")
    assert len({r["worker"] for r in recs}) == 2  # two actors, each with its own backend
    # the same seed gives the same episode whichever executor ran it
    keys = ("normalized_trajectory_length", "imu_energy_density", "vibration_cost", "steps", "frames", "track")
    ours = {r["method"]: {k: r[k] for k in keys} for r in recs}
    ref = {r["method"]: {k: r[k] for k in keys}
           for r in map(json.loads, (process_eval[0] / "episodes.jsonl").read_text().splitlines())}
    assert ours == ref


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--methods", "amco,nope"], "unknown method 'nope'"),
        (["--scenarios", "scenario9"], "unknown scenario 'scenario9'"),
        (["--trials", "0"], "--trials 0"),
        (["--executor", "dask"], "--executor 'dask'"),
        (["--address", "10.0.0.1:6379"], "use it with --executor ray"),
        (["--resume", "somewhere"], "give one of them"),
    ],
)
def test_eval_usage_errors(tmp_path, args, needle):
    one_line_error(run_amco("eval", "scenarios", "--out", str(tmp_path / "e"), *args), 2, needle)
    assert not (tmp_path / "e").exists()


def test_resume_needs_an_eval_directory(tmp_path):
    one_line_error(run_amco("eval", "scenarios", "--resume", str(tmp_path)), 2, "not an eval directory")


def test_ctrl_c_keeps_what_finished_and_says_how_to_resume(tmp_path):
    out = tmp_path / "eval"
    proc = subprocess.Popen(
        [sys.executable, "-c", "from amco_cli.app.cli import main; main()", "eval", "scenarios", "--methods", "ganav",
         "--scenarios", "flat", "--trials", "4", "--set", "episode.time_limit_s=4", "--workers", "1",
         "--out", str(out)],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    log = out / "episodes.jsonl"
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline and not (log.is_file() and log.read_text().count("\n") >= 1):
        time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr and f"--resume {out}" in stderr
    recs = [json.loads(line) for line in log.read_text().splitlines()]
    assert 1 <= len(recs) < 4 and all(r["failure"] == "timeout" for r in recs)  # nothing half-done is recorded
    assert "interrupted: true" in (out / "eval.yaml").read_text() and (out / "report.md").is_file()


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_tiny_eval_on_a_ray_cluster_of_two_nodes_gives_the_same_episodes(tmp_path, process_eval):
    """A head and one worker node started the way a real cluster is (ray start), on 127.0.0.1 only."""
    import os
    import shutil
    import subprocess

    pytest.importorskip("ray")
    ray_cli = shutil.which("ray")
    if ray_cli is None:
        pytest.skip("the ray command is not on PATH")
    port = _free_port()
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0", "OMP_NUM_THREADS": "1"}
    common = ["--num-cpus=1", "--node-ip-address=127.0.0.1", "--disable-usage-stats"]
    try:
        subprocess.run([ray_cli, "start", "--head", f"--port={port}", "--include-dashboard=false",
                        "--object-store-memory=80000000", *common], check=True, env=env, capture_output=True,
                       timeout=120)
        subprocess.run([ray_cli, "start", f"--address=127.0.0.1:{port}", "--object-store-memory=80000000", *common],
                       check=True, env=env, capture_output=True, timeout=120)
        out = tmp_path / "eval"
        proc = run_amco(*TINY, "--executor", "ray", "--address", f"127.0.0.1:{port}", "--out", str(out), timeout=300)
        assert proc.returncode == 0, proc.stderr
    finally:
        subprocess.run([ray_cli, "stop", "--force"], env=env, capture_output=True, timeout=120)
    recs = check_outputs(out, "ray")
    keys = ("normalized_trajectory_length", "imu_energy_density", "vibration_cost", "steps", "frames", "track")
    ours = {r["method"]: {k: r[k] for k in keys} for r in recs}
    ref = {r["method"]: {k: r[k] for k in keys}
           for r in map(json.loads, (process_eval[0] / "episodes.jsonl").read_text().splitlines())}
    assert ours == ref
