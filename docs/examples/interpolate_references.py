#!/usr/bin/env python3
"""A minimal external estimator for navbench (standard library only).

navbench runs it as `python3 interpolate_references.py {in} {out}`: {in} is a recording
directory (board.log, recording.json, reference_points.csv), {out} the directory to write
estimate.csv (or estimate.tum) into. This one ignores the sensors and interpolates linearly
between the reference points: the baseline any inertial method should beat.
"""
import csv
import json
import os
import sys


def main(recording_dir: str, out_dir: str) -> int:
    with open(os.path.join(recording_dir, "recording.json")) as f:
        duration_s = json.load(f)["duration_s"]
    with open(os.path.join(recording_dir, "reference_points.csv")) as f:
        points = sorted((float(r["t_s"]), float(r["p_e_m"]), float(r["p_n_m"]), float(r["p_u_m"]))
                        for r in csv.DictReader(f))
    if not points:
        print("no reference points", file=sys.stderr)
        return 1
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "estimate.csv"), "w") as f:
        f.write("t_s,p_e_m,p_n_m,p_u_m\n")
        steps = int(duration_s * 10)
        for k in range(steps + 1):
            t = k / 10.0
            before = max((p for p in points if p[0] <= t), default=points[0])
            after = min((p for p in points if p[0] >= t), default=points[-1])
            u = 0.0 if after[0] == before[0] else (t - before[0]) / (after[0] - before[0])
            pos = [b + u * (a - b) for b, a in zip(before[1:], after[1:])]
            f.write(f"{t:.1f},{pos[0]:.6f},{pos[1]:.6f},{pos[2]:.6f}\n")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print("usage: interpolate_references.py RECORDING_DIR OUT_DIR", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
