#!/usr/bin/env bash
# The node kit as a library: `cmake --install` into a fresh prefix, then an application
# outside the project configures with find_package(osgPovMaterial), builds and runs.
set -euo pipefail
build="$1"
consumer="$2"
out="$3"
rm -rf "$out"
mkdir -p "$out"
cmake --install "$build" --prefix "$out/prefix" >"$out/install.log"
for f in include/osgPovMaterial/MaterialLibrary include/osgShadowExt/ShadowAtlas \
    lib/cmake/osgPovMaterial/osgPovMaterialConfig.cmake lib/osgPlugins-3.6.5/osgdb_pov.so; do
    [[ -e "$out/prefix/$f" ]] || { echo "FAIL: $f not installed"; exit 1; }
done
cmake -S "$consumer" -B "$out/consumer" -DCMAKE_PREFIX_PATH="$out/prefix" \
    -DCMAKE_BUILD_TYPE=Release >"$out/configure.log"
cmake --build "$out/consumer" >"$out/build.log"
"$out/consumer/consumer"
