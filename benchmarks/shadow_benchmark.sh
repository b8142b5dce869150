#!/usr/bin/env bash
# Shadows (#6): for each shadow test scene and the 83,232-triangle mesh2 scene, POV-Ray against
# osgPov without shadows and with each shadow method, in one run: PSNR against POV-Ray, the first
# frame (program compilation and, with shadows, rendering every map once), the frame with the
# maps kept (a static scene) and the frame with the maps rendered again (an animated one).
#   usage: benchmarks/shadow_benchmark.sh [BUILD_DIR] [WIDTH] [HEIGHT]
# Times vary from run to run on a shared machine: compare rows of one run, not runs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
width="${2:-320}"
height="${3:-240}"
out="$build/benchmarks/shadows"
mkdir -p "$out"
"$root/benchmarks/make_mesh2.sh" "$out/mesh2_83k.pov" 204

row() { # scene label povcompare-options...
    local scene="$1" label="$2"
    shift 2
    local name
    name="$(basename "$scene" .pov)-${label// /_}"
    "$build/bin/povcompare" "$scene" -W "$width" -H "$height" --frames 5 --out "$out/$name" "$@" \
        >/dev/null
    python3 - "$out/$name/report.json" "$(basename "$scene" .pov)" "$label" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
m = r
print(f"{sys.argv[2]:<12} {sys.argv[3]:<22} {m['psnr_db']:8.2f} {r['osgpov_first_frame_ms']:10.1f}"
      f" {r['osgpov_frame_ms']:10.2f} {r['povray_ms']:10.0f}")
PY
}

printf '%-12s %-22s %8s %10s %10s %10s\n' "scene" "method" "PSNR dB" "first ms" "frame ms" \
    "POV-Ray ms"
for scene in "$root"/tests/image/shadows/{point,spot,parallel,cylinder,two_lights,transparent}.pov \
    "$root"/tests/image/shadows/{area,area_large,huge}.pov \
    "$out/mesh2_83k.pov"; do
    row "$scene" "no shadows" --shadows off
    row "$scene" "maps kept" --shadows on
    row "$scene" "maps every frame" --shadows dynamic
    row "$scene" "maps 512" --shadow-map-size 512
    if [[ "$(basename "$scene")" == area*.pov ]]; then
        row "$scene" "area exact (all maps)" --shadow-area-samples 81
        row "$scene" "area grid 3x3" --shadow-area-samples 9
        row "$scene" "area grid 2x2" --shadow-area-samples 4
        row "$scene" "area filtered" --shadow-area-method filtered --shadow-area-samples 1
        row "$scene" "area grid 3x3 dynamic" --shadow-area-samples 9 --shadows dynamic
    fi
done
