#!/usr/bin/env python3
"""Measures the 267 lattice values of POV-Ray 3.7's noise function from povray's own output.

POV-Ray's noise (noise_generator 1 and 2) interpolates, between lattice points, a value and a
gradient that it looks up in a table of 267 numbers through a hash of the lattice cell. The
hash is a permutation made by a linear congruential generator (a formula, written here); the
numbers are not derivable, so this script asks povray for them: at a lattice point the noise
is half of one table entry, and vturbulence with one octave (POV-Ray's DNoise) gives three
entries at once. The few entries that appear only as gradients are solved from points one
quarter of a cell off the lattice. Every entry is then checked against povray at random
points. Output: the C++ table for osgPlugins/pov/scene/NoiseTable.cpp, on stdout.

Usage: scripts/measure_noise_table.py > osgPlugins/pov/scene/NoiseTable.inc
"""
import os
import random
import subprocess
import sys
import tempfile

MINX = -10000


def hash_table():
    table = list(range(4096))
    seed = 0
    for i in range(4095, -1, -1):
        seed = (seed * 1812433253 + 12345) & 0xFFFFFFFF
        signed = seed - (1 << 32) if seed & 0x80000000 else seed
        j = ((signed >> 16) & 0x7FFF) % 4096
        table[i], table[j] = table[j], table[i]
    return table + table


HASH = hash_table()


def cell(v):
    t = int(v) if v >= 0 else int(v - (1 - 1e-10))
    return (t - MINX) & 0xFFF, v - t


def entry(ix, iy, iz):
    """The table entry of lattice corner (ix, iy, iz) (already wrapped to 0..4095)."""
    h = HASH[HASH[ix] ^ iy]
    return HASH[h ^ iz] & 0xFF


def dnoise_terms(p):
    """DNoise(p) per component as {entry index: coefficient} (linear in the table)."""
    (ix, fx), (iy, fy), (iz, fz) = cell(p[0]), cell(p[1]), cell(p[2])
    s = [f * f * (3 - 2 * f) for f in (fx, fy, fz)]
    out = [{}, {}, {}]
    for cx in (0, 1):
        for cy in (0, 1):
            for cz in (0, 1):
                w = ((s[0] if cx else 1 - s[0]) * (s[1] if cy else 1 - s[1]) *
                     (s[2] if cz else 1 - s[2]))
                e = entry(ix + cx, iy + cy, iz + cz)
                d = (fx - cx, fy - cy, fz - cz)
                for comp in range(3):
                    base = e + 4 * comp
                    terms = out[comp]
                    for k, c in ((base, 0.5), (base + 1, d[0]), (base + 2, d[1]),
                                 (base + 3, d[2])):
                        terms[k] = terms.get(k, 0.0) + w * c
    return out


def povray_dnoise(points):
    """vturbulence(2, 0.5, 1, P) — POV-Ray's DNoise — at each point, from povray."""
    with tempfile.TemporaryDirectory() as d:
        lines = ['#version 3.7;', '#fopen F "out.txt" write']
        for p in points:
            lines.append('#write (F, vstr(3, vturbulence(2, 0.5, 1, <%r, %r, %r>), " ", 0, 15), "\\n")'
                         % tuple(p))
        lines.append('#fclose F')
        with open(os.path.join(d, 'probe.pov'), 'w') as f:
            f.write('\n'.join(lines) + '\n')
        subprocess.run(['povray', '+Iprobe.pov', '-D', '-W8', '-H8', '-GA'], cwd=d,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        with open(os.path.join(d, 'out.txt')) as f:
            return [[float(v) for v in line.split()] for line in f]


def main():
    # One lattice point per entry index: DNoise there is half of entries e, e+4 and e+8.
    lattice = {}
    x = 0
    while len(lattice) < 256:
        for y in range(4):
            e = entry((x - MINX) & 0xFFF, (y - MINX) & 0xFFF, (0 - MINX) & 0xFFF)
            lattice.setdefault(e, (x, y, 0))
        x += 1
    points = [lattice[e] for e in range(256)]
    table = {}
    for e, v in zip(range(256), povray_dnoise(points)):
        for comp in range(3):
            table[e + 4 * comp] = 2.0 * v[comp]
    # The rest appear only with a lattice offset: solve each from points off the lattice
    # along one axis, where it is the equation's one unknown.
    probes = [(px + 0.25, py, pz) for (px, py, pz) in points] + \
             [(px, py + 0.25, pz) for (px, py, pz) in points] + \
             [(px, py, pz + 0.25) for (px, py, pz) in points]
    values = povray_dnoise(probes)
    for p, v in zip(probes, values):
        for comp, terms in enumerate(dnoise_terms(p)):
            unknown = [k for k, c in terms.items() if k not in table and abs(c) > 1e-12]
            if len(unknown) == 1:
                k = unknown[0]
                rest = sum(c * table[j] for j, c in terms.items() if j != k and abs(c) > 1e-12)
                table[k] = (v[comp] - rest) / terms[k]
    missing = [k for k in range(267) if k not in table]
    if missing:
        sys.exit('entries not measured: %s' % missing)
    # POV-Ray's table holds six significant digits; the solved values agree to about 1e-12.
    table = {k: float('%.6g' % v) for k, v in table.items()}
    # Check: DNoise at random points, from the table, against povray.
    rng = random.Random(7)
    check = [(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50))
             for _ in range(400)]
    worst = 0.0
    for p, v in zip(check, povray_dnoise(check)):
        for comp, terms in enumerate(dnoise_terms(p)):
            mine = sum(c * table[k] for k, c in terms.items() if abs(c) > 1e-12)
            worst = max(worst, abs(mine - v[comp]))
    if worst > 1e-9:
        sys.exit('table disagrees with povray by %g' % worst)
    print('// Measured from povray 3.7 by scripts/measure_noise_table.py; largest difference')
    print('// from povray over 400 random points: %.1e.' % worst)
    for i in range(0, 267, 6):
        print('    ' + ' '.join('%.6g,' % table[k] for k in range(i, min(i + 6, 267))))


if __name__ == '__main__':
    main()
