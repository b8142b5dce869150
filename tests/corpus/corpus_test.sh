#!/usr/bin/env bash
# Every sample scene of povray-examples through `povview --parse-only`, each from a fresh copy of
# its folder (some scenes write files): a scene either parses completely or stops with a
# diagnostic; none may crash or hang. Prints the counts, the commonest first errors, and writes
# OUTDIR/corpus.tsv (scene, outcome, milliseconds, first error).
# With CORPUS_RENDER=1 each scene is also built and drawn (one 160x120 frame), which covers the
# builder and the CSG booleans too (slower: a check to run by hand, not part of the suite).
#   usage: [CORPUS_RENDER=1] corpus_test.sh POVVIEW OUTDIR [SCENES_DIR]
set -uo pipefail
povview="$(realpath "$1")"
out="$2"
source_dir="${3:-/usr/share/povray-3.7/scenes}"
per_scene_timeout=60
mode=(--parse-only -W 320 -H 240)
if [[ "${CORPUS_RENDER:-0}" == 1 ]]; then
    mode=(-W 160 -H 120 --frames 1)
fi

if [[ ! -d "$source_dir" ]]; then
    echo "FAIL: no sample scenes at $source_dir (package povray-examples)"
    exit 1
fi
rm -rf "$out/scenes"
mkdir -p "$out/scenes"
cp -rL "$source_dir/." "$out/scenes/"

run_one() {
    local scene="$1" dir base start rc ms first outcome
    dir="$(dirname "$scene")"
    base="$(basename "$scene")"
    start=$(date +%s%N)
    # shellcheck disable=SC2086 # the mode is a word list
    (cd "$dir" && timeout -k 5 "$per_scene_timeout" "$povview" "$base" $mode_words \
        -o "$base.osgpov.png" >"$base.parse.out" 2>"$base.parse.err")
    rc=$?
    ms=$(( ($(date +%s%N) - start) / 1000000 ))
    first="$(grep -m1 -E ': (error|fatal error): ' "$dir/$base.parse.err" | sed 's/\t/ /g')"
    if [[ $rc == 0 ]]; then
        outcome=parsed
    elif [[ $rc == 1 && -n "$first" ]]; then
        outcome=diagnostic
    elif [[ $rc == 124 || $rc == 137 ]]; then
        outcome=HANG
    else
        outcome="CRASH(rc=$rc)"
    fi
    printf '%s\t%s\t%d\t%s\n' "${scene#"$out/scenes/"}" "$outcome" "$ms" "$first"
}
export -f run_one
mode_words="${mode[*]}"
export povview out per_scene_timeout mode_words

find "$out/scenes" -name '*.pov' | sort |
    xargs -P "$(nproc 2>/dev/null || echo 2)" -I{} bash -c 'run_one "$@"' _ {} >"$out/corpus.tsv"

total=$(wc -l <"$out/corpus.tsv")
parsed=$(awk -F'\t' '$2 == "parsed"' "$out/corpus.tsv" | wc -l)
diagnostic=$(awk -F'\t' '$2 == "diagnostic"' "$out/corpus.tsv" | wc -l)
bad=$(awk -F'\t' '$2 != "parsed" && $2 != "diagnostic"' "$out/corpus.tsv" | wc -l)
echo "corpus: $total scenes: $parsed parsed completely, $diagnostic stopped with a diagnostic, $bad crashed or hung"
echo "commonest first errors (file and place left out):"
awk -F'\t' '$2 == "diagnostic" { sub(/^.*: (error|fatal error): /, "", $4); print $4 }' "$out/corpus.tsv" |
    sed -E "s/'[^']*'/'X'/g" | sort | uniq -c | sort -rn | head -25
if ((bad > 0)); then
    echo "FAIL: scenes that crashed or hung:"
    awk -F'\t' '$2 != "parsed" && $2 != "diagnostic"' "$out/corpus.tsv"
    exit 1
fi
