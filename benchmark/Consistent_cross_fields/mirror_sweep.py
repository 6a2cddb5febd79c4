#!/usr/bin/env python3
"""The consistency sweep of issue 13: mirror-symmetric meshes of libcgal-demo's data, as they
are and with the faces on one side of their mirror plane remeshed finer or coarser (a symmetric
surface with a non-symmetric triangulation, as in the paper's Fig. 9), each quadrangulated
three ways through the command-line program with --symmetry auto:

  mirror       --quad-layout mirror: one half's quads and their mirror image
  independent  --quad-layout independent: the quads of the whole symmetric field (alpha_c 0.9)
  alpha_c = 0  --alpha-c 0: the quads of the field designed without the map

Prints one Markdown table row per run: validity, quads, irregular vertices, and the quad
consistency of SPEC 6 under the mirror (the share of quad vertices whose mirror image lies
within 0.1 local edge of a quad vertex, the median of that distance, the share of irregular
vertices matched by valence).

    python3 benchmark/Consistent_cross_fields/mirror_sweep.py build/consistent_cross_fields \\
        build/benchmark/Consistent_cross_fields/remesh_one_side /usr/share/doc/libcgal-dev/data.tar.gz \\
        [--meshes cow homer ...] [--factors 1 0.7 1.5] [--fraction 0.02]

Not a test: it takes minutes."""
import argparse, json, os, subprocess, sys, tarfile, tempfile, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from quad_sweep import bbox_diagonal  # noqa: E402  (the same script directory)

DEFAULT_MESHES = ["cow", "homer", "camel", "triceratops", "head", "eight", "rotor", "mushroom", "ellipsoid"]
LAYOUTS = [("mirror", ["--quad-layout", "mirror"]), ("independent", ["--quad-layout", "independent"]),
           ("alpha_c = 0", ["--alpha-c", "0"])]


def run(program, mesh, h, layout_args, workdir):
    stats = os.path.join(workdir, "run.json")
    quads = os.path.join(workdir, "run_quads.off")
    for f in (stats, quads):
        if os.path.exists(f):
            os.remove(f)
    cmd = [program, "--mesh", mesh, "--symmetry", "auto", "--quads", quads, "--edge-length", "%.9g" % h,
           "--stats", stats, "--quiet", "--keep-invalid"] + layout_args
    t = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.time() - t
    if p.returncode not in (0, 3) or not os.path.exists(stats):
        return {"error": (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]}
    d = json.load(open(stats))
    d["seconds"] = seconds
    return d


def row(name, variant, layout, d):
    if "error" in d:
        return "| %s | %s | %s | error: %s |" % (name, variant, layout, d["error"])
    q = d["quads"]
    c = q.get("consistency", {})
    kept = q.get("layout", "?")
    return "| %s | %s | %s | %s | %s | %d | %d | %.1f%% | %.3f | %.1f%% (%d) | %.1f |" % (
        name, variant, layout, kept, "yes" if q["valid"] else "no", q["quads"], q["irregular_vertices"],
        100 * c.get("landed_share", 0), c.get("median_distance", float("nan")),
        100 * c.get("matched_irregular_share", 0), c.get("irregular_vertices", 0), d["seconds"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("program")
    ap.add_argument("remesher")
    ap.add_argument("data")
    ap.add_argument("--meshes", nargs="*", default=DEFAULT_MESHES)
    ap.add_argument("--factors", nargs="*", type=float, default=[1.0, 0.7, 1.5],
                    help="1: the mesh as it is; otherwise one side remeshed at that times the mean edge")
    ap.add_argument("--fraction", type=float, default=0.02, help="edge length of the quads / bounding-box diagonal")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        with tarfile.open(a.data) as tar:
            members = [m for m in tar.getmembers() if os.path.basename(m.name)[:-4] in a.meshes and m.name.endswith(".off")]
            for m in members:
                m.name = os.path.basename(m.name)
                tar.extract(m, tmp)
        print("| mesh | triangulation | layout asked | layout kept | valid | quads | irregular | landed (0.1 edge) "
              "| median distance | irregular matched | run s |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        for name in a.meshes:
            path = os.path.join(tmp, name + ".off")
            if not os.path.exists(path):
                print("| %s | missing from the data |" % name)
                continue
            h = a.fraction * bbox_diagonal(path)  # the same quads for every variant
            for factor in a.factors:
                mesh, variant = path, "as is"
                if factor != 1.0:
                    mesh = os.path.join(tmp, "%s_%g.off" % (name, factor))
                    variant = "one side at %g edge" % factor
                    p = subprocess.run([a.remesher, path, mesh, "%g" % factor], capture_output=True, text=True)
                    if p.returncode != 0:
                        print("| %s | %s | remeshing failed: %s |" % (name, variant, p.stderr.strip()))
                        continue
                for layout, args in LAYOUTS:
                    print(row(name, variant, layout, run(a.program, mesh, h, args, tmp)), flush=True)


if __name__ == "__main__":
    main()
