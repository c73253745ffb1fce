#!/usr/bin/env python3
"""Independent reference for the terrain tests (CLandBlockStruct::generate and calc_lighting,
docs/terrain.md).

Written from the documented behaviour, not from the C++ under test. Python floats are IEEE
doubles, so x87-double evaluation is exact here; f32() is the rounding at each float storage point.
Run: python3 tests/terrain/terrain_reference.py  (prints the numbers pasted into terrain_test.cpp)
     python3 tests/terrain/terrain_reference.py --check tests/terrain/terrain_test.cpp
     (the terrain_reference test: recomputes every number terrain_test.cpp pastes from here and
     fails on any that differs)
"""
import re
import struct
import sys


def f32(x):
    return struct.unpack('<f', struct.pack('<f', x))[0]


def bits(x):
    return '0x%08X' % struct.unpack('<I', struct.pack('<f', x))[0]


def split_hash(gx, gy):
    m = 0xFFFFFFFF
    return (gy * (214614067 * gx + 1813693831) - 1109124029 * gx - 1369149221) & m


def make_plane(v0, v1, v2):
    ax = f32(v1[0] - v0[0]); ay = f32(v1[1] - v0[1]); az = v1[2] - v0[2]
    bx = v2[0] - v0[0]; by = v2[1] - v0[1]; bz = v2[2] - v0[2]
    cx = f32(ay * bz - az * by)
    cy = f32(az * bx - bz * ax)
    cz = f32((by * ax - ay * bx) + 0.0)
    inv = 1.0 / (cz * cz + cy * cy + cx * cx) ** 0.5
    invf = f32(inv)
    n = (f32(inv * cx), f32(invf * cy), f32(invf * cz))
    s = 0.0
    for v in (v0, v1, v2):
        s += ((0.0 + n[2] * v[2]) + n[1] * v[1]) + n[0] * v[0]
    return n, f32(-s / 3.0)


def block(heights81, table, bx, by, poly=1):
    spc = 8 // poly; svc = spc + 1; step = 8 // spc
    plen = f32(192.0 / spc)
    pos = [None] * (svc * svc)
    for x in range(svc):
        for y in range(svc):
            pos[x * svc + y] = (f32(x * plen), f32(y * plen), table[heights81[step * (9 * x + y)]])
    tris = []
    for i in range(spc):
        for j in range(spc):
            V = lambda x, y: x * svc + y
            sw, se, nw, ne = V(i, j), V(i + 1, j), V(i, j + 1), V(i + 1, j + 1)
            if split_hash(bx * 8 + i, by * 8 + j) >> 31:
                tris += [(sw, se, ne), (sw, ne, nw)]
            else:
                tris += [(sw, se, nw), (ne, nw, se)]
    planes = [make_plane(pos[a], pos[b], pos[c]) for a, b, c in tris]
    acc = [[0.0, 0.0, 0.0] for _ in pos]
    for (n, _), t in zip(planes, tris):
        for v in t:
            for k in range(3):
                acc[v][k] = f32(acc[v][k] + n[k])
    normals = []
    for a in acc:
        ln = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) ** 0.5
        if ln < f32(0.0002):
            normals.append((0.0, 0.0, 1.0))
        else:
            inv = 1.0 / ln
            normals.append(tuple(f32(inv * c) for c in a))
    return pos, tris, planes, normals


def show(name, v):
    print(name, ', '.join('%.9g (%s)' % (c, bits(c)) for c in v))


# The blocks terrain_test.cpp builds, by test and variable: (heights, block x, block y, poly size).
TABLE = [float(2 * i) for i in range(256)]
HEIGHTS = {
    'zero': [0] * 81,
    'tilt': [3 * x + y for x in range(9) for y in range(9)],
    'ridge': [10 * (4 - abs(x - 4)) for x in range(9) for y in range(9)],
    'flat50': [50] * 81,
    'rise': [50 + 5 * x for x in range(9) for y in range(9)],
}
CASES = {
    'TrianglesFollowTheGlobalCut': {'t': ('zero', 0, 0, 1)},
    'TiltedPlane': {'t': ('tilt', 0x12, 0x34, 1)},
    'Ridge': {'t': ('ridge', 0xA9, 0xB4, 1)},
    'ReusedStorageBuildsTheSameBlock': {'reused': ('ridge', 0xA9, 0xB4, 1)},
    'BlockEdgesSeeOnlyTheirOwnSide': {'w': ('flat50', 0x20, 0x30, 1), 'e': ('rise', 0x21, 0x30, 1)},
    'CoarseLodSampling': {'t2': ('tilt', 0x12, 0x34, 2), 't4': ('tilt', 0x12, 0x34, 4),
                          't8': ('tilt', 0x12, 0x34, 8)},
}
HEX = r'(0x[0-9A-Fa-f]+)u'
FLOAT = r'(-?[0-9.]+)f'


def test_bodies(text):
    """{test name: body text} of every TEST(Suite, Name) in the file."""
    bodies = {}
    starts = [(m.start(), m.group(1)) for m in re.finditer(r'^TEST\(\w+, (\w+)\)', text, re.M)]
    for k, (at, name) in enumerate(starts):
        end = starts[k + 1][0] if k + 1 < len(starts) else len(text)
        bodies[name] = text[at:end]
    return bodies


def check(path):
    with open(path, encoding='utf-8') as f:
        text = f.read()
    bodies = test_bodies(text)
    problems, checked = [], 0

    def expect(what, got, want):
        nonlocal checked
        checked += 1
        if got != want:
            problems.append('%s: terrain_test.cpp has %s, the reference gives %s' % (what, want, got))

    split = bodies.get('SpecVectors', '')
    for gx, gy, h in re.findall(r'split_hash\((\d+), (\d+)\), ' + HEX, split):
        expect('split_hash(%s, %s)' % (gx, gy), '0x%08X' % split_hash(int(gx), int(gy)), h.upper().replace('0X', '0x'))
    for truth, gx, gy in re.findall(r'EXPECT_(TRUE|FALSE)\(sw_to_ne_cut\((\d+), (\d+)\)\)', split):
        expect('sw_to_ne_cut(%s, %s)' % (gx, gy), split_hash(int(gx), int(gy)) >> 31 == 1, truth == 'TRUE')
    cut = re.search(r'const int expect\[8\] = \{([\d, ]+)\}', bodies.get('TrianglesFollowTheGlobalCut', ''))
    if cut:
        want = [int(v) for v in cut.group(1).split(',')]
        expect('cuts of block 0xA9B4 column 3', [split_hash(0xA9 * 8 + 3, 0xB4 * 8 + j) >> 31 for j in range(8)], want)

    for test, blocks in CASES.items():
        body = bodies.get(test)
        if body is None:
            problems.append('terrain_test.cpp has no test %s' % test)
            continue
        before = checked
        built = {var: block(HEIGHTS[h], TABLE, bx, by, poly) for var, (h, bx, by, poly) in blocks.items()}
        svc = {var: 8 // blocks[var][3] + 1 for var in blocks}
        loop = re.search(r'for \(int v : \{([\d, ]+)\}\)', body)
        loop_vertices = [int(v) for v in loop.group(1).split(',')] if loop else []
        for var, (pos, tris, planes, normals) in built.items():
            v = re.escape(var)
            index = r'(?:%s\.vertex_index\((\d+),\s*(\d+)\)|(\w+))' % v
            for x, y, flat, *want in re.findall(
                    r'expect_bits\(%s\.vertex_normals\[%s\],\s*%s,\s*%s,\s*%s\)' % (v, index, HEX, HEX, HEX), body):
                if x:
                    vertices = [int(x) * svc[var] + int(y)]
                elif flat.isdigit():
                    vertices = [int(flat)]
                else:
                    vertices = loop_vertices
                for vi in vertices:
                    expect('%s %s.vertex_normals[%d]' % (test, var, vi), [bits(c) for c in normals[vi]],
                           [w.upper().replace('0X', '0x') for w in want])
            for k, *want in re.findall(r'expect_bits\(%s\.planes\[(\d+)\]\.n,\s*%s,\s*%s,\s*%s\)' % (v, HEX, HEX, HEX), body):
                expect('%s %s.planes[%s].n' % (test, var, k), [bits(c) for c in planes[int(k)][0]],
                       [w.upper().replace('0X', '0x') for w in want])
            for k, want in re.findall(r'bits\(%s\.planes\[(\d+)\]\.d\),\s*%s' % (v, HEX), body):
                expect('%s %s.planes[%s].d' % (test, var, k), bits(planes[int(k)][1]), want.upper().replace('0X', '0x'))
            for k, a, b, c in re.findall(r'%s\.triangles\[(\d+)\],\s*\(std::array<std::uint16_t, 3>\{(\d+), (\d+), (\d+)\}\)' % v, body):
                expect('%s %s.triangles[%s]' % (test, var, k), tuple(tris[int(k)]), (int(a), int(b), int(c)))
            for x, y, flat, *want in re.findall(
                    r'%s\.positions\[%s\],\s*\(Vec3\{%s, %s, %s\}\)' % (v, index, FLOAT, FLOAT, FLOAT), body):
                vi = int(x) * svc[var] + int(y) if x else int(flat)
                expect('%s %s.positions[%d]' % (test, var, vi), tuple(pos[vi]), tuple(float(w) for w in want))
        if checked == before:
            problems.append('%s: no number of the reference found (has the test changed shape?)' % test)
    for p in problems:
        print(p)
    if problems:
        print('terrain reference: %d of %d numbers differ' % (len(problems), checked))
        return 1
    print('terrain reference: the %d numbers of terrain_test.cpp agree' % checked)
    return 0


if __name__ == '__main__':
    if len(sys.argv) == 3 and sys.argv[1] == '--check':
        sys.exit(check(sys.argv[2]))
    print('split hash vectors (CLandBlockStruct::ConstructPolygons):')
    for g in [(0, 0), (1, 0), (0, 1), (1, 1), (1000, 1000), (1355, 1445)]:
        h = split_hash(*g); print(' ', g, '0x%08X' % h, h >> 31)

    # Table used by every case below: H[i] = 2·i (exact in float).
    table = [float(2 * i) for i in range(256)]

    # Tilted plane: height index 3x + y, so z = 6x + 2y over positions (24x, 24y).
    tilt = [3 * x + y for x in range(9) for y in range(9)]
    pos, tris, planes, normals = block(tilt, table, 0x12, 0x34)
    print('tilted block 0x1234: plane 0', planes[0], [bits(c) for c in planes[0][0]], bits(planes[0][1]))
    print('  plane 1', planes[1], [bits(c) for c in planes[1][0]], bits(planes[1][1]))
    for v in (0, 40, 80, 8, 72):
        show('  vertex normal %d' % v, normals[v])

    # Ridge along x = 4 (north-south): height index 10·(4 − |x − 4|).
    ridge = [10 * (4 - abs(x - 4)) for x in range(9) for y in range(9)]
    pos, tris, planes, normals = block(ridge, table, 0xA9, 0xB4)
    for x, y in [(4, 4), (3, 4), (5, 4), (4, 0), (4, 8), (0, 0)]:
        show('ridge 0xA9B4 normal (%d,%d)' % (x, y), normals[x * 9 + y])
    print('ridge cuts on column x=3,4:', [split_hash(0xA9 * 8 + 3, 0xB4 * 8 + j) >> 31 for j in range(8)],
          [split_hash(0xA9 * 8 + 4, 0xB4 * 8 + j) >> 31 for j in range(8)])

    # Block edges: block (0x20,0x30) flat at index 50, its east neighbour (0x21,0x30) rising east:
    # index 50 + 5x. The shared edge vertices have the same position but see only their own side.
    flat = [50] * 81
    rise = [50 + 5 * x for x in range(9) for y in range(9)]
    _, _, _, nw_ = block(flat, table, 0x20, 0x30)
    _, _, _, ne_ = block(rise, table, 0x21, 0x30)
    show('edge west block (8,4)', nw_[8 * 9 + 4])
    show('edge east block (0,4)', ne_[0 * 9 + 4])
    show('edge east block (0,0)', ne_[0])
    show('edge east block (4,4)', ne_[4 * 9 + 4])

    # LOD: poly size 2 and 8 on the tilted plane.
    pos2, tris2, planes2, normals2 = block(tilt, table, 0x12, 0x34, poly=2)
    print('lod2 pos (1,2)', pos2[1 * 5 + 2], 'tri0', tris2[0], tris2[1])
    show('lod2 normal (2,2)', normals2[2 * 5 + 2])
    pos8, tris8, planes8, normals8 = block(tilt, table, 0x12, 0x34, poly=8)
    print('lod8 pos', pos8, 'tris', tris8)
    show('lod8 normal 0', normals8[0])
