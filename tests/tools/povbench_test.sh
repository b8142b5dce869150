#!/usr/bin/env bash
# povbench as a user meets it: a manifest with one scene of each status (rendered, rendered
# with warnings, diagnosed, POV-Ray failing, timed out), a knob curve, the three report files,
# the gallery's images, the plots, usage errors, and a small --table3.
#   usage: povbench_test.sh POVBENCH SCENES_DIR OUT_DIR
set -uo pipefail
povbench="$1"
scenes="$2"
out="$3"
rm -rf "$out"
mkdir -p "$out/scenes"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
json() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print($2)" "$1"; }

cp "$scenes/lit.pov" "$out/scenes/lit.pov"
printf '#version 3.7;\ncamera { location <0,1,-4> look_at 0 }\nlight_source { <2,4,-3> color rgb 1 }\ncylinder { -y, y, 1 pigment { rgbt 1 } interior { media { emission 0.5 } } hollow }\n' \
    >"$out/scenes/media.pov"
printf '#version 3.7;\ncamera { location <0,1,-4> look_at 0 }\nlight_source { <2,4,-3> color rgb 1 }\n#declare B = parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> }\n#declare P = trace(B, <0,0,-5>, z);\nsphere { P, 0.3 pigment { rgb 1 } }\n' \
    >"$out/scenes/trace_parametric.pov"
printf '#version 3.7;\n#error "stop here"\n' >"$out/scenes/povray_error.pov"
printf '#version 3.7;\n#while (1)\n#end\n' >"$out/scenes/endless.pov"
# Small spheres seen whole, tessellated: a coarse tessellation tolerance must cost error and
# triangles.
printf '#version 3.7;\ncamera { location <0,0,-6> look_at 0 }\nlight_source { <2,4,-3> color rgb 1 }\n#for (i, -2, 2)\nsphere { <i*1.1, 0, 0>, 0.5 pigment { rgb 1 } }\n#end\n' \
    >"$out/scenes/spheres.pov"
cat >"$out/test.manifest" <<'MANIFEST'
# every status once, and a knob
scenes/lit.pov
scenes/media.pov
scenes/trace_parametric.pov
scenes/povray_error.pov
scenes/endless.pov
scenes/spheres.pov --sphere-impostors off --knob tessellation-tolerance=0.01,3
MANIFEST

"$povbench" "$out/test.manifest" --out "$out/report" -W 80 -H 60 --frames 2 --timeout 4 \
    >"$out/stdout" 2>"$out/stderr"
rc=$?
[[ $rc == 0 ]] || fail "povbench exit $rc: $(tail -c 500 "$out/stderr")"
grep -q '^\[7/7\] scenes_spheres.tessellation-tolerance-3 .*ETA' "$out/stderr" ||
    fail "no progress line with ETA: $(head -c 600 "$out/stderr")"
report="$out/report/report.json"
statuses=$(json "$report" "' '.join(x['status'].replace(' ', '_') for x in r['runs'])")
want="rendered rendered_with_warnings diagnosed povray_failed timed_out rendered rendered"
[[ $statuses == "$want" ]] || fail "statuses '$statuses', expected '$want'"
[[ $(json "$report" "r['runs'][1]['not_rendered']") == "{'interior media in a cylinder here (drawn in spheres, boxes, and CSG of up to 4 of them)': 1}" ]] ||
    fail "media not listed as not rendered"
json "$report" "r['runs'][2]['message']" |
    grep -q "^$out/scenes/trace_parametric.pov:5:20: error: trace: 'parametric'" ||
    fail "diagnosed run lacks its file:line:column message: $(json "$report" "r['runs'][2]")"
json "$report" "r['runs'][3]['message']" |
    grep -q "^File '$out/scenes/povray_error.pov' line 2: Parse Error: .*stop here" ||
    fail "POV-Ray's own message missing: $(json "$report" "r['runs'][3]")"
[[ $(json "$report" "r['runs'][0]['psnr_db'] > 40 and 0 <= r['runs'][0]['flip_mean'] < 0.05") == True ]] ||
    fail "lit.pov figures off: $(json "$report" "r['runs'][0]")"
[[ $(json "$report" "r['runs'][0]['povray_ms'] > 0 and r['runs'][0]['osgpov_frame_ms'] > 0 and r['runs'][0]['speedup_frame'] > 1") == True ]] ||
    fail "lit.pov times missing"
fine_coarse=$(json "$report" "(r['runs'][5]['psnr_db'] > r['runs'][6]['psnr_db'] + 1, r['runs'][5]['triangles'] > 2 * r['runs'][6]['triangles'], r['runs'][6]['knob_value'])")
[[ $fine_coarse == "(True, True, '3')" ]] ||
    fail "the tessellation knob did not trade error for triangles: $fine_coarse"
[[ $(json "$report" "r['summary']['by_status']['rendered']") == 3 ]] || fail "summary counts"
for f in report.md index.html error_vs_time.png flip_vs_time.png knob-tessellation-tolerance.png; do
    [[ -s "$out/report/$f" ]] || fail "no $f"
done
grep -q '^| scenes/trace_parametric.pov | diagnosed |' "$out/report/report.md" || fail "report.md lacks the diagnosed run"
grep -q '^## Largest errors, and why' "$out/report/report.md" || fail "report.md lacks the largest errors"
# Every image the gallery shows exists.
missing=0
for img in $(grep -o 'src="scenes/[^"]*"' "$out/report/index.html" | sed 's/src="//; s/"$//'); do
    [[ -s "$out/report/$img" ]] || missing=$((missing + 1))
done
[[ $(grep -o 'src="scenes/' "$out/report/index.html" | wc -l) == 16 && $missing == 0 ]] ||
    fail "gallery images missing ($missing)"
[[ ! -e "$out/report/work" ]] || fail "the scene copies were left behind"

"$povbench" >/dev/null 2>&1
[[ $? == 2 ]] || fail "no arguments: expected exit 2"
printf 'scenes/lit.pov --frobnicate 1\n' >"$out/bad.manifest"
"$povbench" "$out/bad.manifest" --out "$out/bad" >/dev/null 2>"$out/bad.stderr"
[[ $? == 2 ]] && grep -q "bad.manifest:1: unknown option '--frobnicate'" "$out/bad.stderr" ||
    fail "manifest error not reported with its line: $(cat "$out/bad.stderr")"

"$povbench" --table3 --out "$out/table3" -W 80 -H 60 --triangles 2000 --frames 2 \
    >"$out/table3.stdout" 2>"$out/table3.stderr"
rc=$?
[[ $rc == 0 ]] || fail "--table3 exit $rc: $(tail -c 500 "$out/table3.stderr")"
t3="$out/table3/table3.json"
[[ $(json "$t3" "len(r['levels']) == 3 and r['raw_frame_ms'] > 0 and 1900 < r['triangles'] < 2100") == True ]] ||
    fail "table3.json incomplete"
# Level 2's reflective floor is drawn (a planar mirror): nothing left out, close to POV-Ray.
[[ $(json "$t3" "not r['levels'][2]['not_rendered'] and r['levels'][2]['psnr_db'] > 35 and r['levels'][0]['psnr_db'] > 40") == True ]] ||
    fail "table3 levels: $(json "$t3" "[(l['psnr_db'], l['not_rendered']) for l in r['levels']]")"
grep -q "level 0 / raw" "$out/table3.stdout" || fail "--table3 printed no ratio to the raw raster"

# What a scene #writes stays with its run, never in the folder povbench was started from.
mkdir -p "$out/writes/cwd"
printf '#version 3.7;\n#fopen F "written.txt" write\n#write (F, "1")\n#fclose F\ncamera { location <0,0,-3> look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n' \
    >"$out/writes/writes.pov"
echo "writes.pov" >"$out/writes/writes.manifest"
(cd "$out/writes/cwd" && "$povbench" ../writes.manifest --out ../report -W 40 -H 30 --frames 1 \
    >/dev/null 2>&1) || fail "povbench exit $? on a scene that writes a file"
[[ -z $(ls -A "$out/writes/cwd") ]] || fail "a scene's #write landed in the caller's folder: $(ls "$out/writes/cwd")"

if ((failures)); then
    echo "$failures povbench check(s) failed"
    exit 1
fi
echo "povbench: statuses, knob curve, reports, gallery, plots, usage errors, --table3 and written files as expected"
