#!/usr/bin/python3
"""Structured mutations of a small glTF take, through the whole program (tests/fuzz/README.md).

glTF and FBX are read by Assimp in a helper process, outside libFuzzer's reach. This writes a
valid glTF of three nodes (an arm and its hand with a mesh, a ball; translation, rotation and
scale keys in one base64 buffer, the ball's translation a cubic spline keyed on every other frame), changes one to three things in it at random (a value set to
a number or type it should not have, a key deleted, a list item repeated, a node's name given
to another node, bytes of the buffer
replaced, or floats of it: NaN and infinity among them), and runs `stillpoint detect` on it, plain and with
`--references all --format json`. The contract, as the libFuzzer targets': exit 0, or exit 1
with one line on stderr naming the file; exit 1 when only the buffer changed and a key became
NaN or infinite, or a key time or translation beyond 1e12; no report with NaN in it; no run over 30 s.

Usage: tests/fuzz/mutate_gltf.py PROGRAM SEED COUNT [WORK_DIR]   (standard library only)
Inputs that break the contract are kept in WORK_DIR (default /tmp/stillpoint-gltf-mutations)
as FAILED-*.gltf; the exit code is the number of them (at most 100).
"""
import base64
import copy
import json
import os
import random
import struct
import subprocess
import sys

FRAMES = 8
ODD_VALUES = [0, -1, 1, 2, 3, 7, 8, 9, 100, 65535, 2**31 - 1, 2**32, -2**31, 1e308, -1e308,
              1.5, "x", None, [], {}]
ODD_FLOATS = [float("nan"), float("inf"), float("-inf"), 3e38, -3e38, 1e-40, 0.0, -0.0]


def floats(values):
    return struct.pack("<%df" % len(values), *values)


def valid_take():
    """An arm (0) with its hand (1, a mesh of one triangle) and a ball (2), keyed at 30 fps."""
    n = FRAMES
    times = [i / 30 for i in range(n)]
    parts = [
        floats(times),
        floats([v for i in range(n) for v in (0.1 * i, 0.0, 0.0)]),       # translations
        floats([v for i in range(n) for v in (0.0, 0.0, 0.1 * i, 1.0)]),  # rotations
        floats([1.0] * (3 * n)),                                           # scales
        floats([0, 0, 0, 1, 0, 0, 0, 1, 0]),                               # the triangle
        floats([v for i in range(0, n, 2)                                  # cubic translations
                for v in (3.0, 0.0, 0.0, 0.1 * i, 0.2, 0.0, 3.0, 0.0, 0.5)]),
        floats(times[::2]),                                                # on every other frame
    ]
    views, offset = [], 0
    for p in parts:
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(p)})
        offset += len(p)
    data = b"".join(parts)
    return {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 2]}],
        "nodes": [{"name": "Arm", "children": [1], "translation": [0, 1, 0]},
                  {"name": "Hand", "translation": [0, 0.3, 0], "mesh": 0},
                  {"name": "Ball", "scale": [1, 1, 1]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 4}}]}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(data).decode()}],
        "bufferViews": views,
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": n, "type": "SCALAR",
             "min": [0], "max": [times[-1]]},
            {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": n, "type": "VEC4"},
            {"bufferView": 3, "componentType": 5126, "count": n, "type": "VEC3"},
            {"bufferView": 4, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 5, "componentType": 5126, "count": 3 * len(times[::2]),
             "type": "VEC3"},
            {"bufferView": 6, "componentType": 5126, "count": len(times[::2]), "type": "SCALAR",
             "min": [0], "max": [times[::2][-1]]}],
        "animations": [{
            "name": "a",
            "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}},
                         {"sampler": 1, "target": {"node": 1, "path": "rotation"}},
                         {"sampler": 2, "target": {"node": 2, "path": "scale"}},
                         {"sampler": 3, "target": {"node": 2, "path": "translation"}}],
            "samplers": [{"input": 0, "output": 1, "interpolation": "LINEAR"},
                         {"input": 0, "output": 2, "interpolation": "LINEAR"},
                         {"input": 0, "output": 3, "interpolation": "STEP"},
                         {"input": 6, "output": 5, "interpolation": "CUBICSPLINE"}]}],
    }


def paths(node, at=()):
    """Every path into the JSON tree, but the root's."""
    if at:
        yield at
    items = node.items() if isinstance(node, dict) else (
        enumerate(node) if isinstance(node, list) else ())
    for key, child in items:
        yield from paths(child, at + (key,))


def parent_of(root, path):
    for key in path[:-1]:
        root = root[key]
    return root


# The keys' bytes in the valid take's buffer: times and translations (which must be finite
# and within 1e12), then rotations and scales (finite: they are normalised or must be uniform).
BOUNDED_KEY_BYTES = 16 * FRAMES
KEY_BYTES = 44 * FRAMES


def mutate(take, rng):
    """One to three changes: a third of them to the buffer's bytes, the others to the JSON.
    Returns whether only the buffer changed and a key became NaN or infinite, or a time or a
    translation beyond 1e12: the program must then refuse the take."""
    json_changed = False
    for _ in range(rng.randint(1, 3)):
        if rng.random() < 1 / 3:
            buffers = take.get("buffers")
            buffer = buffers[0] if isinstance(buffers, list) and buffers else None
            if not isinstance(buffer, dict) or not isinstance(buffer.get("uri"), str):
                continue
            raw = bytearray(base64.b64decode(buffer["uri"].split(",", 1)[1]))
            for _ in range(rng.randint(1, 4)):
                if rng.random() < 0.5:  # a float the keys should not hold
                    at = 4 * rng.randrange(len(raw) // 4)
                    value = rng.choice(ODD_FLOATS)
                    raw[at:at + 4] = struct.pack("<f", value)
                else:
                    raw[rng.randrange(len(raw))] = rng.randrange(256)
            buffer["uri"] = ("data:application/octet-stream;base64," +
                             base64.b64encode(bytes(raw)).decode())
            continue
        json_changed = True
        nodes = take.get("nodes")
        if isinstance(nodes, list) and len(nodes) > 1 and rng.random() < 0.15:
            # Two nodes of one name (two rigs with the same bone names).
            a, b = rng.sample(range(len(nodes)), 2)
            if isinstance(nodes[a], dict) and isinstance(nodes[b], dict):
                nodes[a]["name"] = nodes[b].get("name", "twin")
                continue
        path = rng.choice(list(paths(take)))
        parent = parent_of(take, path)
        r = rng.random()
        if r < 0.6:
            parent[path[-1]] = rng.choice(ODD_VALUES)
        elif r < 0.8:
            del parent[path[-1]]
        elif isinstance(parent, list):
            parent.append(copy.deepcopy(parent[path[-1]]))
    return not json_changed and has_bad_key(take)


def has_bad_key(take):
    """Whether a key of the (JSON-unchanged) take's buffer is NaN or infinite, or a time or a
    translation beyond 1e12, as its bytes finally are (a later change may overwrite an earlier
    one's float, or a random byte make one)."""
    raw = base64.b64decode(take["buffers"][0]["uri"].split(",", 1)[1])
    for at in range(0, KEY_BYTES, 4):
        (value,) = struct.unpack("<f", raw[at:at + 4])
        limit = 1e12 if at < BOUNDED_KEY_BYTES else float("inf")
        if not abs(value) < limit:
            return True
    return False


def keeps_contract(program, path, must_refuse):
    for args in (["detect", path], ["detect", "--references", "all", "--format", "json", path]):
        try:
            run = subprocess.run([program] + args, capture_output=True, timeout=30)
        except subprocess.TimeoutExpired:
            return "over 30 s"
        err = run.stderr.decode("utf-8", "replace")
        if run.returncode == 1:
            if err.count("\n") != 1 or not err.startswith("stillpoint: error: " + path):
                return "exit 1 without one line naming the file: " + err[:200]
        elif must_refuse:
            return "a take with a key that is no number, read without an error"
        elif run.returncode != 0:
            return "exit %d: %s" % (run.returncode, err[:200])
        elif "nan" in run.stdout.decode("utf-8", "replace").lower():
            return "a report with NaN in it"
    return None


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    program, seed, count = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    work = sys.argv[4] if len(sys.argv) > 4 else "/tmp/stillpoint-gltf-mutations"
    os.makedirs(work, exist_ok=True)
    rng = random.Random(seed)
    failed = 0
    for i in range(count):
        take = valid_take()
        must_refuse = i > 0 and mutate(take, rng)  # the first input is the valid take itself
        path = os.path.join(work, "input-%d.gltf" % i)
        with open(path, "w") as f:
            json.dump(take, f)
        problem = keeps_contract(program, path, must_refuse)
        if problem:
            failed += 1
            kept = os.path.join(work, "FAILED-%d-%d.gltf" % (seed, i))
            os.replace(path, kept)
            print("%s: %s" % (kept, problem))
        else:
            os.remove(path)
    print("%d inputs, %d broke the contract" % (count, failed))
    sys.exit(min(failed, 100))


if __name__ == "__main__":
    main()
