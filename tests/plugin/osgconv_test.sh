#!/usr/bin/env bash
# `osgconv scene.pov x.osgt` goes through our plugin's readObject and writes a graph that holds
# the scene's program and lights.
set -euo pipefail
scene="$1"
out="$2"
mkdir -p "$out"
rm -f "$out/scene.osgt"
osgconv "$scene" "$out/scene.osgt"
test -s "$out/scene.osgt"
grep -q 'osgPovMaterial surface' "$out/scene.osgt"
grep -q 'povLightPosition' "$out/scene.osgt"
grep -q 'POV_LIGHT_COUNT' "$out/scene.osgt"
echo "osgconv wrote $(wc -c < "$out/scene.osgt") bytes with the osgPov program and lights"
