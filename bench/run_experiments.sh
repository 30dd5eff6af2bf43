#!/usr/bin/env bash
# Reproduces docs/experiments.md: the paper's four experiments plus a treadmill walk, their
# HTML reports, screenshots of them (headless Chromium) and the timing table.
# Usage: bench/run_experiments.sh [MOCAP_DIR] [OUT_DIR]   (defaults: ../shared/data/mocap, build/experiments)
set -euo pipefail
cd "$(dirname "$0")/.."
mocap="${1:-../shared/data/mocap}"
out="${2:-build/experiments}"
mkdir -p "$out"
cmake --build build --target stillpoint_experiments >/dev/null
# One CPU, the last one (the first takes more of the VM's interrupts): one thread, and
# figures that do not depend on the other CPU's load.
pin=()
if command -v taskset >/dev/null; then
  pin=(taskset -c "$(($(nproc) - 1))")
fi
"${pin[@]}" build/bench/stillpoint_experiments "$mocap" "$out" | tee "$out/table.md"
if command -v chromium >/dev/null; then
  for page in "$out"/*.html; do
    chromium --headless --no-sandbox --disable-gpu --disable-background-networking \
      --disable-component-update --disable-sync --no-first-run --user-data-dir="$out/profile" \
      --window-size=1060,1900 --screenshot="${page%.html}.png" "file://$(realpath "$page")" \
      >/dev/null 2>&1
  done
fi
