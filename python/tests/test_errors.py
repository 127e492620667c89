"""Bad input raises the documented exception with the text the CLI prints after 'dualeye: '."""
import numpy as np
import pytest

import dualeye
from conftest import cli_message, run_cli


def cli_failure(binary, *args):
    code, _, stderr = run_cli(binary, *args, check=False)
    return code, cli_message(stderr)


def test_missing_calibration_file_is_the_clis_usage_error(binary, sequence, tmp_path):
    missing = str(tmp_path / "missing.yml")
    code, message = cli_failure(binary, "track", "--calib", missing, "--marker", sequence / "marker.yml",
                                "--left", sequence / "left" / "%04d.png", "--right", sequence / "right" / "%04d.png",
                                "--out", tmp_path / "poses.csv")
    assert code == 2
    with pytest.raises(dualeye.UsageError) as raised:
        dualeye.load_calibration(missing)
    assert str(raised.value) == message
    with pytest.raises(ValueError):  # UsageError is a ValueError
        dualeye.load_tracker_setup(missing, str(sequence / "marker.yml"))


def test_marker_with_a_bad_key_is_the_clis_usage_error(binary, sequence, tmp_path):
    marker = tmp_path / "marker.yml"
    marker.write_text((sequence / "marker.yml").read_text() + "radius_mm: 20\n")
    code, message = cli_failure(binary, "track", "--calib", sequence / "calib.yml", "--marker", marker,
                                "--left", sequence / "left" / "%04d.png", "--right", sequence / "right" / "%04d.png",
                                "--out", tmp_path / "poses.csv")
    assert code == 2
    assert "radius_mm" in message
    with pytest.raises(dualeye.UsageError) as raised:
        dualeye.load_marker(str(marker))
    assert str(raised.value) == message


def test_unreadable_image_is_an_input_error(tmp_path):
    not_an_image = tmp_path / "frame.png"
    not_an_image.write_text("no pixels here")
    with pytest.raises(dualeye.InputError, match="frame.png: is not a PNG, JPEG, BMP, TIFF or PNM image"):
        dualeye.read_image(str(not_an_image))
    with pytest.raises(dualeye.InputError, match="missing.png: cannot open"):
        dualeye.read_image(str(tmp_path / "missing.png"))


@pytest.fixture(scope="module")
def tracker_and_frame(sequence):
    tracker = dualeye.Tracker(*dualeye.load_tracker_setup(str(sequence / "calib.yml"), str(sequence / "marker.yml")))
    return tracker, dualeye.read_image(str(sequence / "left" / "0000.png"))


@pytest.mark.parametrize("argument", ["left", "right"])
@pytest.mark.parametrize("bad", [
    lambda image: image.astype(np.float32),                # wrong dtype
    lambda image: image[:, :, 0],                          # grey: wrong shape
    lambda image: np.ascontiguousarray(image[:, :, ::-1][:, :, :2]),  # two channels
    lambda image: image[:, ::-1],                          # columns reversed: not packed
    lambda image: image[:, ::2],                           # every other column: not packed
    lambda image: image[::-1],                             # rows bottom to top
], ids=["float32", "grey", "two-channels", "reversed-columns", "strided-columns", "reversed-rows"])
def test_bad_frame_is_a_value_error_naming_the_argument(tracker_and_frame, argument, bad):
    tracker, image = tracker_and_frame
    frames = {"left": image, "right": image, argument: bad(image)}
    with pytest.raises(ValueError, match=f"^{argument}: must be a uint8 numpy array \\(height, width, 3\\)"):
        tracker.track(frames["left"], frames["right"])


def test_frame_of_another_size_is_the_engines_value_error(tracker_and_frame):
    tracker, image = tracker_and_frame
    with pytest.raises(ValueError):
        tracker.track(image[:100], image)


def test_bad_config_value_names_the_key(sequence):
    setup = dualeye.load_tracker_setup(str(sequence / "calib.yml"), str(sequence / "marker.yml"))
    config = setup.config
    config.ga.selection_rate = 2.0
    with pytest.raises(ValueError, match="ga.selection_rate"):
        dualeye.Tracker(setup.rig, setup.marker, config)


def test_unknown_dock_scenario_is_the_clis_usage_error(binary, tmp_path):
    code, message = cli_failure(binary, "dock", "--scenario", "no-such-pool", "--out", tmp_path / "dock")
    assert code == 2
    with pytest.raises(dualeye.UsageError) as raised:
        dualeye.run_dock("no-such-pool")
    assert str(raised.value) == message
