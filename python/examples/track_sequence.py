"""Track a stereo image sequence and plot the marker's distance over time.

    python3 track_sequence.py SEQUENCE_DIR [--plot z.png]

SEQUENCE_DIR holds left/%04d.png, right/%04d.png, calib.yml and marker.yml, as `dualeye render` writes them.
Prints time_s,z_mm,fitness,detected per frame; --plot also draws z over time (needs matplotlib).
"""
import argparse
from pathlib import Path

import dualeye

FPS = 30.0  # an image sequence carries no times; a camera's would be cv2.CAP_PROP_POS_MSEC / 1000


def track(folder):
    """(time_s, z_mm, fitness, detected) per frame: z is the marker's distance along the left camera's axis."""
    tracker = dualeye.Tracker(*dualeye.load_tracker_setup(str(folder / "calib.yml"), str(folder / "marker.yml")))
    rows = []
    for i, left_file in enumerate(sorted((folder / "left").glob("*.png"))):
        left = dualeye.read_image(str(left_file))  # numpy (h, w, 3) BGR; cv2.imread gives the same
        right = dualeye.read_image(str(folder / "right" / left_file.name))
        result = tracker.track(left, right, time_s=i / FPS)
        rows.append((i / FPS, result.T_cam_marker.translation_mm[2], result.fitness, result.detected))
    return rows


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt
    time_s, z_mm = [r[0] for r in rows], [r[1] for r in rows]
    plt.plot(time_s, z_mm, marker=".")
    plt.xlabel("time (s)")
    plt.ylabel("marker z in the left camera frame (mm)")
    plt.savefig(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sequence", type=Path)
    parser.add_argument("--plot", help="write a PNG of z over time here")
    args = parser.parse_args()
    rows = track(args.sequence)
    print("time_s,z_mm,fitness,detected")
    for time_s, z_mm, fitness, detected in rows:
        print(f"{time_s:.4f},{z_mm:.2f},{fitness:.4f},{int(detected)}")
    if args.plot:
        plot(rows, args.plot)


if __name__ == "__main__":
    main()
