#!/usr/bin/env bash
# Calibrated ISB angles against the truth for every joint preset on both sides: a synthetic
# subject (romscope synth) with carriers strapped on 20–60° off the anatomy, calibrated from its
# static trial and analysed; prints the worst and RMS error over the three clinical angles.
#   tests/tools/calibrated_accuracy.sh [NOISE_MM (3D RMS, default 0)] [ROMSCOPE]
set -euo pipefail
noise=${1:-0}
romscope=${2:-build/release/app/romscope}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for joint in neck waist shoulder elbow wrist hip knee ankle; do
  for side in right left; do
    d="$work/$joint-$side"
    "$romscope" synth --joint "$joint" --side "$side" --noise-mm "$noise" --misalign-deg 40 \
      --seed 3 --output-dir "$d" >/dev/null
    "$romscope" calibrate "$d/static.trc" --markerset "$d/markerset.json" --output "$d/cal.json" >/dev/null
    "$romscope" analyze "$d/motion.trc" --calibration "$d/cal.json" --joint "$joint" --side "$side" \
      --output "$d/cal.csv" 2>/dev/null
    python3 - "$d" "$joint $side" <<'PY'
import csv, math, sys
d, name = sys.argv[1], sys.argv[2]
truth = list(csv.DictReader(open(d + "/truth.csv")))
out = list(csv.DictReader(open(d + "/cal.csv")))
cols = [c for c in truth[0] if c.endswith("_deg") and not c.startswith("angle")]
worst, sq, n, invalid = 0.0, 0.0, 0, 0
for a, b in zip(out, truth):
    if a["valid"] != "1":
        invalid += 1
        continue
    for c in cols:
        e = abs((float(a[c]) - float(b[c]) + 180) % 360 - 180)
        worst, sq, n = max(worst, e), sq + e * e, n + 1
print(f"{name:15s} max {worst:.4f} deg  rms {math.sqrt(sq / n):.4f} deg  invalid {invalid}")
PY
  done
done
