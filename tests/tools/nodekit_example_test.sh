#!/usr/bin/env bash
# nodekit_example builds its scene in C++ alone and renders it headless: it exits 0 and writes
# a PNG of the asked size, and its usage errors exit 2.
set -uo pipefail
example="$1"
out="$2"
mkdir -p "$out"
rm -f "$out/nodekit.png"
"$example" "$out/nodekit.png" 96 64 || { echo "FAIL: exit $?"; exit 1; }
# A PNG's width and height are the big-endian words at bytes 16 and 20.
size=$(od -An -tu1 -j16 -N8 "$out/nodekit.png" | awk '{print $3*256+$4 "x" $7*256+$8}')
[[ $size == 96x64 ]] || { echo "FAIL: the image is $size, not 96x64"; exit 1; }
"$example" >/dev/null 2>&1
[[ $? == 2 ]] || { echo "FAIL: no arguments should exit 2"; exit 1; }
echo "nodekit_example: ok"
