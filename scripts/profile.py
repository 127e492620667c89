#!/usr/bin/env python3
"""The throughput profile: `dualeye bench` per backend and population, and the wide search's time per frame.

Usage: scripts/profile.py DUALEYE OUT_DIR [--backends LIST] [--populations LIST] [--min-time S] [--device D]
                          [--wide-populations LIST] [--wide-frames N]
Writes OUT_DIR/profile.json (every number measured), OUT_DIR/summary.md (the same as markdown tables) and the
runs' own files (bench.json, the wide runs' poses). Absolute numbers are recorded, never checked; the exit code
is 1 only when a ratio of this run is below its floor: simd's evaluations/s under SIMD_FLOOR times the
reference's at the same population, or a backend's fitness farther from the reference's than the bench's
tolerance (vulkan: 2e-3, engine/fitness/agreement.hpp; simd: 0). A requested vulkan that found no device is
recorded as absent and its checks are skipped. A run that fails stops it with one `profile:` line (exit 1).
ctest runs it as `ci_profile` (tests/CMakeLists.txt) and
scripts/gpu-check.sh on a GPU machine; docs/performance.md, "The CI profile", says why the floor is what it is.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

# simd is ≈ 20x the reference on an idle 2-core machine and measured 5.2 to 8.4x while it ran other jobs
# (docs/performance.md, "The CI profile"); below 3x it has lost its vectors or its threads, not its clock.
SIMD_FLOOR = 3.0


def int_list(text):
    return [int(n) for n in text.split(",") if n]


def parse_args():
    p = argparse.ArgumentParser(description="dualeye's throughput profile (docs/performance.md)")
    p.add_argument("dualeye")
    p.add_argument("out")
    p.add_argument("--backends", default="reference,simd,vulkan")
    p.add_argument("--populations", type=int_list, default=[60, 16384])
    p.add_argument("--min-time", default="0.2", help="bench's seconds of calls per row")
    p.add_argument("--device", default="", help="Vulkan device for bench and the wide search (index or name)")
    p.add_argument("--wide-populations", type=int_list, default=[16384])
    p.add_argument("--wide-frames", type=int, default=6)
    return p.parse_args()


def run(command, log):
    """Runs command with its output in log; returns the exit code and stderr's lines."""
    with open(log, "w") as out:
        result = subprocess.run(command, stdout=out, stderr=subprocess.PIPE, text=True)
        out.write(result.stderr)
    return result.returncode, result.stderr.splitlines()


def bench(args):
    json_path = os.path.join(args.out, "bench.json")
    command = [args.dualeye, "bench", "--json", json_path, "--backends", args.backends, "--min-time", args.min_time,
               "--populations", ",".join(map(str, args.populations))]
    if args.device:
        command += ["--device", args.device]
    # Exit 1 is a disagreeing row, which the checks below name; the JSON is written either way.
    code, stderr = run(command, os.path.join(args.out, "bench.log"))
    if code not in (0, 1) or not os.path.exists(json_path):
        sys.exit(f"profile: dualeye bench exited {code}: {' '.join(stderr[-1:])}")
    with open(json_path) as f:
        report = json.load(f)
    vulkan_notes = [line for line in stderr if "vulkan" in line]
    return report, vulkan_notes


def wide_search(args, sequence, backend, population):
    """Median frame_ms of `dualeye track` with the wide search on the rendered pool sequence."""
    name = f"wide-{backend}-{population}"
    config = os.path.join(args.out, name + ".yml")
    with open(config, "w") as f:
        f.write(f"ga: {{search: wide, population: {population}, generations_per_frame: auto}}\n")
        if args.device:
            f.write(f"device: {json.dumps(args.device)}\n")
    poses = os.path.join(args.out, name + ".csv")
    command = [args.dualeye, "track", "--calib", f"{sequence}/calib.yml", "--marker", f"{sequence}/marker.yml",
               "--left", f"{sequence}/left/%04d.png", "--right", f"{sequence}/right/%04d.png", "--config", config,
               "--backend", backend, "--out", poses]
    code, stderr = run(command, os.path.join(args.out, name + ".log"))
    if code != 0:
        sys.exit(f"profile: dualeye track ({name}) exited {code}: {' '.join(stderr[-1:])}")
    with open(poses, newline="") as f:
        rows = list(csv.DictReader(f))
    frame_ms = [float(r["frame_ms"]) for r in rows]
    return {"backend": backend, "population": population, "frames": len(rows),
            "detected": sum(r["detected"] == "1" for r in rows),
            "evaluations_per_frame": statistics.median(int(r["evaluations"]) for r in rows),
            "median_frame_ms": round(statistics.median(frame_ms), 2), "frame_ms": frame_ms}


def ratios(rows):
    """Per population: simd over reference, vulkan over simd (evaluations/s of rows that ran as requested)."""
    rate = {(r["backend"], r["population"]): r["evals_per_s"] for r in rows if r["backend"] == r["requested"]}
    out = []
    for population in sorted({r["population"] for r in rows}):
        entry = {"population": population}
        for name, top, bottom in (("simd_over_reference", "simd", "reference"), ("vulkan_over_simd", "vulkan", "simd")):
            if (top, population) in rate and (bottom, population) in rate:
                entry[name] = round(rate[(top, population)] / rate[(bottom, population)], 3)
        out.append(entry)
    return out


def checks(rows, vulkan_present, population_ratios):
    failures = []
    for r in rows:
        if r["requested"] == "vulkan" and not vulkan_present:
            continue
        if r["max_abs_diff"] > r["tolerance"]:
            failures.append(f"{r['backend']} at {r['population']}: max |diff| {r['max_abs_diff']:.3g} from the "
                            f"reference, over its tolerance {r['tolerance']:.3g}")
    for entry in population_ratios:
        ratio = entry.get("simd_over_reference")
        if ratio is not None and ratio < SIMD_FLOOR:
            failures.append(f"simd at {entry['population']}: {ratio:.2f}x the reference, under the floor "
                            f"{SIMD_FLOOR:g}x")
    return failures


def summary(profile):
    lines = [f"machine: `{profile['machine']}`", "", "| backend | population | evals/s | evals per 33 ms | "
             "max \\|diff\\| (tolerance) |", "|---|---|---|---|---|"]
    for r in profile["bench"]:
        backend = r["backend"] if r["backend"] == r["requested"] else f"{r['requested']}->{r['backend']}"
        lines.append(f"| {backend} | {r['population']:,} | {r['evals_per_s']:,.0f} | {r['evals_per_33ms']:,.0f} | "
                     f"{r['max_abs_diff']:.2g} ({r['tolerance']:.2g}) |")
    lines += ["", "| population | simd / reference | vulkan / simd |", "|---|---|---|"]
    for e in profile["ratios"]:
        simd, vulkan = e.get("simd_over_reference", "-"), e.get("vulkan_over_simd", "-")
        lines.append(f"| {e['population']:,} | {simd} | {vulkan} |")
    lines += ["", "| wide search | genes | frames | detected | evaluations per frame | median ms per frame |",
              "|---|---|---|---|---|---|"]
    for w in profile["wide_search"]:
        lines.append(f"| {w['backend']} | {w['population']:,} | {w['frames']} | {w['detected']} | "
                     f"{w['evaluations_per_frame']:,.0f} | {w['median_frame_ms']} |")
    vulkan = profile["vulkan"]
    state = "present" if vulkan["present"] else "absent" if vulkan["requested"] else "not requested"
    lines += ["", f"vulkan: {state}. {' '.join(vulkan['notes'])}"]
    lines += [f"checks: {'; '.join(profile['failures']) or 'all passed'}", ""]
    return "\n".join(lines)


def main():
    args = parse_args()
    os.makedirs(args.out, exist_ok=True)
    report, vulkan_notes = bench(args)
    rows = report["results"]
    requested_vulkan = [r for r in rows if r["requested"] == "vulkan"]
    vulkan_present = bool(requested_vulkan) and all(r["backend"] == "vulkan" for r in requested_vulkan)

    # The rendered frames are the runs' input, megabytes that the kept output does not need.
    with tempfile.TemporaryDirectory() as sequence:
        code, stderr = run([args.dualeye, "render", "--scenario", "pool", "--frames", str(args.wide_frames), "--out",
                            sequence], os.path.join(args.out, "render.log"))
        if code != 0:
            sys.exit(f"profile: dualeye render exited {code}: {' '.join(stderr[-1:])}")
        wide_backends = [b for b in args.backends.split(",") if b == "simd" or (b == "vulkan" and vulkan_present)]
        wide = [wide_search(args, sequence, b, n) for b in wide_backends for n in args.wide_populations]

    population_ratios = ratios(rows)
    profile = {"machine": report["machine"], "min_time_s": float(args.min_time), "simd_floor": SIMD_FLOOR,
               "vulkan": {"requested": bool(requested_vulkan), "present": vulkan_present, "notes": vulkan_notes},
               "bench": rows, "ratios": population_ratios, "wide_search": wide,
               "failures": checks(rows, vulkan_present, population_ratios)}
    with open(os.path.join(args.out, "profile.json"), "w") as f:
        json.dump(profile, f, indent=2)
    text = summary(profile)
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write(text)
    print(text)
    print(f"profile: {os.path.join(args.out, 'profile.json')}")
    for failure in profile["failures"]:
        print(f"profile: FAILED: {failure}", file=sys.stderr)
    return 1 if profile["failures"] else 0


if __name__ == "__main__":
    sys.exit(main())
