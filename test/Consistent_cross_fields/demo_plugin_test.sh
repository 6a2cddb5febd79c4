#!/usr/bin/env bash
# Copyright (c) 2026 The Consistent_cross_fields authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The test of the Polyhedron demo plugin (CMake option CGAL_CONSISTENT_CROSS_FIELDS_BUILD_DEMO_PLUGIN):
# starts CGAL's Polyhedron demo in a real window under Xvfb (Mesa's software OpenGL), loads a
# mesh (the plugins' mesh loader), and runs a Qt Script that drives the plugin: design the
# symmetric cross field (best mirror plane), screenshot, quadrangulate, screenshot, report.
# Then it checks what can go wrong:
#   - the script ran to its end and both actions succeeded;
#   - the field: one cross displayed per face, singularities displayed, and on a closed
#     mesh the indices sum to the Euler characteristic (Poincare-Hopf);
#   - the quad mesh item: faces, and only quads;
#   - the screenshots: PNG files that are not blank (many distinct colours, little
#     background), and the field's shows the colours of its singularities (spheres of the
#     indices +1/4 blue, -1/4 red, ...).
#
# usage: demo_plugin_test.sh POLYHEDRON_3 MESH.off SCRATCH_DIR [VIEW_X VIEW_Y VIEW_Z [ZOOM]]
#   POLYHEDRON_3   the demo program (<build>/polyhedron_demo/Polyhedron_3)
#   MESH.off       a closed or open triangle mesh (e.g. <build>/test_data/mushroom.off)
#   SCRATCH_DIR    where the script, the screenshots (demo_field.png, demo_quads.png),
#                  the plugin's report.json and the demo's log go (emptied first)
#   VIEW_*, ZOOM   the viewing direction of the screenshots and the zoom (default 0.3 -1 -0.6 1.3)
set -euo pipefail

if [ $# -lt 3 ]; then
  echo "usage: $0 POLYHEDRON_3 MESH.off SCRATCH_DIR [VIEW_X VIEW_Y VIEW_Z [ZOOM]]" >&2
  exit 2
fi
demo=$(readlink -f "$1")
mesh=$(readlink -f "$2")
out=$3
view="${4:-0.3}, ${5:--1}, ${6:--0.6}, ${7:-1.3}"
for f in "$demo" "$mesh"; do
  [ -e "$f" ] || { echo "demo_plugin_test: $f does not exist" >&2; exit 1; }
done
command -v xvfb-run > /dev/null || { echo "demo_plugin_test: xvfb-run is missing (Debian: xvfb)" >&2; exit 1; }
rm -rf "$out"
mkdir -p "$out/config"
out=$(readlink -f "$out")

cat > "$out/test.js" <<EOF
// written by demo_plugin_test.sh
var out = "$out";
var status = "failed";
var p = null;
try {
  p = consistent_cross_fields_plugin; // the plugin, if the demo loaded it
  p.setMap("auto");
  if(!p.designCrossField()) throw "the design did not start: " + p.lastError();
  if(!p.waitForJob(400)) throw "the design failed: " + p.lastError();
  p.setView($view);
  if(!p.saveScreenshot(out + "/demo_field.png", 960, 720)) throw "no screenshot of the field";
  p.showDock(); // what the menu entry does
  p.saveWindowPicture(out + "/demo_window.png"); // the whole window, dock widget included
  if(!p.quadrangulate()) throw "the quadrangulation did not start: " + p.lastError();
  if(!p.waitForJob(400)) throw "the quadrangulation failed: " + p.lastError();
  if(!p.saveScreenshot(out + "/demo_quads.png", 960, 720)) throw "no screenshot of the quad mesh";
  status = "ok";
} catch(e) {
  status = "failed: " + e;
  print("demo_plugin_test.js: " + e);
}
try {
  p.writeReport(out + "/report.json", status);
} catch(e) {
  print("demo_plugin_test.js: no report: " + e);
}
main_window.quit(); // whatever happened: the demo must not wait for a user
EOF

# a fresh configuration (the demo keeps window state and settings there), software OpenGL
status=0
(
  cd "$out"
  export XDG_CONFIG_HOME="$out/config" LIBGL_ALWAYS_SOFTWARE=1 QT_QPA_PLATFORM=xcb
  timeout 300 xvfb-run -a -s "-screen 0 1600x1200x24" "$demo" "$mesh" "$out/test.js"
) > "$out/demo.log" 2>&1 || status=$?
if [ "$status" -ne 0 ]; then
  echo "demo_plugin_test: the demo ended with status $status (124: it did not end within 300 s); its log:" >&2
  tail -40 "$out/demo.log" >&2
  exit 1
fi
if ! grep -q '"note": "ok"' "$out/report.json" 2> /dev/null; then
  echo "demo_plugin_test: the script did not succeed; the demo's log:" >&2
  tail -40 "$out/demo.log" >&2
  [ -f "$out/report.json" ] && cat "$out/report.json" >&2
  exit 1
fi

python3 - "$out" <<'EOF'
import json, os, struct, sys, zlib

out = sys.argv[1]
failures = []
def check(condition, message):
    print(("ok:     " if condition else "FAILED: ") + message)
    if not condition:
        failures.append(message)

def read_png(path):
    """The pixels of an 8-bit RGB or RGBA non-interlaced PNG (what Qt writes), as (w, h, rows)."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG file")
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    if depth != 8 or colour not in (2, 6) or interlace != 0:
        raise ValueError("unsupported PNG (depth %d, colour type %d, interlace %d)" % (depth, colour, interlace))
    n = 3 if colour == 2 else 4
    raw, stride, rows, prev = zlib.decompress(idat), w * n, [], bytearray(w * n)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - n] if i >= n else 0
            b, c = prev[i], (prev[i - n] if i >= n else 0)
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * n:x * n + 3]) for x in range(w)])
        prev = line
    return w, h, rows

def picture_stats(path):
    w, h, rows = read_png(path)
    pixels = [p for r in rows for p in r]
    background = max(set(pixels[:w]), key=pixels[:w].count)  # the commonest colour of the top row
    return w, h, pixels, background

report = json.load(open(os.path.join(out, "report.json")))
design, quads = report["design"], report["quads"]
check(design is not None and len(design["fields"]) == 1, "the plugin reported one designed field")
f = design["fields"][0]
check(f["displayed_crosses"] == f["faces"], "one cross displayed per face (%d faces)" % f["faces"])
check(f["singularities"] > 0 and f["displayed_singularities"] == f["singularities"],
      "%d singularities, all displayed" % f["singularities"])
check(sum(f["by_index"].values()) == f["singularities"], "the singularities by index add up")
if f["boundary_vertices"] == 0:
    check(abs(f["index_sum"] - f["euler_characteristic"]) < 1e-9,
          "Poincare-Hopf: the indices sum to %g, the Euler characteristic is %d" % (f["index_sum"], f["euler_characteristic"]))
check(quads is not None and quads["faces"] > 100, "the quad mesh item has %d faces" % (quads or {}).get("faces", 0))
check(quads["non_quad_faces"] == 0, "the quad mesh item has only quads (%d other faces)" % quads["non_quad_faces"])
check(quads.get("layout") in ("mirror", "independent"),
      "the symmetric design's quads say their layout (%s)" % quads.get("layout"))
if quads["valid"]:
    check(quads["euler_characteristic"] == f["euler_characteristic"],
          "the valid quad mesh has the Euler characteristic of the input (%d)" % quads["euler_characteristic"])
else:
    print("note:   the quad mesh is not valid: " + quads["message"])

colours = {0.25: ("blue", lambda r, g, b: b > 90 and b > 1.6 * max(r, g)),
           -0.25: ("red", lambda r, g, b: r > 90 and r > 1.6 * max(g, b)),
           0.5: ("green", lambda r, g, b: g > 80 and g > 1.6 * max(r, b)),
           -0.5: ("orange", lambda r, g, b: r > 120 and 0.35 * r < g < 0.8 * r and b < 0.3 * r)}
for name in ("demo_field.png", "demo_quads.png"):
    path = os.path.join(out, name)
    check(os.path.isfile(path) and os.path.getsize(path) > 0, name + " exists")
    w, h, pixels, background = picture_stats(path)
    distinct = len(set(pixels))
    covered = sum(p != background for p in pixels) / float(len(pixels))
    check(distinct >= 300, "%s (%dx%d, %d KB) has %d distinct colours" % (name, w, h, os.path.getsize(path) // 1024, distinct))
    check(0.02 < covered < 0.98, "%s: the scene covers %.0f%% of the picture" % (name, 100 * covered))
    if name == "demo_field.png":
        for index, count in f["by_index"].items():
            if float(index) in colours and count >= 2:
                colour, test = colours[float(index)]
                seen = sum(1 for p in pixels if test(*p))
                check(seen >= 10, "%s shows the %s spheres of the %d singularities of index %s (%d pixels)"
                      % (name, colour, count, index, seen))
    else:
        dark = sum(1 for p in pixels if max(p) < 90)
        check(dark > 0.005 * len(pixels), "%s shows the edges of the quads (%d dark pixels)" % (name, dark))
sys.exit(1 if failures else 0)
EOF
