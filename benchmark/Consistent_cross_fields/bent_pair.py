#!/usr/bin/env python3
"""A pair of meshes under a known deformation, for the pictures of corresponding quads.

    bent_pair.py A.off BENT.off ANGLE
        writes BENT.off: A bent about the axis through its center along its shortest bounding-box
        side, each point turned by ANGLE degrees times its position along the longest side
        (from -1/2 to 1/2); same vertices and faces as A
    bent_pair.py map A.off BENT.off B.off MAP
        writes MAP, the pointwise map from A to B (SPEC 8: "t b0 b1 b2" per vertex of A): the
        closest point of B to the bent image of each vertex of A (B is BENT.off remeshed, e.g.
        by remesh_one_side)

Not a test; see the README of this directory."""
import math, sys

from quad_sweep import read_off  # this directory


def write_off(path, points, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for p in points:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        for t in faces:
            f.write("%d %s\n" % (len(t), " ".join(map(str, t))))


def bend(points, degrees):
    lo = [min(p[k] for p in points) for k in range(3)]
    hi = [max(p[k] for p in points) for k in range(3)]
    ext = [hi[k] - lo[k] for k in range(3)]
    c = [(hi[k] + lo[k]) / 2 for k in range(3)]
    a = max(range(3), key=lambda k: ext[k])  # along this axis
    b = min(range(3), key=lambda k: ext[k])  # about this axis
    o = 3 - a - b                            # turns in the plane of a and o
    out = []
    for p in points:
        t = math.radians(degrees) * (p[a] - c[a]) / ext[a]
        q = list(p)
        x, y = p[a] - c[a], p[o] - c[o]
        q[a] = c[a] + math.cos(t) * x - math.sin(t) * y
        q[o] = c[o] + math.sin(t) * x + math.cos(t) * y
        out.append(q)
    return out


def sub(u, v): return [u[0] - v[0], u[1] - v[1], u[2] - v[2]]
def dot(u, v): return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def closest_on_triangle(p, a, b, c):
    """barycentric weights of the point of triangle abc closest to p (Ericson's regions)"""
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0: return (1, 0, 0)
    bp = sub(p, b)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3: return (0, 1, 0)
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        v = d1 / (d1 - d3)
        return (1 - v, v, 0)
    cp = sub(p, c)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6: return (0, 0, 1)
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        w = d2 / (d2 - d6)
        return (1 - w, 0, w)
    va = d3 * d6 - d5 * d4
    if va <= 0 and (d4 - d3) >= 0 and (d5 - d6) >= 0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return (0, 1 - w, w)
    denom = 1 / (va + vb + vc)
    v, w = vb * denom, vc * denom
    return (1 - v - w, v, w)


def pointwise_map(points_a, bent_a, points_b, faces_b):
    edge = sum(math.dist(points_b[t[i]], points_b[t[(i + 1) % 3]]) for t in faces_b for i in range(3)) / (3 * len(faces_b))
    size = 2 * edge
    cells = {}
    for f, t in enumerate(faces_b):
        lo = [min(points_b[v][k] for v in t) for k in range(3)]
        hi = [max(points_b[v][k] for v in t) for k in range(3)]
        for x in range(int(math.floor(lo[0] / size)), int(math.floor(hi[0] / size)) + 1):
            for y in range(int(math.floor(lo[1] / size)), int(math.floor(hi[1] / size)) + 1):
                for z in range(int(math.floor(lo[2] / size)), int(math.floor(hi[2] / size)) + 1):
                    cells.setdefault((x, y, z), []).append(f)
    lines = []
    for p in bent_a:
        key = [int(math.floor(p[k] / size)) for k in range(3)]
        best = None
        for r in range(1, 64):  # rings of cells until a face is found, then one more ring
            found = []
            for x in range(key[0] - r, key[0] + r + 1):
                for y in range(key[1] - r, key[1] + r + 1):
                    for z in range(key[2] - r, key[2] + r + 1):
                        found.extend(cells.get((x, y, z), ()))
            if found:
                for f in set(found):
                    a, b, c = (points_b[v] for v in faces_b[f])
                    w = closest_on_triangle(p, a, b, c)
                    q = [w[0] * a[k] + w[1] * b[k] + w[2] * c[k] for k in range(3)]
                    d = math.dist(p, q)
                    if best is None or d < best[0]:
                        best = (d, f, w)
                break
        d, f, w = best
        w = [max(0., x) for x in w]
        w = [x / sum(w) for x in w]
        lines.append("%d %.12f %.12f %.12f" % (f, w[0], w[1], w[2]))
    return lines


def main():
    if len(sys.argv) == 4:
        points, faces = read_off(sys.argv[1])
        write_off(sys.argv[2], bend(points, float(sys.argv[3])), faces)
    elif len(sys.argv) == 6 and sys.argv[1] == "map":
        a, _ = read_off(sys.argv[2])
        bent, _ = read_off(sys.argv[3])
        b, fb = read_off(sys.argv[4])
        with open(sys.argv[5], "w") as f:
            f.write("\n".join(pointwise_map(a, bent, b, fb)) + "\n")
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
