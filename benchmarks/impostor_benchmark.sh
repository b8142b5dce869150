#!/usr/bin/env bash
# Geometry (#4): spheres ray-cast (a box each, the default) against spheres tessellated
# (--sphere-impostors off), through the whole plugin: each scene against POV-Ray at 640x480
# (or W H given), its PSNR, coverage error, frame time and triangles both ways. One povcompare
# run per scene and way; compare the two ways within one run of this script.
#   usage: benchmarks/impostor_benchmark.sh [BUILD_DIR] [WIDTH] [HEIGHT]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
width="${2:-640}"
height="${3:-480}"
out="$build/benchmarks/impostors"
mkdir -p "$out/scenes"

# Many small lit spheres casting shadows, and one sphere filling the view from close by.
cat >"$out/scenes/grid.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -14> look_at <0, 0, 1> angle 50 }
light_source { <-6, 12, -8> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
#for (i, -10, 10)
  #for (j, -10, 10)
    sphere { <i * 0.6, 0.25, j * 0.6>, 0.25
             pigment { rgb <0.5 + i / 25, 0.5, 0.5 - j / 25> } finish { phong 0.6 } }
  #end
#end
POV
cat >"$out/scenes/close.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -1.05> look_at 0 angle 90 }
light_source { <-4, 7, -3> color rgb 1 }
sphere { 0, 1 pigment { checker rgb 1, rgb <0.3, 0.5, 0.9> scale 0.2 } finish { phong 0.5 } }
sphere { <0.3, 0.2, -1.1>, 0.3 pigment { rgb <1, 0.3, 0.2> } }
POV

printf '%-18s %-8s %9s %11s %13s %10s\n' "scene" "spheres" "PSNR" "mask error" "osgPov frame" "triangles"
for scene in "$out/scenes/grid.pov" "$out/scenes/close.pov" \
    "$root/tests/image/scenes/impostor_lit.pov" "$root/tests/image/scenes/lit.pov" \
    "$root/tests/image/shapes/sphere.pov"; do
    name="$(basename "$scene" .pov)"
    for way in on off; do
        "$build/bin/povcompare" "$scene" -W "$width" -H "$height" -L "$root/tests/image/shapes" \
            --sphere-impostors "$way" --out "$out/$name-$way" >/dev/null
        python3 - "$out/$name-$way/report.json" "$name" "$way" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
tris = r.get("osgpov_stats", {}).get("triangles", "?")
way = "ray-cast" if sys.argv[3] == "on" else "meshes"
print(f"{sys.argv[2]:<18} {way:<8} {r['psnr_db']:6.2f} dB {100 * r['coverage_difference']:10.4f}%"
      f" {r['osgpov_frame_ms']:10.2f} ms {tris:>10}")
PY
    done
done
