#!/usr/bin/env bash
# The SDL front end and the scene model know nothing of OSG (ARCHITECTURE.md).
set -euo pipefail
root="$1"
if grep -rnE '#include *[<"]osg' "$root/osgPlugins/pov/sdl" "$root/osgPlugins/pov/scene"; then
    echo "FAIL: OSG included in sdl/ or scene/"
    exit 1
fi
echo "layering: sdl/ and scene/ are OSG-free"
