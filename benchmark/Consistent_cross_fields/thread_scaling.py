#!/usr/bin/env python3
"""Thread scaling of the command-line program (issue 14): the whole run of one mesh with a
self-map, as a user runs it, with --threads 1 (the baseline, measured in the same program
run) and --threads N for every N asked, the runs interleaved so that a disturbance of the
machine hits all counts alike. Prints one Markdown table row per thread count: the medians
of the whole run and of the design's stages (from the --stats JSON), the ratio of the whole
run and of the solve to the baseline, the CG iterations, and whether the field file is
byte-identical to the baseline's (the full-basis products do not depend on the thread count).

    python3 benchmark/Consistent_cross_fields/thread_scaling.py build/consistent_cross_fields \\
        MESH.off [--threads 1 2] [--runs 3] [--program-args "--basis 100"]

Not a test: it takes about a minute at 50k vertices."""
import argparse, filecmp, json, os, shlex, statistics, subprocess, sys, tempfile


def run(program, mesh, threads, extra, workdir, tag):
    stats = os.path.join(workdir, "stats_%s.json" % tag)
    field = os.path.join(workdir, "field_%s.txt" % tag)
    cmd = [program, "--mesh", mesh, "--symmetry", "auto", "--field", field, "--stats", stats, "--quiet",
           "--threads", str(threads)] + extra
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("thread_scaling: %s failed (exit %d): %s" % (" ".join(cmd), p.returncode, p.stderr.strip()))
    with open(stats) as f:
        return json.load(f), field


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("program")
    ap.add_argument("mesh")
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--program-args", default="")
    a = ap.parse_args()
    if a.runs < 1 or any(t < 1 for t in a.threads):
        sys.exit("thread_scaling: --runs and --threads must be positive")
    counts = [1] + [t for t in a.threads if t != 1]
    extra = shlex.split(a.program_args)
    stages = ["map", "eigenbasis", "consistency", "solve", "symmetry error"]
    with tempfile.TemporaryDirectory() as work:
        results = {t: [] for t in counts}
        fields = {}
        for r in range(a.runs):
            for t in counts:
                stats, field = run(a.program, a.mesh, t, extra, work, "%d_%d" % (t, r))
                results[t].append(stats)
                fields.setdefault(t, field)
        med = lambda t, f: statistics.median(f(s) for s in results[t])
        base_total = med(1, lambda s: s["total_seconds"])
        base_solve = med(1, lambda s: s["stages"]["solve"])
        first = results[1][0]
        print("%s: %d vertices, %d faces, %d runs per count (medians)\n" %
              (os.path.basename(a.mesh), first["vertices"], first["faces"], a.runs))
        print("| threads | whole run s | / 1 thread | " + " | ".join("%s s" % s for s in stages) +
              " | solve / 1 thread | CG iterations | field as with 1 thread |")
        print("|---:|---:|---:|" + "---:|" * len(stages) + "---:|---:|---|")
        for t in counts:
            total = med(t, lambda s: s["total_seconds"])
            cells = ["%.3f" % med(t, lambda s, st=st: s["stages"].get(st, 0.)) for st in stages]
            solve = med(t, lambda s: s["stages"]["solve"])
            iterations = med(t, lambda s: s["solver"]["iterations"])
            same = "yes" if filecmp.cmp(fields[1], fields[t], shallow=False) else "no"
            print("| %d | %.3f | %.2f | %s | %.2f | %g | %s |" %
                  (t, total, total / base_total, " | ".join(cells), solve / base_solve, iterations, same))


if __name__ == "__main__":
    main()
