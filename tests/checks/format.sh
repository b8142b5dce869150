#!/usr/bin/env bash
# Every C++ file of ours is clang-format clean (.clang-format at the root).
set -euo pipefail
root="$1"
cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.h' 'osgPovMaterial/include/osgPovMaterial/*' \
    'osgShadowExt/include/osgShadowExt/*' 2>/dev/null || true)
if ((${#files[@]} == 0)); then
    mapfile -t files < <(find osgPlugins osgPovMaterial osgShadowExt examples tests \
        -name '*.cpp' -o -name '*.h')
fi
clang-format --dry-run -Werror "${files[@]}"
echo "format: ${#files[@]} files clean"
