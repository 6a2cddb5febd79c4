#!/usr/bin/env python3
"""Colors for pictures of consistent quad meshes: corresponding quads get one color, for
`render_mesh --face-colors` (one "r g b" line per face). The colors come in patches (cells of
four mean edge lengths in space, on the source or on one side of the mirror) so that the
correspondence shows at a glance.

    corresponding_colors.py mirror QUADS.obj STATS.json COLORS.txt
        the quads of a symmetric design (the program's --quads and --stats with --symmetry):
        a quad and the quad whose centroid is nearest to its mirror image across the plane of
        the statistics ("symmetry_plane") share a color when each is the other's nearest, and
        are left white otherwise (a quad the mirror does not carry onto a quad)
    corresponding_colors.py transfer A.obj B.obj COLORS_A.txt COLORS_B.txt
        the quads of a pair laid out with --quad-layout transfer: B's quads are A's carried by
        the map, face for face, so face i of both gets the color of its patch on A

Prints the share of the quads that found their partner. Not a test; see the README."""
import json, math, sys

from quad_sweep import read_off  # this directory


def read_faces(path):
    """the points and faces of an OFF or OBJ file"""
    if path.endswith(".off"):
        return read_off(path)
    points, faces = [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if t and t[0] == "v":
                points.append(tuple(float(x) for x in t[1:4]))
            elif t and t[0] == "f":
                faces.append([int(x.split("/")[0]) - 1 for x in t[1:]])
    return points, faces


def color(k):
    """a bright color for index k, neighbouring indices far apart in hue"""
    h = (k * 0.6180339887498949) % 1.0
    s, v = 0.45 + 0.3 * ((k * 7) % 3) / 2, 0.95
    i = int(h * 6)
    f = h * 6 - i
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    return [(v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q)][i % 6]


def patch_color(c, size):
    """the color of the patch (a cube of side `size`) that holds the point c"""
    key = tuple(int(math.floor(c[k] / size)) for k in range(3))
    return color((key[0] * 73856093) ^ (key[1] * 19349663) ^ (key[2] * 83492791) & 0xFFFFFF)


def mean_edge(points, faces):
    total = sum(math.dist(points[f[i]], points[f[(i + 1) % len(f)]]) for f in faces for i in range(len(f)))
    return total / sum(len(f) for f in faces)


def centroids(points, faces):
    return [tuple(sum(points[v][k] for v in f) / len(f) for k in range(3)) for f in faces]


def nearest_index(cells, size, centers, q):
    """the index of the center nearest to q among the grid cells around it"""
    key = tuple(int(math.floor(q[k] / size)) for k in range(3))
    best, best_d = -1, float("inf")
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dz in (-1, 0, 1):
                for j in cells.get((key[0] + dx, key[1] + dy, key[2] + dz), ()):
                    d = sum((centers[j][k] - q[k]) ** 2 for k in range(3))
                    if d < best_d:
                        best, best_d = j, d
    return best


def mirror_colors(quads, stats):
    points, faces = read_faces(quads)
    with open(stats) as f:
        plane = json.load(f)["symmetry_plane"]
    o, n = plane["point"], plane["normal"]
    length = math.sqrt(sum(x * x for x in n))
    n = [x / length for x in n]
    centers = centroids(points, faces)
    size = mean_edge(points, faces)
    cells = {}
    for j, c in enumerate(centers):
        cells.setdefault(tuple(int(math.floor(c[k] / size)) for k in range(3)), []).append(j)

    def reflect(p):
        d = sum((p[k] - o[k]) * n[k] for k in range(3))
        return tuple(p[k] - 2 * d * n[k] for k in range(3))

    partner = [nearest_index(cells, size, centers, reflect(c)) for c in centers]
    def canonical(c):  # the point or its mirror image, whichever lies on the side of the normal
        return c if sum((c[k] - o[k]) * n[k] for k in range(3)) >= 0 else reflect(c)

    out, paired = [], 0
    for j, p in enumerate(partner):
        if p >= 0 and partner[p] == j:
            out.append(patch_color(canonical(centers[min(j, p)]), 4 * size))
            paired += 1
        else:
            out.append((1.0, 1.0, 1.0))
    return out, paired / max(1, len(faces))


def write(path, colors):
    with open(path, "w") as f:
        for c in colors:
            f.write("%.4f %.4f %.4f\n" % c)


def main():
    if len(sys.argv) == 5 and sys.argv[1] == "mirror":
        colors, share = mirror_colors(sys.argv[2], sys.argv[3])
        write(sys.argv[4], colors)
        print("%d quads, %.1f%% paired with their mirror image" % (len(colors), 100 * share))
    elif len(sys.argv) == 6 and sys.argv[1] == "transfer":
        pa, fa = read_faces(sys.argv[2])
        fb = read_faces(sys.argv[3])[1]
        if len(fa) != len(fb):
            sys.exit("%s has %d faces and %s %d: not a transferred layout" % (sys.argv[2], len(fa), sys.argv[3], len(fb)))
        size = 4 * mean_edge(pa, fa)
        colors = [patch_color(c, size) for c in centroids(pa, fa)]
        write(sys.argv[4], colors)
        write(sys.argv[5], colors)
        print("%d quads, face for face" % len(fa))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
