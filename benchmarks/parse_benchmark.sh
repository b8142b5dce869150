#!/usr/bin/env bash
# osgPov's parse time against POV-Ray's own "Parse Time" on the same scenes (issue #3's goal:
# at least 3× faster on each): the sample scenes with POV-Ray's longest Parse Time, a mesh2 of
# 83,232 triangles and a #while loop of 10^6 iterations. Both parse each scene twice, the
# better of the two counts; ratios come from one run on one machine.
#   usage: benchmarks/parse_benchmark.sh [POVVIEW]      (default build/bin/povview)
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
povview="$(realpath "${1:-$root/build/bin/povview}")"
work="$root/build/benchmarks"
mkdir -p "$work"
"$root/benchmarks/make_mesh2.sh" "$work/mesh2_83k.pov" 204
cp "$root/benchmarks/while_loop.pov" "$work/while_loop.pov"

# The five sample scenes with POV-Ray 3.7.0.10's longest Parse Time on this project's machine
# (measured over all 396 with +W8 +H8; see the closing note of issue #3).
samples=(language/tracevines.pov advanced/blocks/stackertransp.pov
    advanced/blocks/stackernight.pov advanced/isocacti.pov advanced/blocks/stackerday.pov)
scenes_dir=/usr/share/povray-3.7/scenes

povray_parse_s() { # scene-dir scene → POV-Ray's Parse Time in seconds, best of two
    local best=""
    for _ in 1 2; do
        t=$(cd "$1" && povray +I"$2" -D +W8 +H8 -F -O/dev/null 2>&1 |
            sed -nE 's/.*Parse Time:.*\(([0-9.]+) seconds\).*/\1/p' | head -1)
        [[ -n "$t" ]] && { [[ -z "$best" ]] || (($(awk "BEGIN{print ($t < $best)}"))); } && best=$t
    done
    echo "${best:-n/a}"
}

osgpov_parse_ms() { # scene-dir scene → parse_ms, best of two, or the first error
    local best="" out
    for _ in 1 2; do
        out=$(cd "$1" && "$povview" "$2" --parse-only --stats /dev/stdout -W 8 -H 8 2>&1)
        t=$(echo "$out" | sed -nE 's/.*"parse_ms": ([0-9.]+).*/\1/p' | head -1)
        if [[ -z "$t" ]]; then
            echo "stops: $(echo "$out" | grep -m1 'error:' | sed -E 's/^.*error: //')"
            return
        fi
        [[ -z "$best" ]] || (($(awk "BEGIN{print ($t < $best)}"))) && best=$t
    done
    echo "$best"
}

printf '%-40s %14s %14s %10s\n' "scene" "POV-Ray parse" "osgPov parse" "speed-up"
run() { # label dir scene
    local pov osg
    pov=$(povray_parse_s "$2" "$3")
    osg=$(osgpov_parse_ms "$2" "$3")
    if [[ "$pov" == n/a || "$osg" == stops:* ]]; then
        printf '%-40s %12s s %14s   %s\n' "$1" "$pov" "-" "${osg}"
    else
        printf '%-40s %12.3f s %11.1f ms %9.2fx\n' "$1" "$pov" "$osg" \
            "$(awk "BEGIN{print $pov * 1000 / $osg}")"
    fi
}
for s in "${samples[@]}"; do
    if [[ -f "$scenes_dir/$s" ]]; then
        copy="$work/samples/$(dirname "$s")"
        mkdir -p "$copy"
        cp -rL "$scenes_dir/$(dirname "$s")/." "$copy/"
        run "$s" "$copy" "$(basename "$s")"
    fi
done
run "mesh2, 83,232 triangles" "$work" mesh2_83k.pov
run "#while loop, 10^6 iterations" "$work" while_loop.pov
