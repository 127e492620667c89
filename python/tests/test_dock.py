"""run_dock is `dualeye dock`'s loop: the same scenario and seed give the same run."""
import csv
import subprocess

import numpy as np

import dualeye

# pool-docking seed 1 docks at about 7 s (simulated); the run is cut soon after, to keep the suite short.
DURATION_S = 7.5


def test_run_dock_docks_as_the_cli_does(binary, tmp_path):
    out = tmp_path / "dock"
    # The CLI runs beside the module's run (which releases the GIL), so the two take the time of one.
    cli = subprocess.Popen([binary, "dock", "--scenario", "pool-docking", "--seed", "1", "--duration", str(DURATION_S),
                            "--out", str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    result = dualeye.run_dock("pool-docking", seed=1, duration_s=DURATION_S)
    stdout, stderr = cli.communicate(timeout=300)
    assert cli.returncode == 0, stderr

    assert result.docked and result.time_to_dock_s is not None and result.time_to_dock_s < DURATION_S
    assert stdout.splitlines()[0] == f"{result.scenario}: {result.summary}"
    with open(out / "run.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == result.frames == len(result.time_s) == len(result.state)
    assert [row["state"] for row in rows] == result.state
    # run.csv prints two decimals.
    np.testing.assert_allclose(result.truth, [[float(row[k]) for k in ("true_x_mm", "true_y_mm", "true_z_mm",
                                                                        "true_yaw_deg")] for row in rows], atol=0.006)
    np.testing.assert_allclose(result.estimate[:, 0], [float(row["est_x_mm"]) for row in rows], atol=0.006)
    np.testing.assert_allclose(result.rod_depth_mm, [float(row["rod_depth_mm"]) for row in rows], atol=0.006)
    assert result.detected.dtype == bool and result.estimate.shape == (result.frames, 4)
