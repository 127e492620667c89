"""Tracking a rendered sequence from numpy frames: against the renderer's truth, and views against copies."""
import math

import numpy as np
import pytest

import dualeye
from conftest import read_truth

# Frames 0-2 are the cold start (the GA converging from the whole search box), so they are left out; the
# binary's own tests hold `track` to 3 mm on this scenario too.
SETTLED_FROM = 3
MEDIAN_POSITION_TOLERANCE_MM = 3.0


def frames(sequence):
    count = len(list((sequence / "left").glob("*.png")))
    for i in range(count):
        yield (dualeye.read_image(str(sequence / "left" / f"{i:04d}.png")),
               dualeye.read_image(str(sequence / "right" / f"{i:04d}.png")))


def make_tracker(sequence):
    return dualeye.Tracker(*dualeye.load_tracker_setup(str(sequence / "calib.yml"), str(sequence / "marker.yml")))


def pose_tuple(result):
    return (result.T_cam_marker.rotation, tuple(result.T_cam_marker.translation_mm), result.fitness,
            result.generations, result.evaluations)


def test_tracks_the_rendered_sequence_within_tolerance(sequence):
    tracker = make_tracker(sequence)
    truth = read_truth(sequence)
    errors = []
    for (left, right), row in zip(frames(sequence), truth):
        result = tracker.track(left, right, time_s=row["time_s"])
        true_mm = np.array([row["x_mm"], row["y_mm"], row["z_mm"]])
        errors.append(float(np.linalg.norm(result.T_cam_marker.translation_mm - true_mm)))
        assert result.detected
        assert result.times.frame_ms > 0 and result.generations > 0 and result.evaluations > 0
        assert result.uncertainty.sigma_mm.shape == (3,)
    median = float(np.median(errors[SETTLED_FROM:]))
    print(f"median position error over frames {SETTLED_FROM}-{len(errors) - 1}: {median:.2f} mm")
    assert median < MEDIAN_POSITION_TOLERANCE_MM


def test_T_H_marker_is_T_H_cam_times_T_cam_marker(sequence):
    tracker = make_tracker(sequence)
    left, right = next(frames(sequence))
    result = tracker.track(left, right)
    expected = tracker.rig.T_H_cam.matrix() @ result.T_cam_marker.matrix()
    np.testing.assert_allclose(result.T_H_marker.matrix(), expected, atol=1e-9)


def test_a_strided_view_tracks_as_a_copy(sequence):
    """The left half of a side-by-side array (rows 2 * width * 3 bytes apart) is used in place, and gives exactly
    what a packed copy gives with the same seed."""
    on_views, on_copies = make_tracker(sequence), make_tracker(sequence)
    for left, right in frames(sequence):
        both = np.concatenate([left, right], axis=1)
        width = left.shape[1]
        left_view, right_view = both[:, :width], both[:, width:]
        assert not left_view.flags.c_contiguous and left_view.strides[0] == 2 * left.strides[0]
        assert pose_tuple(on_views.track(left_view, right_view)) == \
            pose_tuple(on_copies.track(left_view.copy(), right_view.copy()))


def test_config_attributes_reach_the_tracker(sequence):
    setup = dualeye.load_tracker_setup(str(sequence / "calib.yml"), str(sequence / "marker.yml"))
    config = setup.config
    config.ga.population = 24
    config.ga.islands = 2
    config.backend = "cpu"
    tracker = dualeye.Tracker(setup.rig, setup.marker, config)
    assert tracker.config.ga.population == 24 and tracker.config.ga.islands == 2
    assert tracker.backend_name != ""
    left, right = next(frames(sequence))
    assert tracker.track(left, right).generations > 0


def test_transform_names_its_frames():
    half_turn_z = dualeye.Transform((0.0, 0.0, 0.0, 1.0), np.array([1.0, 2.0, 3.0]))
    np.testing.assert_allclose(half_turn_z.apply(np.array([1.0, 0.0, 0.0])), [0.0, 2.0, 3.0], atol=1e-12)
    identity = (half_turn_z * half_turn_z.inverse()).matrix()
    np.testing.assert_allclose(identity, np.eye(4), atol=1e-12)
    q = dualeye.Transform((-2.0, 0.0, 0.0, 0.0)).rotation
    assert q == (1.0, 0.0, 0.0, 0.0)  # normalised, w >= 0
    assert isinstance(half_turn_z.rotation, tuple)
    with pytest.raises(ValueError, match="rotation"):
        dualeye.Transform((0.0, 0.0, 0.0, 0.0))
    assert math.isclose(float(np.linalg.det(half_turn_z.rotation_matrix())), 1.0)
