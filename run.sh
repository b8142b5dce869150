#!/usr/bin/env bash
# The main job: set up, build, then render SCENE (default: the bundled showcase) with osgPov and
# with POV-Ray side by side; images and report under out/, one line of figures on stdout.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
scene="${1:-$root/examples/scenes/showcase.pov}"
shift || true
"$root/scripts/setup.sh"
mkdir -p "$root/out"
"$root/build/bin/povcompare" "$scene" -W 640 -H 480 --out "$root/out" "$@"
