#!/usr/bin/env bash
# povview as a user meets it: exit codes, diagnostics in file:line:column form, the --stats
# keys, POV-Ray's option spelling, and the EGL backend drawing what OSMesa draws.
set -uo pipefail
povview="$1"
scenes="$2"
out="$3"
mkdir -p "$out"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect_rc() { # expected-rc description command...
    local want="$1" what="$2"
    shift 2
    "$@" >"$out/stdout" 2>"$out/stderr"
    local rc=$?
    [[ $rc == "$want" ]] || fail "$what: exit $rc, expected $want ($(head -c 300 "$out/stderr"))"
}

printf '#version 3.7;\nsphere { 0, Oops }\n' >"$out/bad.pov"
expect_rc 1 "scene error" "$povview" "$out/bad.pov" -o "$out/bad.png"
grep -q "bad.pov:2:13: error: undeclared identifier 'Oops'" "$out/stderr" ||
    fail "scene error not reported as file:line:column: $(cat "$out/stderr")"

expect_rc 1 "missing scene" "$povview" "$out/none.pov" -o "$out/none.png"
grep -q "cannot read scene file" "$out/stderr" || fail "missing scene not reported"

expect_rc 2 "no arguments" "$povview"
expect_rc 2 "bad option" "$povview" "$scenes/lit.pov" --frobnicate
expect_rc 2 "bad width" "$povview" "$scenes/lit.pov" -W abc

for garbage in '' '#' 'sphere {' '}}}}' '#declare' '<<<<' 'camera { angle 500 }' \
    "$(printf 'sphere { 0, 1 pigment { rgb <1,2,3,4,5,6> } }')"; do
    printf '%s' "$garbage" >"$out/garbage.pov"
    "$povview" "$out/garbage.pov" -o "$out/garbage.png" --frames 0 >/dev/null 2>&1
    rc=$?
    [[ $rc == 0 || $rc == 1 ]] || fail "input '$garbage' gave exit $rc (a crash?)"
done

expect_rc 0 "render with stats" "$povview" "$scenes/lit.pov" -o "$out/osmesa.png" -W 80 -H 60 \
    --frames 2 --stats "$out/stats.json"
for key in parse_ms build_ms first_frame_ms frame_ms triangles lights programs; do
    grep -q "\"$key\"" "$out/stats.json" || fail "stats lack $key"
done

expect_rc 0 "POV-Ray spelling" "$povview" "+I$scenes/lit.pov" "+O$out/povstyle.png" +W80 +H60 \
    -D Declare=Unused=1 --frames 0
differing=$(compare -metric AE "$out/osmesa.png" "$out/povstyle.png" null: 2>&1)
[[ $differing == 0 ]] || fail "POV-Ray spelling rendered differently ($differing pixels)"

expect_rc 0 "EGL backend" "$povview" "$scenes/lit.pov" -o "$out/egl.png" -W 80 -H 60 --backend egl \
    --frames 0
differing=$(compare -metric AE "$out/osmesa.png" "$out/egl.png" null: 2>&1)
[[ $differing == 0 ]] || fail "EGL and OSMesa images differ in $differing pixels"

# --uber compiles every finish term and light type everywhere: more GLSL, the same picture.
expect_rc 0 "uber-shader" "$povview" "$scenes/lit.pov" -o "$out/uber.png" -W 80 -H 60 --uber \
    --frames 0 --stats "$out/uber.json"
differing=$(compare -metric AE "$out/osmesa.png" "$out/uber.png" null: 2>&1)
[[ $differing -le 2 ]] || fail "the uber-shader rendered differently ($differing pixels)"
python3 - "$out/stats.json" "$out/uber.json" <<'PY' || fail "uber-shader GLSL not larger"
import json, sys
v, u = (json.load(open(p)) for p in sys.argv[1:])
assert len(v["glsl_bytes"]) == v["programs"] and u["uber"] and not v["uber"]
# Fewer programs (variants that differ only in their terms become one), each larger.
mean = lambda b: sum(b) / len(b)
assert max(u["glsl_bytes"]) > max(v["glsl_bytes"]) and mean(u["glsl_bytes"]) > mean(v["glsl_bytes"])
PY

# --float-check: the working colour into a float target, its range in the stats.
expect_rc 0 "float target" "$povview" "$scenes/lit.pov" -o "$out/linear.png" -W 80 -H 60 \
    --float-check --frames 0 --stats "$out/float.json"
python3 - "$out/float.json" <<'PY' || fail "float-check stats"
import json, sys
f = json.load(open(sys.argv[1]))["float"]
assert f["values"] == 80 * 60 * 3 and f["non_finite"] == 0 and 0.0 <= f["min"] < f["max"]
PY

if ((failures)); then
    echo "$failures povview check(s) failed"
    exit 1
fi
echo "povview: exit codes, diagnostics, stats, POV-Ray spelling, EGL, uber-shader and float target as expected"
