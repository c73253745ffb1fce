#!/usr/bin/env python3
"""Independent reference for the terrain tests (spec retail-behaviour §4.4–§4.9).

Written from the spec's words, not from the C++ under test. Python floats are IEEE doubles, so
x87-double evaluation is exact here; f32() is the rounding at each float storage point.
Run: python3 tests/terrain/terrain_reference.py  (prints the numbers pasted into terrain_test.cpp)
"""
import struct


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


if __name__ == '__main__':
    print('split hash vectors (spec §4.6 item 7):')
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
