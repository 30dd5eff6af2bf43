#!/usr/bin/python3
"""A Python/numpy foot-contact detector, the baseline of docs/benchmarks.md.

What the common heuristics do: read a BVH, run forward kinematics for the foot joints only
(and their ancestors), and label a foot joint in contact when its speed is below a threshold
(0.1 m/s here). Reads doubles, vectorised with numpy over frames. Prints the contact frame
counts, and with --labels writes the per-frame contacts as `stillpoint compare` reads them
(frame,NAME,... with 0/1; frame f is in contact when the step from f to f + 1 is, the last
frame as the step before it). Usage: numpy_baseline.py FILE.bvh METRES_PER_UNIT [--labels CSV]
"""
import sys
import numpy as np


def read_bvh(path):
    joints, stack, channels, offsets = [], [], [], []
    with open(path) as f:
        tokens = f.read().split()
    i = 0
    pending = None
    while tokens[i] != "MOTION":
        t = tokens[i]
        if t in ("ROOT", "JOINT"):
            joints.append((tokens[i + 1], stack[-1] if stack and stack[-1] >= 0 else -1))
            channels.append([])
            offsets.append(np.zeros(3))
            pending = len(joints) - 1
            i += 2
        elif t == "End":
            pending = -1
            i += 2
        elif t == "{":
            stack.append(pending)
            i += 1
        elif t == "}":
            stack.pop()
            i += 1
        elif t == "OFFSET":
            if stack[-1] >= 0:
                offsets[stack[-1]] = np.array([float(x) for x in tokens[i + 1:i + 4]])
            i += 4
        elif t == "CHANNELS":
            n = int(tokens[i + 1])
            channels[-1] = tokens[i + 2:i + 2 + n]
            i += 2 + n
        else:
            i += 1
    frames = int(tokens[i + 2])
    frame_time = float(tokens[i + 5])
    data = np.array(tokens[i + 6:], dtype=np.float64).reshape(frames, -1)
    return joints, channels, offsets, data, frame_time


def axis_rotations(axis, deg):
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    r = np.zeros((len(a), 3, 3))
    i, j = [(1, 2), (0, 2), (0, 1)][axis]
    k = 3 - i - j
    r[:, k, k] = 1
    r[:, i, i] = c
    r[:, j, j] = c
    sign = -1 if axis != 1 else 1
    r[:, i, j] = sign * s
    r[:, j, i] = -sign * s
    return r


def main():
    path, mpu = sys.argv[1], float(sys.argv[2])
    labels = sys.argv[4] if len(sys.argv) > 4 and sys.argv[3] == "--labels" else None
    joints, channels, offsets, data, frame_time = read_bvh(path)
    n = data.shape[0]
    cols = np.cumsum([0] + [len(c) for c in channels])
    feet = [k for k, (name, _) in enumerate(joints)
            if any(w in name.lower() for w in ("foot", "ankle", "toe"))]
    needed = set()
    for k in feet:
        while k >= 0:
            needed.add(k)
            k = joints[k][1]
    rot, pos = {}, {}
    for k in sorted(needed):
        r = np.tile(np.eye(3), (n, 1, 1))
        t = np.tile(offsets[k], (n, 1))
        for c, name in enumerate(channels[k]):
            v = data[:, cols[k] + c]
            axis = "XYZ".index(name[0])
            if name.endswith("position"):
                t[:, axis] = v
            else:
                r = r @ axis_rotations(axis, v)
        p = joints[k][1]
        if p < 0:
            rot[k], pos[k] = r, t
        else:
            rot[k] = rot[p] @ r
            pos[k] = pos[p] + np.einsum("nij,nj->ni", rot[p], t)
    contact = {}
    for k in feet:
        speed = np.linalg.norm(np.diff(pos[k], axis=0), axis=1) * mpu / frame_time
        contact[k] = speed < 0.1
        print(joints[k][0], int(contact[k].sum()), "of", n - 1, "steps in contact")
    if labels:
        with open(labels, "w") as out:
            out.write(",".join(["frame"] + [joints[k][0] for k in feet]) + "\n")
            for f in range(n):
                step = min(f, n - 2)
                out.write(",".join([str(f)] + [str(int(contact[k][step])) for k in feet]) + "\n")


if __name__ == "__main__":
    main()
