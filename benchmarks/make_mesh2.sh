#!/usr/bin/env bash
# Writes a POV-Ray scene with one mesh2 of N×N quads (2·N² triangles; N = 204 gives 83,232)
# as an SDL file of the shape that exporters write: vertex_vectors, normal_vectors,
# face_indices.   usage: make_mesh2.sh OUT.pov [N]
set -euo pipefail
out="$1"
n="${2:-204}"
awk -v n="$n" 'BEGIN {
    print "#version 3.7;"
    print "global_settings { assumed_gamma 1.0 }"
    print "camera { location <0.5, 1.2, -0.8> look_at <0.5, 0, 0.5> }"
    print "light_source { <0, 5, -5> color rgb 1 }"
    print "mesh2 {"
    vertices = (n + 1) * (n + 1)
    printf "  vertex_vectors { %d", vertices
    for (j = 0; j <= n; ++j)
        for (i = 0; i <= n; ++i)
            printf ",\n    <%.6f, %.6f, %.6f>", i / n, 0.05 * sin(i * 0.3) * cos(j * 0.2), j / n
    print "\n  }"
    printf "  normal_vectors { %d", vertices
    for (j = 0; j <= n; ++j)
        for (i = 0; i <= n; ++i)
            printf ",\n    <0, 1, 0>"
    print "\n  }"
    printf "  face_indices { %d", 2 * n * n
    for (j = 0; j < n; ++j)
        for (i = 0; i < n; ++i) {
            a = j * (n + 1) + i; b = a + 1; c = a + n + 1; d = c + 1
            printf ",\n    <%d, %d, %d>, <%d, %d, %d>", a, b, d, a, d, c
        }
    print "\n  }"
    print "  pigment { rgb <0.8, 0.7, 0.6> }"
    print "}"
}' >"$out"
