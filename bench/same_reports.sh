#!/usr/bin/env bash
# The JSON reports of a fixed set of inputs, one checksum per input: run it with two builds
# (or before and after a change meant to keep detection as it is, such as a speed-up) and
# diff the two listings. The inputs: the bundled take, the benchmark takes of
# bench/whole_process.py (made as it makes them), `--references all`, one thread,
# `--both-directions`, every take of MOCAP_DIR (the ManipNet files as one take, the Bandai
# run also with --min-duration 0.1, the Vicon take also split at gaps, one way and both
# ways), and Blender's exports in tests/data/blender. Inputs not present are listed as absent.
# Usage: bench/same_reports.sh [PROGRAM] [MOCAP_DIR] [OUT_DIR]
#   (defaults: build/cli/stillpoint, ../shared/data/mocap, build/same-reports)
# Prints "CHECKSUM  ARGUMENTS" per input; the reports themselves are kept in OUT_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
program="$(realpath "${1:-build/cli/stillpoint}")"
mocap="${2:-../shared/data/mocap}"
out="${3:-build/same-reports}"
mkdir -p "$out"
takes="$(dirname "$(dirname "$program")")/bench-takes"
mkdir -p "$takes"
python3 -c "
import sys
sys.path.insert(0, 'bench')
import whole_process as w
w.make_take('$takes/walk500.bvh', range(250, 750))
w.make_take('$takes/cmu2752.bvh', [i % 994 for i in range(2752)])
"
n=0
report() {
  n=$((n + 1))
  for f in "$@"; do
    if [[ "$f" == *.* && "$f" != [0-9]* && ! -e "$f" ]]; then
      echo "absent            $*"
      return
    fi
  done
  if "$program" detect --format json "$@" >"$out/$n.json" 2>"$out/$n.err"; then
    echo "$(sha256sum <"$out/$n.json" | cut -c1-16)  $*"
  else
    echo "exit $?            $*"
  fi
}
bundled=tests/data/cmu_131_01_start_walk_stop.bvh
report "$bundled"
report "$takes/cmu2752.bvh"
report "$takes/walk500.bvh"
report --references all "$bundled"
report --references all --threads 1 "$takes/walk500.bvh"
report --threads 1 "$takes/cmu2752.bvh"
report --both-directions "$bundled"
shopt -s nullglob
for f in "$mocap"/*.bvh "$mocap"/*.c3d "$mocap"/*.glb; do
  [[ "$f" == *manipnet_* ]] || report "$f"
done
report "$mocap/manipnet_mug1_object.bvh" "$mocap/manipnet_mug1_leftHand.bvh" \
  "$mocap/manipnet_mug1_rightHand.bvh"
report --min-duration 0.1 "$mocap/bandai2_run_normal_001.bvh"
report --split-at-gaps "$mocap/ezc3d_vicon_box_and_right_arm.c3d"
report --split-at-gaps --both-directions "$mocap/ezc3d_vicon_box_and_right_arm.c3d"
for f in tests/data/blender/*.glb tests/data/blender/*.fbx; do
  report "$f"
done
