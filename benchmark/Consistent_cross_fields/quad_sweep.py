#!/usr/bin/env python3
"""The quad-mesh sweep of issue 12: every mesh of a list, at several edge lengths, with the
symmetric design (--symmetry auto) and with alpha_c = 0, through the command-line program.
Prints one Markdown table row per run (validity, irregular vertices, folds, holes, scaled
Jacobian, singularities before and after the design's simplification, times).

    python3 benchmark/Consistent_cross_fields/quad_sweep.py build/consistent_cross_fields \\
        /usr/share/doc/libcgal-dev/data.tar.gz [--meshes cow camel ...] [--fractions 0.01 0.02 0.04] \\
        [--program-args "--curvature-sizing 0.5"] [--noise 0.3]

Not a test: it takes minutes. The meshes are unpacked from libcgal-demo's data to a
temporary directory. With --noise A every mesh is first made a noisy scan of itself: each
vertex moves along its normal by a uniform random amount in [-A, A] times the mean edge
length (the seed is fixed per mesh name, so runs are repeatable)."""
import argparse, json, os, random, subprocess, tarfile, tempfile, time, zlib

DEFAULT_MESHES = ["cow", "camel", "elephant", "homer", "triceratops", "bunny00", "armadillo", "femur",
                  "mannequin-devil", "knot1", "knot2", "eight", "fandisk", "joint", "mushroom",
                  "mesh_with_border", "anchor", "rotor", "elk", "hand", "head", "lion-head", "man"]


def bbox_diagonal(path):
    with open(path) as f:
        words = f.read().split()
    i = 1 if words[0].endswith("OFF") else 0
    nv = int(words[i])
    i += 3
    lo = [float("inf")] * 3
    hi = [-float("inf")] * 3
    for v in range(nv):
        for k in range(3):
            x = float(words[i + 3 * v + k])
            lo[k] = min(lo[k], x)
            hi[k] = max(hi[k], x)
    return sum((h - l) ** 2 for l, h in zip(lo, hi)) ** 0.5


def read_off(path):
    with open(path) as f:
        words = f.read().split()
    i = 1 if words[0].endswith("OFF") else 0
    nv, nf = int(words[i]), int(words[i + 1])
    i += 3
    points = [[float(words[i + 3 * v + k]) for k in range(3)] for v in range(nv)]
    i += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(words[i])
        faces.append([int(x) for x in words[i + 1:i + 1 + k]])
        i += 1 + k
    return points, faces


def add_noise(path, amplitude, seed):
    """moves every vertex of the OFF file `path` along its (area-weighted) normal by a uniform
    random amount in [-amplitude, amplitude] times the mean edge length; rewrites the file"""
    points, faces = read_off(path)
    normal = [[0., 0., 0.] for _ in points]
    edge_sum, edges = 0., 0
    for f in faces:
        a, b, c = (points[v] for v in f[:3])
        u = [b[k] - a[k] for k in range(3)]
        w = [c[k] - a[k] for k in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        for v in f:
            for k in range(3):
                normal[v][k] += n[k]
        for j in range(len(f)):
            p, q = points[f[j]], points[f[(j + 1) % len(f)]]
            edge_sum += sum((p[k] - q[k]) ** 2 for k in range(3)) ** 0.5
            edges += 1
    mean_edge = edge_sum / max(1, edges)
    rng = random.Random(seed)
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for p, n in zip(points, normal):
            length = sum(x * x for x in n) ** 0.5
            t = rng.uniform(-amplitude, amplitude) * mean_edge / length if length > 0. else 0.
            out.write("%.17g %.17g %.17g\n" % tuple(p[k] + t * n[k] for k in range(3)))
        for f in faces:
            out.write("%d %s\n" % (len(f), " ".join(str(v) for v in f)))


def run(program, mesh, fraction, alpha_c, workdir, extra=()):
    stats = os.path.join(workdir, "run.json")
    quads = os.path.join(workdir, "run_quads.off")
    for f in (stats, quads):
        if os.path.exists(f):
            os.remove(f)
    h = fraction * bbox_diagonal(mesh)
    cmd = [program, "--mesh", mesh, "--quads", quads, "--edge-length", "%.9g" % h, "--stats", stats, "--quiet",
           "--keep-invalid"]
    cmd += ["--symmetry", "auto"] if alpha_c > 0 else ["--alpha-c", "0"]
    cmd += list(extra)
    t = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.time() - t
    # 3: the quad mesh is not valid (kept with --keep-invalid, its stats say why)
    if p.returncode not in (0, 3) or not os.path.exists(stats):
        return {"error": (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1], "seconds": seconds}
    d = json.load(open(stats))
    d["seconds"] = seconds
    return d


def row(name, fraction, alpha_c, d):
    if "error" in d:
        return "| %s | %g%% | %s | error: %s |" % (name, 100 * fraction, alpha_c, d["error"])
    q = d["quads"]
    qual = q.get("quality", {})
    s = d["singularities"]
    sj = qual.get("scaled_jacobian", {})
    quad_time = sum(v for k, v in d["stages"].items() if k.startswith("quads "))
    relax = q.get("relaxation", {})
    return ("| %s | %g%% | %s | %s | %d | %d | %d | %s | %s | %s | %s | %s | %s -> %d | %s | %s | %s | %s -> %d | %.2f | %.1f |" % (
        name, 100 * fraction, alpha_c, "yes" if q["valid"] else "no", q["quads"], q["irregular_vertices"],
        q["flipped_triangles"], q.get("winding_defects", "-"), q.get("degenerate_triangles", "-"), q.get("holes_closed", "-"),
        q.get("boundary_loops", "?"), q.get("removed_doublets", "-"), relax.get("inverted_corners_before", "-"),
        qual.get("inverted_corners", -1),
        "%.3f" % sj["percentile_1"] if sj.get("percentile_1") is not None else "-",
        qual.get("edge_length", {}).get("collapsed", "-"),
        "yes" if qual.get("topology_matches") else "no", s.get("before_simplification", s["count"]), s["count"],
        quad_time, d["seconds"]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("program")
    ap.add_argument("data")
    ap.add_argument("--meshes", nargs="*", default=DEFAULT_MESHES)
    ap.add_argument("--fractions", nargs="*", type=float, default=[0.01, 0.02, 0.04])
    ap.add_argument("--alpha-c", nargs="*", type=float, default=[0.9, 0.0])
    ap.add_argument("--program-args", default="", help="more options for every run, e.g. '--curvature-sizing 0.5'")
    ap.add_argument("--noise", type=float, default=0.,
                    help="make every mesh a noisy scan of itself first (normal offsets up to this times the mean edge)")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="quad_sweep_")
    with tarfile.open(a.data) as t:
        for m in a.meshes:
            try:
                member = t.getmember("data/meshes/%s.off" % m)
            except KeyError:
                continue
            member.name = os.path.basename(member.name)
            t.extract(member, work)
            if a.noise > 0.:
                add_noise(os.path.join(work, member.name), a.noise, zlib.crc32(m.encode()))
    print("| mesh | h | alpha_c | valid | quads | irregular | folded triangles | winding defects | degenerate triangles "
          "| holes closed "
          "| boundary loops | doublets | inverted corners (relaxation) | SJ 1st pct | collapsed edges | topology "
          "| singularities "
          "| quad s | run s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    valid = total = 0
    for m in a.meshes:
        path = os.path.join(work, m + ".off")
        if not os.path.exists(path):
            continue
        for ac in a.alpha_c:
            for fr in a.fractions:
                d = run(a.program, path, fr, ac, work, a.program_args.split())
                total += 1
                valid += "error" not in d and d["quads"]["valid"]
                print(row(m, fr, ac, d), flush=True)
    print("\n%d of %d runs valid" % (valid, total))


if __name__ == "__main__":
    main()
