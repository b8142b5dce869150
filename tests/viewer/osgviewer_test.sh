#!/usr/bin/env bash
# The stock osgviewer, loading a .pov scene through our plugin, shows it shaded: under a private
# Xvfb (Mesa llvmpipe over GLX) it opens a 320×240 window, the root window is captured with
# ImageMagick, and every expected colour (the background from the ClearNode and each object's
# sRGB-encoded pigment, see colours.pov) must cover enough pixels.
#   usage: osgviewer_test.sh LIBDIR SCENE OUTDIR     (LIBDIR becomes OSG_LIBRARY_PATH)
set -euo pipefail

if [ "$#" -ne 3 ]; then
    echo "usage: $0 LIBDIR SCENE OUTDIR" >&2
    exit 2
fi
libdir="$1"
scene="$2"
outdir="$3"

# name R G B, each the sRGB encoding of a pigment in colours.pov (x<=0.0031308 ? 12.92x :
# 1.055x^(1/2.4)-0.055, times 255, rounded).
expected=(
    "background 137 137 137" # rgb <0.25, 0.25, 0.25>
    "red_sphere 231 39 39"   # rgb <0.8, 0.02, 0.02>
    "green_box 39 188 39"    # rgb <0.02, 0.5, 0.02>
    "blue_sphere 39 63 218"  # rgb <0.02, 0.05, 0.7>
)
tolerance=6     # levels per channel
min_pixels=200  # of 76,800
width=320
height=240
deadline_s=25   # for the whole run, from Xvfb's start to the last capture

fail() {
    echo "osgviewer test FAILED: $*" >&2
    exit 1
}

for tool in Xvfb osgviewer xdotool import convert awk timeout; do
    command -v "$tool" > /dev/null || fail "'$tool' not found (packages: xvfb xdotool imagemagick openscenegraph)"
done
[ -f "$scene" ] || fail "no scene at $scene"
if [ ! -f "$libdir/osgPlugins-3.6.5/osgdb_pov.so" ] && [ ! -f "$libdir/osgdb_pov.so" ]; then
    fail "no osgdb_pov.so under $libdir"
fi

mkdir -p "$outdir"
png="$outdir/osgviewer.png"
log="$outdir/osgviewer.log"
xvfb_log="$outdir/xvfb.log"
display_file="$outdir/xvfb.display"
rm -f "$png" "$log" "$xvfb_log" "$display_file"

xvfb_pid=""
viewer_pid=""
# Stops what this script started, by pid: the viewer first, then the X server.
cleanup() {
    local pid
    for pid in "$viewer_pid" "$xvfb_pid"; do
        [ -n "$pid" ] || continue
        if kill -0 "$pid" 2> /dev/null; then
            kill -TERM "$pid" 2> /dev/null || true
            for _ in 1 2 3 4 5 6 7 8 9 10; do
                kill -0 "$pid" 2> /dev/null || break
                sleep 0.1
            done
            kill -KILL "$pid" 2> /dev/null || true
        fi
        wait "$pid" 2> /dev/null || true
    done
    viewer_pid=""
    xvfb_pid=""
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM HUP

start_s=$SECONDS
time_left() { [ $((SECONDS - start_s)) -lt "$deadline_s" ]; }

# A private X server on a display it picks itself (-displayfd: no lock-file race, no xauth).
# Not xvfb-run: it has to outlive several clients, and this keeps its pid for the trap. The
# built-in fonts serve, so xfonts-base (a recommends of xvfb) is not needed.
Xvfb -displayfd 3 -screen 0 "${width}x${height}x24" -nolisten tcp -noreset -fp built-ins \
    3> "$display_file" > "$xvfb_log" 2>&1 &
xvfb_pid=$!
display=""
while [ -z "$display" ]; do
    kill -0 "$xvfb_pid" 2> /dev/null || { cat "$xvfb_log" >&2; fail "Xvfb exited at start"; }
    time_left || fail "Xvfb did not report a display"
    sleep 0.1
    display="$(tr -dc '0-9' < "$display_file" || true)"
done

export DISPLAY=":$display"
unset XAUTHORITY WAYLAND_DISPLAY
export LIBGL_ALWAYS_SOFTWARE=1
export __GLX_VENDOR_LIBRARY_NAME=mesa
export OSG_LIBRARY_PATH="$libdir"
export OSG_NOTIFY_LEVEL="${OSG_NOTIFY_LEVEL:-WARN}"
export OSG_THREADING=SingleThreaded
# llvmpipe frames are much faster without glibc trimming the heap each frame (headless.md).
export MALLOC_TRIM_THRESHOLD_=1073741824
export MALLOC_TOP_PAD_=67108864

osgviewer --window 0 0 "$width" "$height" "$scene" > "$log" 2>&1 &
viewer_pid=$!

# osgViewer's X11 window has an empty WM_NAME; its WM_CLASS is ("OSG", "osgViewer").
window=""
while [ -z "$window" ]; do
    if ! kill -0 "$viewer_pid" 2> /dev/null; then
        cat "$log" >&2
        fail "osgviewer exited before showing a window"
    fi
    time_left || { cat "$log" >&2; fail "no osgviewer window within ${deadline_s} s"; }
    window="$(timeout 2 xdotool search --sync --onlyvisible --class osgViewer 2> /dev/null |
        head -n 1 || true)"
done
echo "osgviewer window $window on display $DISPLAY after $((SECONDS - start_s)) s"

# The capture's colours, one "count: (r,g,b) ..." line each.
histogram() {
    convert "$png" -alpha off -depth 8 -format %c histogram:info:-
}

# Counts the pixels of a histogram (stdin) within ±tolerance of each expected colour: "name
# count" lines.
count_colours() {
    awk -v tol="$tolerance" -v want="${expected[*]}" '
            BEGIN { n = split(want, w, " "); k = 0
                    for (i = 1; i + 3 <= n; i += 4) { k++; name[k] = w[i]
                        r[k] = w[i + 1]; g[k] = w[i + 2]; b[k] = w[i + 3]; count[k] = 0 } }
            {   pixels = $1; sub(/:$/, "", pixels)
                t = $0; sub(/^[^(]*\(/, "", t); sub(/\).*$/, "", t); gsub(/ /, "", t)
                if (split(t, c, ",") < 3) next
                for (j = 1; j <= k; j++) {
                    if (c[1] - r[j] <= tol && r[j] - c[1] <= tol &&
                        c[2] - g[j] <= tol && g[j] - c[2] <= tol &&
                        c[3] - b[j] <= tol && b[j] - c[3] <= tol) { count[j] += pixels; break } } }
            END { for (j = 1; j <= k; j++) print name[j], count[j] }'
}

# The window maps before llvmpipe has drawn a frame: capture until every colour is there. Give
# up early once the picture has settled (two captures alike, more than one colour, 3 s after the
# window showed), else at the deadline.
window_s=$SECONDS
previous=""
sleep 0.5
while :; do
    if ! kill -0 "$viewer_pid" 2> /dev/null; then
        cat "$log" >&2
        fail "osgviewer exited while showing the scene"
    fi
    timeout 10 import -window root "$png" || fail "import could not capture the screen"
    colours="$(histogram)" || fail "ImageMagick could not read the capture $png"
    counts="$(count_colours <<< "$colours")"
    ok=1
    while read -r name count; do
        [ "$count" -ge "$min_pixels" ] || ok=0
    done <<< "$counts"
    [ "$ok" -eq 1 ] && break
    if [ "$colours" = "$previous" ] && [ "$(wc -l <<< "$colours")" -gt 1 ] &&
        [ $((SECONDS - window_s)) -ge 3 ]; then
        break
    fi
    previous="$colours"
    time_left || break
    sleep 0.5
done

# Close the viewer as a user would (Escape), then make sure it is gone.
timeout 2 xdotool key --window "$window" Escape 2> /dev/null || true
for _ in $(seq 1 20); do
    kill -0 "$viewer_pid" 2> /dev/null || break
    sleep 0.1
done
cleanup

echo "captured $png (${width}x${height}) after $((SECONDS - start_s)) s; pixels per colour (±$tolerance levels, need >= $min_pixels):"
missing=""
for entry in "${expected[@]}"; do
    read -r name r g b <<< "$entry"
    count="$(awk -v n="$name" '$1 == n { print $2 }' <<< "$counts")"
    status=ok
    if [ "${count:-0}" -lt "$min_pixels" ]; then
        status=MISSING
        missing="$missing $name"
    fi
    printf '  %-12s (%3d,%3d,%3d) %6d  %s\n' "$name" "$r" "$g" "$b" "${count:-0}" "$status"
done
if [ -n "$missing" ]; then
    echo "most common colours in the capture:" >&2
    sort -rn <<< "$colours" | head -n 8 >&2
    if [ -s "$log" ]; then
        echo "osgviewer said:" >&2
        tail -n 20 "$log" >&2
    fi
    fail "colours not shown by osgviewer:$missing (see $png)"
fi
if [ -s "$log" ]; then
    echo "osgviewer said:"
    tail -n 20 "$log"
fi
echo "osgviewer showed the scene: background and every object colour present"
