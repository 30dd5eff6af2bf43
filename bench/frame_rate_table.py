#!/usr/bin/env python3
"""The frame-rate table of docs/detection.md: how much a lower frame rate changes the feet's
world coverage.

For each BVH take given, the take is written again keeping every second and every fourth
frame (from frame 0; the frame time multiplied by 2 and 4), `stillpoint detect` runs with
default settings on the three, and for each foot segment (a name holding "ankle", "foot" or
"toe" but not "end", as in tests/test_support.hpp) the fraction of the take's frames covered
by its constraints against the world is compared with the full rate's. Prints one Markdown
row per take: the rate, then at 1/2 and 1/4 of it the mean change over the foot segments and
the largest in brackets. The same computation as tests/merge/real_take_invariance_test.cpp,
through the command line.

Usage: frame_rate_table.py BUILD_DIR TAKE.bvh...  (standard library only; takes without a foot
segment are skipped), e.g. bench/frame_rate_table.py build ../shared/data/mocap/*.bvh
"""
import csv
import io
import os
import subprocess
import sys
import tempfile


def split_bvh(path):
    """The header up to MOTION (inclusive), the frame time and the motion lines."""
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    m = next(i for i, line in enumerate(lines) if line.strip() == "MOTION")
    frames = int(lines[m + 1].split(":")[1])
    frame_time = float(lines[m + 2].split(":")[1])
    motion = [line for line in lines[m + 3:] if line.strip()]
    if len(motion) != frames:
        sys.exit(f"{path}: {frames} frames announced, {len(motion)} found")
    return lines[:m + 1], frame_time, motion


def write_every_kth(path, k, out_path):
    header, frame_time, motion = split_bvh(path)
    kept = motion[::k]
    with open(out_path, "w", newline="\n") as f:
        f.write("\n".join(header) + "\n")
        f.write(f"Frames: {len(kept)}\nFrame Time: {frame_time * k!r}\n")
        f.write("\n".join(kept) + "\n")
    return len(kept), 1.0 / (frame_time * k)


def is_foot(name):
    n = name.lower()
    return any(w in n for w in ("ankle", "foot", "toe")) and "end" not in n


def foot_coverage(stillpoint, path, frames):
    """Per foot segment, the fraction of the frames its world constraints cover."""
    report = subprocess.run([stillpoint, "detect", "--format", "csv", path], check=True,
                            capture_output=True, text=True).stdout
    info = subprocess.run([stillpoint, "info", path], check=True, capture_output=True,
                          text=True).stdout
    objects = [line.strip() for line in info.split("objects:")[1].splitlines()[1:]
               if line.strip()]
    covered = {name: set() for name in objects if is_foot(name)}
    for row in csv.DictReader(io.StringIO(report)):
        if row["reference"] == "world" and row["object"] in covered:
            covered[row["object"]].update(range(int(row["start"]), int(row["end"]) + 1))
    return {name: len(s) / frames for name, s in covered.items()}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    stillpoint = os.path.join(sys.argv[1], "cli", "stillpoint")
    print("| take | rate | at 1/2 of it | at 1/4 of it |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for path in sys.argv[2:]:
            _, frame_time, motion = split_bvh(path)
            full = foot_coverage(stillpoint, path, len(motion))
            if not full:
                print(f"{path}: no foot segment, skipped", file=sys.stderr)
                continue
            cells = []
            for k in (2, 4):
                lower = os.path.join(tmp, f"every_{k}_{os.path.basename(path)}")
                frames, _ = write_every_kth(path, k, lower)
                part = foot_coverage(stillpoint, lower, frames)
                changes = [abs(part[name] - full[name]) for name in full]
                cells.append(f"{sum(changes) / len(changes):.3f} ({max(changes):.3f})")
            print(f"| {os.path.basename(path)} | {1.0 / frame_time:.0f} | {cells[0]} | "
                  f"{cells[1]} |")


if __name__ == "__main__":
    main()
