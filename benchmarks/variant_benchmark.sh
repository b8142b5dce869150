#!/usr/bin/env bash
# Shader variants (#5): for a set of scenes, the GLSL programs each scene links (one per
# combination of the terms its materials use), the GLSL bytes each variant compiles (after the
# preprocessor: osgPovMaterial::variantGlslBytes), and the frame time against the uber-shader
# (`povview --uber`: every finish term and light type compiled into every program), measured
# in one run, the two renders alternating. The last column is the mean absolute difference of
# the two images in 8-bit levels: the uber-shader must draw the same picture.
#   usage: benchmarks/variant_benchmark.sh [BUILD_DIR] [WIDTH] [HEIGHT] [SCENE.pov...]
# Times vary from run to run on a shared machine: compare the columns of one row.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
width="${2:-320}"
height="${3:-240}"
shift $(( $# < 3 ? $# : 3 ))
scenes=("$@")
if [[ ${#scenes[@]} -eq 0 ]]; then
    scenes=("$root"/tests/image/scenes/lit.pov "$root"/tests/image/scenes/ambient.pov
            "$root"/tests/image/patterns/noise.pov "$root"/tests/image/patterns/checker.pov
            "$root"/tests/image/normals/bumps.pov "$root"/tests/image/fog/constant.pov
            "$root"/tests/image/shadows/two_lights.pov "$root"/tests/image/shadows/spot.pov
            "$root"/tests/image/stability/finish.pov)
fi
out="$build/benchmarks/variants"
mkdir -p "$out"
export OSG_LIBRARY_PATH="$build/lib"

printf '%-12s %8s %22s %10s %10s %22s %7s %6s\n' scene programs "GLSL bytes min-max" frame_ms \
    uber_ms "uber GLSL bytes" uber/var diff
for scene in "${scenes[@]}"; do
    name="$(basename "$scene" .pov)"
    for pass in 1 2; do
        for mode in variants uber; do
            flag=()
            [[ $mode == uber ]] && flag=(--uber)
            "$build/bin/povview" "$scene" -W "$width" -H "$height" --frames 10 "${flag[@]}" \
                -o "$out/$name-$mode.png" --stats "$out/$name-$mode-$pass.json" 2>/dev/null
        done
    done
    python3 - "$out" "$name" <<'PY'
import json, subprocess, sys
out, name = sys.argv[1], sys.argv[2]
def load(mode, p):
    return json.load(open(f"{out}/{name}-{mode}-{p}.json"))
v = [load("variants", p) for p in (1, 2)]
u = [load("uber", p) for p in (1, 2)]
frame = min(s["frame_ms"] for s in v)
uber = min(s["frame_ms"] for s in u)
def rgb(path):
    return subprocess.run(["convert", path, "-depth", "8", "rgb:-"], capture_output=True).stdout
a, b = rgb(f"{out}/{name}-variants.png"), rgb(f"{out}/{name}-uber.png")
diff = sum(abs(x - y) for x, y in zip(a, b)) / max(len(a), 1)
vb, ub = v[0]["glsl_bytes"], u[0]["glsl_bytes"]
print(f"{name:<12} {v[0]['programs']:8d} {min(vb):>10d}-{max(vb):<11d} {frame:10.2f} {uber:10.2f}"
      f" {min(ub):>10d}-{max(ub):<11d} {uber / frame:6.2f}x {diff:6.3f}")
PY
done
