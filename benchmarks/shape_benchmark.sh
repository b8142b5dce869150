#!/usr/bin/env bash
# Geometry (#4): each shape mask scene of tests/image/shapes at 640x480 (or W H given), POV-Ray
# against osgPov: the share of pixels whose coverage differs, and the frame times. One
# povcompare run per scene; ratios are within one run, times vary from run to run.
#   usage: benchmarks/shape_benchmark.sh [BUILD_DIR] [WIDTH] [HEIGHT]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
width="${2:-640}"
height="${3:-480}"
out="$build/benchmarks/shapes"
mkdir -p "$out"
printf '%-22s %12s %12s %14s %12s\n' "scene" "mask error" "POV-Ray ms" "osgPov frame" "triangles"
for scene in "$root"/tests/image/shapes/*.pov; do
    name="$(basename "$scene" .pov)"
    "$build/bin/povcompare" "$scene" -W "$width" -H "$height" --out "$out/$name" >/dev/null
    python3 - "$out/$name/report.json" "$name" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
tris = r.get("osgpov_stats", {}).get("triangles", "?")
print(f"{sys.argv[2]:<22} {100 * r['coverage_difference']:11.4f}% {r['povray_ms']:12.0f}"
      f" {r['osgpov_frame_ms']:11.2f} ms {tris:>12}")
PY
done
