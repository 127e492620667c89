"""The loaders read what the binary reads: a config's keys over the defaults, its rig.T_H_cam, image sizes."""
import numpy as np
import pytest

import dualeye
from conftest import cli_message, run_cli


def test_config_file_keys_over_the_defaults(tmp_path):
    path = tmp_path / "config.yml"
    path.write_text("ga: {population: 32, seed: 7}\nfitness: {detect_threshold: 0.5}\nbackend: cpu\n"
                    "search: {z_mm: [300, 900]}\n"
                    "rig: {T_H_cam: {translation_mm: [100, 0, 50], rpy_deg: [0, 0, 0]}}\n")
    loaded = dualeye.load_tracker_config(str(path))
    defaults = dualeye.TrackerConfig()
    assert (loaded.config.ga.population, loaded.config.ga.seed) == (32, 7)
    assert loaded.config.ga.islands == defaults.ga.islands
    assert loaded.config.fitness.detect_threshold == 0.5 and loaded.config.backend == "cpu"
    assert loaded.config.search.z_mm == (300.0, 900.0) and loaded.config.search.x_mm == defaults.search.x_mm
    np.testing.assert_allclose(loaded.T_H_cam.translation_mm, [100, 0, 50])
    # rpy [0, 0, 0] is the default mounting: cam z = H x.
    np.testing.assert_allclose(loaded.T_H_cam.rotation_matrix() @ [0, 0, 1], [1, 0, 0], atol=1e-12)


def test_config_without_rig_has_no_T_H_cam(tmp_path):
    path = tmp_path / "config.yml"
    path.write_text("ga: {population: 32}\n")
    assert dualeye.load_tracker_config(str(path)).T_H_cam is None


def test_unknown_config_key_is_the_clis_usage_error(binary, sequence, tmp_path):
    path = tmp_path / "config.yml"
    path.write_text("ga: {populations: 32}\n")
    code, _, stderr = run_cli(binary, "track", "--calib", sequence / "calib.yml", "--marker", sequence / "marker.yml",
                              "--config", path, "--left", sequence / "left" / "%04d.png",
                              "--right", sequence / "right" / "%04d.png", "--out", tmp_path / "poses.csv", check=False)
    assert code == 2
    with pytest.raises(dualeye.UsageError) as raised:
        dualeye.load_tracker_config(str(path))
    assert str(raised.value) == cli_message(stderr)


def test_check_image_size_fills_and_checks(sequence):
    calib = str(sequence / "calib.yml")
    rig = dualeye.load_calibration(calib)
    width, height = rig.left.width_px, rig.left.height_px
    assert (width, height) == (640, 480)
    dualeye.check_image_size(rig, calib, width, height)
    with pytest.raises(dualeye.UsageError, match="calib.yml"):
        dualeye.check_image_size(rig, calib, width // 2, height)
    unsized = dualeye.StereoRig()
    unsized.left, unsized.right = rig.left, rig.right
    unsized.left.width_px = unsized.left.height_px = 0
    unsized.right.width_px = unsized.right.height_px = 0
    dualeye.check_image_size(unsized, calib, width, height)
    assert (unsized.left.width_px, unsized.right.height_px) == (width, height)


def test_marker_file_is_read_as_written(sequence):
    marker = dualeye.load_marker(str(sequence / "marker.yml"))
    assert len(marker.spheres) == 3
    assert {s.color for s in marker.spheres} <= {c.name for c in marker.classes}
    assert all(s.diameter_mm > 0 and s.center_marker_mm.shape == (3,) for s in marker.spheres)
