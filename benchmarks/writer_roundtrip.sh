#!/usr/bin/env bash
# The writer (#7) over POV-Ray's sample corpus: each scene read by osgconv through our plugin
# and written back to SDL; POV-Ray renders the original and the export (320x240, one ray per
# pixel); prints, per scene, PSNR of the export's render against the original's, and a summary.
# Scenes the reader diagnoses or POV-Ray cannot render are counted apart. Each scene runs in a
# copy of its folder (scenes write files).
#   usage: benchmarks/writer_roundtrip.sh [BUILD_DIR] [OUT_DIR] [SCENE_DIR]
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
out="${2:-$build/benchmarks/writer}"
mkdir -p "$out" && out="$(cd "$out" && pwd)"
scenes="$(cd "${3:-/usr/share/povray-3.7/scenes}/" && pwd)"
export OSG_LIBRARY_PATH="$build/lib" OSG_NOTIFY_LEVEL=WARN
mkdir -p "$out"
results="$out/results.tsv"
: >"$results"
render() { # scene image library
    timeout 180 povray +I"$1" +O"$2" +W320 +H240 -D -A +FN8 -P +L"$3" >"$2.log" 2>&1
}
while IFS= read -r scene; do
    rel="${scene#"$scenes"/}"
    id="$(echo "${rel%.pov}" | tr '/' '_')"
    dir="$out/$id"
    rm -rf "$dir" && mkdir -p "$dir/src"
    cp -r "$(dirname "$scene")"/. "$dir/src"
    if ! (cd "$dir/src" && render "$dir/src/$(basename "$scene")" "$dir/original.png" "$dir/src"); then
        printf '%s\tpovray fails on the original\n' "$rel" >>"$results"
    elif ! (cd "$dir/src" && timeout 180 osgconv "$(basename "$scene")" "$dir/export.pov" \
        >"$dir/osgconv.log" 2>&1); then
        printf '%s\tnot read (a diagnostic)\n' "$rel" >>"$results"
    elif ! (cd "$dir" && render "$dir/export.pov" "$dir/export.png" "$dir/src"); then
        printf '%s\tPOV-Ray fails on the export\n' "$rel" >>"$results"
    else
        printf '%s\t%s\n' "$rel" "$(python3 "$root/benchmarks/png_psnr.py" "$dir/original.png" \
            "$dir/export.png")" >>"$results"
    fi
    rm -rf "$dir/src" "$dir/export.pov"
    tail -n 1 "$results"
done < <(find "$scenes/" -name '*.pov' | sort)
python3 - "$results" <<'PY'
import statistics, sys
rows = [line.rstrip("\n").split("\t") for line in open(sys.argv[1])]
psnr = [float(r[1]) for r in rows if r[1].replace(".", "", 1).isdigit()]
print(f"{len(rows)} scenes: {len(psnr)} written and rendered, median PSNR {statistics.median(psnr):.2f} dB"
      if psnr else f"{len(rows)} scenes: none rendered")
for reason in sorted({r[1] for r in rows if not r[1].replace('.', '', 1).isdigit()}):
    print(f"  {sum(1 for r in rows if r[1] == reason)} {reason}")
PY
