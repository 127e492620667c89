"""Shared fixtures: the `dualeye` binary the module is compared with, and a sequence it renders once."""
import csv
import os
import subprocess
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def binary():
    """The dualeye binary of the same build (ctest sets DUALEYE_BINARY)."""
    path = os.environ.get("DUALEYE_BINARY")
    if not path or not Path(path).is_file():
        pytest.fail("DUALEYE_BINARY must name the build's dualeye binary (ctest sets it)")
    return path


def run_cli(binary, *args, check=True):
    """The binary's run: (exit code, stdout, stderr)."""
    done = subprocess.run([binary, *map(str, args)], capture_output=True, text=True, timeout=120)
    if check and done.returncode != 0:
        pytest.fail(f"dualeye {' '.join(map(str, args))}: exit {done.returncode}: {done.stderr}")
    return done.returncode, done.stdout, done.stderr


def cli_message(stderr):
    """What the CLI prints after 'dualeye: ' on its one error line."""
    lines = [line for line in stderr.splitlines() if line.startswith("dualeye: ")]
    assert len(lines) == 1, stderr
    return lines[0][len("dualeye: "):]


@pytest.fixture(scope="session")
def sequence(binary, tmp_path_factory):
    """`dualeye render --scenario pool --frames 10`: left/, right/, calib.yml, marker.yml, truth.csv. ctest
    renders it once for every file (DUALEYE_PYTHON_SEQUENCE); the tests only read it."""
    shared = os.environ.get("DUALEYE_PYTHON_SEQUENCE")
    if shared and (Path(shared) / "truth.csv").is_file():
        return Path(shared)
    out = tmp_path_factory.mktemp("pool")
    run_cli(binary, "render", "--scenario", "pool", "--frames", 10, "--out", out)
    return out


def read_truth(sequence):
    """truth.csv's rows: frame, time_s, x_mm, y_mm, z_mm (the marker in the left camera frame), qw..qz."""
    with open(sequence / "truth.csv") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
