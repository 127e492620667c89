"""python/examples/track_sequence.py runs on a rendered sequence and follows its truth."""
import csv
import importlib.util
import io
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import read_truth

EXAMPLE = Path(os.environ.get("DUALEYE_PYTHON_EXAMPLES", Path(__file__).parents[1] / "examples")) / "track_sequence.py"
HAVE_MATPLOTLIB = importlib.util.find_spec("matplotlib") is not None


def run_example(*args):
    done = subprocess.run([sys.executable, str(EXAMPLE), *map(str, args)], capture_output=True, text=True,
                          env=os.environ, timeout=120)
    assert done.returncode == 0, done.stderr
    return list(csv.DictReader(io.StringIO(done.stdout)))


def test_example_prints_z_close_to_the_truth(sequence):
    rows = run_example(sequence)
    truth = read_truth(sequence)
    assert len(rows) == len(truth)
    errors = [abs(float(row["z_mm"]) - t["z_mm"]) for row, t in zip(rows, truth)]
    assert all(row["detected"] == "1" for row in rows)
    assert np.median(errors[3:]) < 3.0  # frames 0-2: the cold start, as in test_tracker


@pytest.mark.skipif(not HAVE_MATPLOTLIB, reason="matplotlib is not installed (optional: python3-matplotlib)")
def test_example_plots_z(sequence, tmp_path):
    run_example(sequence, "--plot", tmp_path / "z.png")
    assert (tmp_path / "z.png").read_bytes().startswith(b"\x89PNG")
