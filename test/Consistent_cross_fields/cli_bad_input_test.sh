#!/usr/bin/env bash
# Copyright (c) 2026 The Consistent_cross_fields authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Bad input of the command-line program (SPEC 8): every bad input must end with a message
# on stderr that names the file and line or the option, a non-zero exit status, and no
# output file written or overwritten. Also good runs that must write their outputs, among
# them the quad meshes (--quads, --quads2) of a generated icosphere.
#
# usage: cli_bad_input_test.sh PATH/TO/consistent_cross_fields SCRATCH_DIRECTORY [DATA_DIRECTORY]
# (with the test data directory, also a real mesh whose quads cannot keep its genus)

set -u

if [ $# -ne 2 ] && [ $# -ne 3 ]; then
  echo "usage: $0 EXECUTABLE SCRATCH_DIRECTORY [DATA_DIRECTORY]" >&2
  exit 2
fi
DATA=${3:-}
EXE=$1
if [ ! -x "$EXE" ]; then
  echo "$0: $EXE is not an executable" >&2
  exit 2
fi
mkdir -p "$2" || exit 2
W="$(cd "$2" && pwd)/cli_bad_input_test"
rm -rf "$W"
mkdir -p "$W/in" "$W/out" || exit 2
IN="$W/in"
OUT="$W/out"

passed=0
failed=0
pass() { passed=$((passed + 1)); echo "PASS: $1"; }
fail() { failed=$((failed + 1)); echo "FAIL: $1"; shift; for l in "$@"; do echo "      $l"; done; }

# ---------------------------------------------------------------------------------------
# input files

# octahedron: header on line 1, counts on line 2, vertex i on line 3+i, face j on line 9+j
cat > "$IN/oct.off" <<'EOF'
OFF
6 8 12
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
3 0 2 4
3 2 1 4
3 1 3 4
3 3 0 4
3 2 0 5
3 1 2 5
3 3 1 5
3 0 3 5
EOF

cat > "$IN/tet.off" <<'EOF'
OFF
4 4 6
0 0 0
1 0 0
0 1 0
0 0 1
3 0 2 1
3 0 1 3
3 1 2 3
3 0 3 2
EOF

# NaN in vertex 3 (line 6), inf in vertex 4 (line 7)
sed '6s/.*/nan 0 0/' "$IN/oct.off" > "$IN/nan.off"
sed '7s/.*/0 0 inf/' "$IN/oct.off" > "$IN/inf.off"

# a pyramid whose base, face 4 on line 12, is a quad
cat > "$IN/quad.off" <<'EOF'
OFF
5 5 8
0 0 0
1 0 0
1 1 0
0 1 0
0.5 0.5 1
3 0 1 4
3 1 2 4
3 2 3 4
3 3 0 4
4 0 3 2 1
EOF

# three triangles sharing the edge (0, 1)
cat > "$IN/nonmanifold.off" <<'EOF'
OFF
5 3 7
0 0 0
1 0 0
0 1 0
0 -1 0
0 0 1
3 0 1 2
3 1 0 3
3 0 1 4
EOF

# the octahedron with one face turned over: every edge has two faces, one of them is
# traversed twice in the same direction
sed '9s/.*/3 4 2 0/' "$IN/oct.off" > "$IN/flipped.off"

# the octahedron with vertex 2 (line 5) moved onto vertex 0: the edge (0, 2) has zero length
sed '5s/^0 1 0$/1 0 0/' "$IN/oct.off" > "$IN/coincident.off"

# two tetrahedra that touch at one vertex (0): every edge is fine, vertex 0 has two fans
cat > "$IN/bowtie.off" <<'EOF'
OFF
7 8 0
0 0 0
1 0 0
0 1 0
0 0 1
-1 0 0
0 -1 0
0 0 -1
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
3 0 5 4
3 0 4 6
3 0 6 5
3 4 5 6
EOF

# a good mesh in a format the program does not read
cp "$IN/oct.off" "$IN/oct.xyz"

# a directory posing as a mesh file: exists, cannot be read
mkdir -p "$IN/directory.off"

# maps on the octahedron (6 vertices, 8 faces)
printf '0\n1\n2\n3\n4\n5\n' > "$IN/identity.map"
printf '1\n0\n2\n3\n4\n5\n\n\n' > "$IN/mirror_x.map" # trailing blank lines are fine
printf '0 0.2 0.3 0.5\n1\n2\n3\n4\n5\n' > "$IN/face_form.map"
printf '0\n1\n2\n3\n4\n' > "$IN/short.map"
printf '0\n1\n2\n3\n4\n5\n6\n' > "$IN/long.map"
printf '0\n1\n6\n3\n4\n5\n' > "$IN/vertex_range.map"
printf '0\n8 0.2 0.3 0.5\n2\n3\n4\n5\n' > "$IN/face_range.map"
printf '0\n1\n2\n0 0.2 0.2 0.2\n4\n5\n' > "$IN/weight_sum.map"
printf '0\n1\n2\n3\n0 1.5 -0.5 0\n5\n' > "$IN/negative_weight.map"
printf '0\n1\n2\n3\n4\n0 nan 0.5 0.5\n' > "$IN/nan_weight.map"
printf '0\n1 2\n2\n3\n4\n5\n' > "$IN/two_fields.map"
printf '0\n1\n2.5\n3\n4\n5\n' > "$IN/non_integer.map"
printf '0\n1\n2\nthree\n4\n5\n' > "$IN/non_numeric.map"

# maps between the octahedron and the tetrahedron
printf '0\n1\n2\n3\n0\n1\n' > "$IN/oct_to_tet.map"
printf '0\n1\n2\n3\n' > "$IN/tet_to_oct.map"
printf '0\n1\n2\n3\n4\n1\n' > "$IN/oct_to_tet_range.map"
printf '0\n8 0.5 0.5 0\n2\n3\n' > "$IN/tet_to_oct_face.map"
# functional maps on the octahedron (bases of 2 functions)
printf 'functional_map six 2 6 2\n' > "$IN/bad_header.fmap"
printf 'functional_map 5 2 6 2\n' > "$IN/counts.fmap"
printf 'functional_map 6 2 6 2\n1 0\n0\n' > "$IN/short_row.fmap"
printf 'functional_map 6 2 6 2\nnan 0\n0 1\n' > "$IN/nan.fmap"
{ printf 'functional_map 6 2 6 2\n1 0\n0 1\n0 1\n'; for i in 1 2 3 4 5 6; do echo "1 0"; done
  printf '0 1\n'; for i in 1 2 3 4 5 6; do echo "1 0"; done; } > "$IN/not_orthonormal.fmap"

# a closed genus-0 mesh with the three mirror planes x = 0, y = 0, z = 0: the icosahedron
# subdivided twice, on the unit sphere (162 vertices, 320 faces)
python3 - > "$IN/ico2.off" <<'EOF'
import math
t = (1 + 5 ** 0.5) / 2
V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
     (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
     (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
     (6, 2, 10), (8, 6, 7), (9, 8, 1)]
def unit(p):
    n = math.sqrt(sum(x * x for x in p))
    return tuple(x / n for x in p)
V = [unit(v) for v in V]
for _ in range(2):
    mid = {}
    def m(a, b):
        k = (min(a, b), max(a, b))
        if k not in mid:
            V.append(unit([(V[a][i] + V[b][i]) / 2 for i in range(3)]))
            mid[k] = len(V) - 1
        return mid[k]
    G = []
    for a, b, c in F:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        G += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    F = G
print("OFF")
print(len(V), len(F), 0)
for v in V: print("%.17g %.17g %.17g" % v)
for f in F: print("3 %d %d %d" % f)
EOF
[ "$(wc -l < "$IN/ico2.off")" -eq 484 ] || { echo "$0: could not generate ico2.off (python3?)" >&2; exit 2; }

PRE_CONTENT="pre-existing output, must stay byte-identical"
# two pre-existing files: pre.field (given to every run as --field) and pre_quads.obj (given
# as --quads by the runs that say so); a failed run must leave both byte-identical
reset_outputs() {
  rm -rf "$OUT"
  mkdir -p "$OUT"
  printf '%s\n' "$PRE_CONTENT" > "$OUT/pre.field"
  cp "$OUT/pre.field" "$W/pre.field.reference"
  printf '# %s\n' "$PRE_CONTENT" > "$OUT/pre_quads.obj"
  cp "$OUT/pre_quads.obj" "$W/pre_quads.obj.reference"
}

# run_bad NAME "SUBSTRING1|SUBSTRING2|..." ARGS...
# Runs the program with ARGS plus --field (pre-existing) --singularities --stats (new).
run_bad() {
  local name=$1 expected=$2
  shift 2
  reset_outputs
  "$EXE" "$@" --field "$OUT/pre.field" --singularities "$OUT/new.sing" --stats "$OUT/new.json" \
    > "$W/stdout" 2> "$W/stderr"
  local status=$?
  BAD_STATUS=$status
  local problems=()
  [ $status -ne 0 ] || problems+=("exit status is 0")
  grep -q '^consistent_cross_fields: error: ' "$W/stderr" ||
    problems+=("stderr does not start with 'consistent_cross_fields: error: '")
  local IFS='|'
  for s in $expected; do
    grep -qF -- "$s" "$W/stderr" || problems+=("stderr does not contain '$s'")
  done
  unset IFS
  cmp -s "$OUT/pre.field" "$W/pre.field.reference" || problems+=("the pre-existing --field file changed")
  cmp -s "$OUT/pre_quads.obj" "$W/pre_quads.obj.reference" || problems+=("the pre-existing quad mesh file changed")
  [ ! -e "$OUT/new.sing" ] || problems+=("a --singularities file was written")
  [ ! -e "$OUT/new.json" ] || problems+=("a --stats file was written")
  local extra
  extra=$(ls -A "$OUT" | grep -v -e '^pre\.field$' -e '^pre_quads\.obj$')
  [ -z "$extra" ] || problems+=("stray files in the output directory: $extra")
  if [ ${#problems[@]} -eq 0 ]; then
    pass "$name (exit $status)"
  else
    fail "$name" "${problems[@]}" "command: $EXE $*" "stderr: $(cat "$W/stderr")"
  fi
}

OCT="$IN/oct.off"
TET="$IN/tet.off"

# ---------------------------------------------------------------------------------------
# bad meshes
run_bad "missing mesh file" "missing.off|No such file" --mesh "$IN/missing.off" --symmetry x
run_bad "unreadable mesh file (a directory)" "directory.off" --mesh "$IN/directory.off" --symmetry x
run_bad "non-triangle face" "quad.off|line 12|face 4" --mesh "$IN/quad.off" --symmetry x
run_bad "non-manifold mesh" "nonmanifold.off|non-manifold|edge (0, 1)" --mesh "$IN/nonmanifold.off" --symmetry x
run_bad "inconsistently oriented mesh" "flipped.off|inconsistent orientation" --mesh "$IN/flipped.off" --symmetry x
run_bad "non-manifold vertex" "bowtie.off|vertex 0 form 2 separate fans" --mesh "$IN/bowtie.off" --symmetry x
run_bad "coincident vertices joined by an edge" "coincident.off|cannot be used|vertices 0 and 2 of face 0 coincide" --mesh "$IN/coincident.off" --symmetry x
run_bad "NaN coordinate" "nan.off|line 6|vertex 3" --mesh "$IN/nan.off" --symmetry x
run_bad "inf coordinate" "inf.off|line 7|vertex 4" --mesh "$IN/inf.off" --symmetry x
run_bad "unsupported mesh format" "oct.xyz|format" --mesh "$IN/oct.xyz" --symmetry x

# bad maps
run_bad "missing map file" "missing.map" --mesh "$OCT" --self-map "$IN/missing.map"
run_bad "unreadable map file (a directory)" "directory.off" --mesh "$OCT" --self-map "$IN/directory.off"
run_bad "map with too few lines" "short.map|expected 6 lines|found 5" --mesh "$OCT" --self-map "$IN/short.map"
run_bad "map with too many lines" "long.map|expected 6 lines|found 7" --mesh "$OCT" --self-map "$IN/long.map"
run_bad "map vertex index out of range" "vertex_range.map|line 3|out of range" --mesh "$OCT" --self-map "$IN/vertex_range.map"
run_bad "map face index out of range" "face_range.map|line 2|face index 8|out of range" --mesh "$OCT" --self-map "$IN/face_range.map"
run_bad "map weights not summing to 1" "weight_sum.map|line 4|sum" --mesh "$OCT" --self-map "$IN/weight_sum.map"
run_bad "map negative weight" "negative_weight.map|line 5|negative" --mesh "$OCT" --self-map "$IN/negative_weight.map"
run_bad "map NaN weight" "nan_weight.map|line 6|NaN" --mesh "$OCT" --self-map "$IN/nan_weight.map"
run_bad "map line with 2 fields" "two_fields.map|line 2|2 fields" --mesh "$OCT" --self-map "$IN/two_fields.map"
run_bad "map non-integer index" "non_integer.map|line 3|not an integer" --mesh "$OCT" --self-map "$IN/non_integer.map"
run_bad "map non-numeric index" "non_numeric.map|line 4|not a number" --mesh "$OCT" --self-map "$IN/non_numeric.map"

# bad options
run_bad "alpha-c above 1" "--alpha-c|[0, 1]" --mesh "$OCT" --symmetry x --alpha-c 1.5
run_bad "alpha-c below 0" "--alpha-c|[0, 1]" --mesh "$OCT" --symmetry x --alpha-c -0.1
run_bad "alpha-l above 1" "--alpha-l|[0, 1]" --mesh "$OCT" --symmetry x --alpha-l 2
run_bad "alpha-l below 0" "--alpha-l|[0, 1]" --mesh "$OCT" --symmetry x --alpha-l -1e-9
run_bad "non-numeric alpha-c" "--alpha-c|not a number" --mesh "$OCT" --symmetry x --alpha-c abc
run_bad "non-numeric alpha-l" "--alpha-l|not a number" --mesh "$OCT" --symmetry x --alpha-l 0.5x
run_bad "NaN alpha-l" "--alpha-l" --mesh "$OCT" --symmetry x --alpha-l nan
run_bad "K larger than the mesh allows" "--basis|too large|at most 5" --mesh "$OCT" --symmetry x --basis 6
run_bad "bad --basis value" "--basis" --mesh "$OCT" --symmetry x --basis half
run_bad "bad --symmetry value" "--symmetry" --mesh "$OCT" --symmetry w
run_bad "no self-map" "--symmetry|--self-map|--alpha-c 0" --mesh "$OCT"
run_bad "both --symmetry and --self-map" "--symmetry|--self-map" --mesh "$OCT" --symmetry x --self-map "$IN/identity.map"
run_bad "missing --mesh" "--mesh" --symmetry x
run_bad "unknown option" "--frobnicate" --mesh "$OCT" --symmetry x --frobnicate
run_bad "option without value" "--alpha-c|missing value" --mesh "$OCT" --symmetry x --alpha-c
run_bad "bad --test-functions" "--test-functions" --mesh "$OCT" --symmetry x --test-functions 0
# the unit-length variant
run_bad "--unit-length-solver unknown" "--unit-length-solver|newton|lbfgs or least-squares" --mesh "$OCT" --symmetry x --unit-length --unit-length-solver newton
for v in 0 -3 2.5 abc; do
  run_bad "--unit-length-iterations $v" "--unit-length-iterations|$v" --mesh "$OCT" --symmetry x --unit-length --unit-length-iterations "$v"
done
run_bad "--unit-length-iterations without --unit-length" "--unit-length-iterations|give --unit-length" --mesh "$OCT" --symmetry x --unit-length-iterations 10
run_bad "--unit-length given twice" "--unit-length|more than once" --mesh "$OCT" --symmetry x --unit-length --unit-length
run_bad "--unit-length takes no value" "--unit-length|no value" --mesh "$OCT" --symmetry x --unit-length=1
run_bad "least squares in a reduced basis" "least-squares|full basis" --mesh "$OCT" --symmetry x --basis 3 --unit-length --unit-length-solver least-squares
# the threads of the solve
for v in -1 2.5 many 2000; do
  run_bad "--threads $v" "--threads|$v" --mesh "$OCT" --symmetry x --threads "$v"
done
# quad meshes
run_bad "--quads with an unsupported format" "--quads|new.ply|.obj or .off" --mesh "$OCT" --symmetry x --quads "$OUT/new.ply"
run_bad "--quads without an extension" "--quads|new_quads" --mesh "$OCT" --symmetry x --quads "$OUT/new_quads"
run_bad "--quads2 with an unsupported format" "--quads2|new.stl" --mesh "$OCT" --mesh2 "$TET" --map12 "$IN/oct_to_tet.map" --quads2 "$OUT/new.stl"
for v in 0 -1 -0.5 nan abc inf 1e999 2x; do
  run_bad "--edge-length $v" "--edge-length|$v" --mesh "$OCT" --symmetry x --quads "$OUT/new.obj" --edge-length "$v"
done
run_bad "--edge-length without --quads" "--edge-length|--quads" --mesh "$OCT" --symmetry x --edge-length 0.1
for v in -1 -0.5 nan abc inf 1e999 2x; do
  run_bad "--curvature-sizing $v" "--curvature-sizing|$v" --mesh "$OCT" --symmetry x --quads "$OUT/new.obj" --curvature-sizing "$v"
done
for v in -1 1.5 x 101; do
  run_bad "--repair-rounds $v" "--repair-rounds|$v" --mesh "$OCT" --symmetry x --quads "$OUT/new.obj" --repair-rounds "$v"
done
for v in -1 180 200 nan abc inf 1e999 2x; do
  run_bad "--feature-angle $v" "--feature-angle|$v" --mesh "$OCT" --symmetry x --quads "$OUT/new.obj" --feature-angle "$v"
done
run_bad "--feature-angle without --quads" "--feature-angle|--quads" --mesh "$OCT" --symmetry x --feature-angle 60
run_bad "--repair-rounds without --quads" "--repair-rounds|--quads" --mesh "$OCT" --symmetry x --repair-rounds 2
for v in -1 1.5 x 11; do
  run_bad "--refinement-rounds $v" "--refinement-rounds|$v" --mesh "$OCT" --symmetry x --quads "$OUT/new.obj" --refinement-rounds "$v"
done
run_bad "--refinement-rounds without --quads" "--refinement-rounds|--quads" --mesh "$OCT" --symmetry x --refinement-rounds 2
run_bad "--curvature-sizing without --quads" "--curvature-sizing|--quads" --mesh "$OCT" --symmetry x --curvature-sizing 1
run_bad "--edge-length so small the quad mesh would be huge" "--edge-length|oct.off|quads" --mesh "$OCT" --symmetry x --quads "$OUT/pre_quads.obj" --edge-length 1e-5
run_bad "--quads2 without --mesh2" "--quads2|--mesh2" --mesh "$OCT" --symmetry x --quads2 "$OUT/new2.obj"
run_bad "--quads and --quads2 on the same file" "--quads|--quads2|same file" --mesh "$OCT" --mesh2 "$TET" --map12 "$IN/oct_to_tet.map" --quads "$OUT/new.obj" --quads2 "$OUT/new.obj"
run_bad "--quads is an input file" "--quads|input file" --mesh "$IN/ico2.off" --alpha-c 0 --quads "$IN/ico2.off"
run_bad "bad map with a pre-existing --quads file" "short.map|expected 6 lines" --mesh "$OCT" --self-map "$IN/short.map" --quads "$OUT/pre_quads.obj"
run_bad "bad map12 with pre-existing --quads and a new --quads2" "oct_to_tet_range.map|line 5" --mesh "$OCT" --mesh2 "$TET" --map12 "$IN/oct_to_tet_range.map" --quads "$OUT/pre_quads.obj" --quads2 "$OUT/new2.off"
# pairs: the octahedron (6 vertices) and the tetrahedron (4 vertices, 4 faces)
for opt in --map12 --map21 --field2 --singularities2; do
  run_bad "$opt without --mesh2" "$opt|--mesh2" --mesh "$OCT" --symmetry x "$opt" "$IN/identity.map"
done
run_bad "pair without a map" "--map12|--map21" --mesh "$OCT" --mesh2 "$TET"
run_bad "pair with --symmetry" "--symmetry|--mesh2" --mesh "$OCT" --mesh2 "$TET" --symmetry x --map12 "$IN/oct_to_tet.map"
run_bad "pair with --self-map" "--self-map|--mesh2" --mesh "$OCT" --mesh2 "$TET" --self-map "$IN/identity.map" --map12 "$IN/oct_to_tet.map"
run_bad "map12 with the line count of mesh 2" "tet_to_oct.map|expected 6 lines|found 4" --mesh "$OCT" --mesh2 "$TET" --map12 "$IN/tet_to_oct.map"
run_bad "map12 vertex out of range of mesh 2" "oct_to_tet_range.map|line 5|out of range|has 4 vertices" --mesh "$OCT" --mesh2 "$TET" --map12 "$IN/oct_to_tet_range.map"
run_bad "map21 face out of range of mesh 1" "tet_to_oct_face.map|line 2|face index 8" --mesh "$OCT" --mesh2 "$TET" --map21 "$IN/tet_to_oct_face.map"
run_bad "K larger than mesh 2 allows" "--basis 4|too large|tet.off|at most 3" --mesh "$OCT" --mesh2 "$TET" --map12 "$IN/oct_to_tet.map" --basis 4
run_bad "functional map: bad header" "bad_header.fmap|line 1|functional_map" --mesh "$OCT" --self-map "$IN/bad_header.fmap"
run_bad "functional map: wrong vertex counts" "counts.fmap|line 1|6 and 6" --mesh "$OCT" --self-map "$IN/counts.fmap"
run_bad "functional map: short row" "short_row.fmap|line 3|2 finite numbers" --mesh "$OCT" --self-map "$IN/short_row.fmap"
run_bad "functional map: NaN" "nan.fmap|line 2|finite" --mesh "$OCT" --self-map "$IN/nan.fmap"
run_bad "functional map: basis of another mesh" "not_orthonormal.fmap|orthonormal" --mesh "$OCT" --self-map "$IN/not_orthonormal.fmap"
run_bad "functional map with --basis full" "--basis full|functional map" --mesh "$OCT" --self-map "$IN/not_orthonormal.fmap" --basis full
run_bad "functional and pointwise maps mixed" "--map12|--map21|functional" --mesh "$OCT" --mesh2 "$OCT" --map12 "$IN/identity.map" --map21 "$IN/not_orthonormal.fmap"
# output paths that cannot be written: the run_bad helper gives its own outputs, so these
# two are checked by hand
reset_outputs
"$EXE" --mesh "$OCT" --symmetry x --field "$OUT/pre.field" --singularities "$OUT/no_such_dir/x.sing" \
  --stats "$OUT/new.json" > "$W/stdout" 2> "$W/stderr"
status=$?
if [ $status -ne 0 ] && grep -qF -- "--singularities" "$W/stderr" && grep -qF "no_such_dir" "$W/stderr" &&
   cmp -s "$OUT/pre.field" "$W/pre.field.reference" && [ ! -e "$OUT/new.json" ]; then
  pass "output directory missing (exit $status)"
else
  fail "output directory missing" "exit $status" "stderr: $(cat "$W/stderr")"
fi
reset_outputs
"$EXE" --mesh "$OCT" --symmetry x --field "$OUT" > "$W/stdout" 2> "$W/stderr"
status=$?
if [ $status -ne 0 ] && grep -qF -- "--field" "$W/stderr" && [ -d "$OUT" ]; then
  pass "output path is a directory (exit $status)"
else
  fail "output path is a directory" "exit $status" "stderr: $(cat "$W/stderr")"
fi

# ---------------------------------------------------------------------------------------
# good runs

# run_good NAME ARGS... : must succeed and write the three files, the field replacing the
# pre-existing file
run_good() {
  local name=$1
  shift
  reset_outputs
  "$EXE" "$@" --field "$OUT/pre.field" --singularities "$OUT/new.sing" --stats "$OUT/new.json" \
    > "$W/stdout" 2> "$W/stderr"
  local status=$?
  local problems=()
  [ $status -eq 0 ] || problems+=("exit status $status")
  local nf=8
  [ -f "$OUT/pre.field" ] && [ "$(wc -l < "$OUT/pre.field")" -eq $nf ] ||
    problems+=("the field file does not have $nf lines")
  if [ -f "$OUT/pre.field" ] &&
     ! awk 'NF != 3 { exit 1 } { n = sqrt($1*$1 + $2*$2 + $3*$3); if (n < 0.999 || n > 1.001) exit 1 }' "$OUT/pre.field"; then
    problems+=("the field file does not hold one unit vector 'x y z' per line")
  fi
  [ -f "$OUT/new.sing" ] || problems+=("no singularities file")
  if [ -f "$OUT/new.json" ]; then
    if python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$OUT/new.json" 2> "$W/json_err"; then
      local count
      count=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["singularities"]["count"])' "$OUT/new.json")
      [ "$(wc -l < "$OUT/new.sing")" -eq "$count" ] ||
        problems+=("the singularities file does not have $count lines")
      python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["vertices"]==6 and d["faces"]==8 and abs(d["singularities"]["index_sum"]-2)<1e-9' "$OUT/new.json" ||
        problems+=("wrong counts or index sum in the stats file")
    else
      problems+=("the stats file is not valid JSON: $(cat "$W/json_err")")
    fi
  else
    problems+=("no stats file")
  fi
  local extra
  extra=$(ls -A "$OUT" | grep -v -e '^pre\.field$' -e '^pre_quads\.obj$' -e '^new\.sing$' -e '^new\.json$')
  [ -z "$extra" ] || problems+=("stray files in the output directory: $extra")
  if [ ${#problems[@]} -eq 0 ]; then
    pass "$name"
  else
    fail "$name" "${problems[@]}" "command: $EXE $*" "stderr: $(cat "$W/stderr")"
  fi
}

run_good "good run: octahedron --symmetry x" --mesh "$OCT" --symmetry x
run_good "good run: octahedron --self-map (vertex form)" --mesh "$OCT" --self-map "$IN/mirror_x.map" --quiet
run_good "good run: octahedron --self-map (face form)" --mesh "$OCT" --self-map "$IN/face_form.map" --quiet
run_good "good run: octahedron --alpha-c 0 without a map" --mesh "$OCT" --alpha-c 0 --quiet
run_good "good run: octahedron --symmetry x --basis 3" --mesh "$OCT" --symmetry x --basis 3 --quiet
run_good "good run: octahedron --symmetry x --threads 1" --mesh "$OCT" --symmetry x --threads 1 --quiet
run_good "good run: octahedron --symmetry x --threads 0" --mesh "$OCT" --symmetry x --threads 0 --quiet
run_good "good run: octahedron --symmetry x --unit-length" --mesh "$OCT" --symmetry x --unit-length --quiet
run_good "good run: octahedron --unit-length, least squares" --mesh "$OCT" --symmetry x --unit-length --unit-length-solver least-squares --unit-length-iterations 50 --quiet
run_good "good run: octahedron pair --basis 3 --unit-length" --mesh "$OCT" --mesh2 "$OCT" --map12 "$IN/mirror_x.map" --basis 3 --unit-length --quiet
run_good "good run: octahedron and tetrahedron, map12 only" --mesh "$OCT" --mesh2 "$TET" --map12 "$IN/oct_to_tet.map" --quiet
run_good "good run: octahedron pair, both maps, basis 3" --mesh "$OCT" --mesh2 "$OCT" --map12 "$IN/mirror_x.map" --map21 "$IN/identity.map" --basis 3 --quiet
# the outputs of the second mesh
reset_outputs
"$EXE" --mesh "$OCT" --mesh2 "$TET" --map21 "$IN/tet_to_oct.map" --field2 "$OUT/b.field" --singularities2 "$OUT/b.sing" \
  --stats "$OUT/b.json" --quiet > "$W/stdout" 2> "$W/stderr"
status=$?
if [ $status -eq 0 ] && [ "$(wc -l < "$OUT/b.field")" -eq 4 ] &&
   python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["mesh2"]["vertices"]==4 and abs(d["mesh2"]["singularities"]["index_sum"]-2)<1e-9 and "derived" in d["map"]' "$OUT/b.json"; then
  pass "good run: --field2, --singularities2 and the stats of mesh 2"
else
  fail "good run: --field2, --singularities2 and the stats of mesh 2" "exit $status" "stderr: $(cat "$W/stderr")"
fi

# the quad meshes
# check_quads NAME STATUS FILE FORMAT(obj|off) STATS_JSON KEY: the run succeeded, the quad
# mesh file holds only quads, and the stats entry KEY ("quads" or "mesh2.quads") matches it
check_quads() {
  local name=$1 status=$2 file=$3 format=$4 json=$5 key=$6
  local problems=()
  [ "$status" -eq 0 ] || problems+=("exit status $status")
  if [ ! -f "$file" ]; then
    problems+=("no quad mesh file")
  else
    local counts
    if [ "$format" = obj ]; then
      # v lines, f lines, f lines without 4 indices, lines of another kind
      counts=$(awk '$1 == "v" { v++ } $1 == "f" { f++; if (NF != 5) bad++ }
                    $1 != "v" && $1 != "f" && $1 !~ /^#/ && NF > 0 { other++ }
                    END { print v + 0, f + 0, bad + 0, other + 0 }' "$file")
    else
      counts=$(awk 'NR == 1 { if ($1 != "OFF") other++; next } NR == 2 { nv = $1; nf = $2; next }
                    NR <= 2 + nv { if (NF == 3) v++; else other++; next }
                    NF > 0 { f++; if ($1 != 4 || NF != 5) bad++ }
                    END { if (v != nv || f != nf) other++; print v + 0, f + 0, bad + 0, other + 0 }' "$file")
    fi
    set -- $counts
    [ "$2" -gt 0 ] || problems+=("the quad mesh has no faces")
    [ "$3" -eq 0 ] || problems+=("$3 faces are not quads")
    [ "$4" -eq 0 ] || problems+=("$4 malformed lines")
    if [ -f "$json" ]; then
      python3 - "$json" "$key" "$1" "$2" <<'EOF' 2> "$W/json_err" || problems+=("stats: $(tail -1 "$W/json_err")")
import json, sys
d = json.load(open(sys.argv[1]))
for k in sys.argv[2].split("."):
    d = d[k]
v, f = int(sys.argv[3]), int(sys.argv[4])
assert d["quads"] == f and d["vertices"] == v, "counts %d %d against the file's %d %d" % (d["quads"], d["vertices"], f, v)
assert isinstance(d["valid"], bool) and isinstance(d["closed"], bool) and isinstance(d["message"], str)
assert d["edge_length"] > 0
for k in ("irregular_vertices", "flipped_triangles", "failed_traces", "dropped_faces", "singularities",
          "irregular_vertices_off_singularities", "singularities_without_irregular_vertex", "seam_mismatches",
          "euler_characteristic"):
    assert isinstance(d[k], int), k
assert d["valid"] == (d["message"] == ""), "valid and message disagree"
if d["valid"] and d["closed"]:
    assert d["euler_characteristic"] == 2, "a valid closed quad mesh of a sphere with Euler characteristic %d" % d["euler_characteristic"]
EOF
    else
      problems+=("no stats file")
    fi
  fi
  if [ ${#problems[@]} -eq 0 ]; then
    pass "$name"
  else
    fail "$name" "${problems[@]}" "stderr: $(cat "$W/stderr")"
  fi
}

ICO="$IN/ico2.off"
reset_outputs
"$EXE" --mesh "$ICO" --symmetry x --quads "$OUT/pre_quads.obj" --stats "$OUT/q.json" > "$W/stdout" 2> "$W/stderr"
status=$?
check_quads "good run: --quads (obj) of an icosphere, replacing a pre-existing file" $status "$OUT/pre_quads.obj" obj "$OUT/q.json" quads
if python3 -c '
import json, sys
def unique(pairs):
    keys = [k for k, _ in pairs]
    assert len(keys) == len(set(keys)), "a key written twice: %s" % keys
    return dict(pairs)
d = json.load(open(sys.argv[1]), object_pairs_hook=unique)
s = d["stages"]
assert "quads rounding" in s and "quads extraction" in s
' "$OUT/q.json" 2> "$W/py_err" && grep -qF "quadrangulating mesh 1" "$W/stderr"; then
  pass "good run: --quads stages in the stats, each once, and progress on stderr"
else
  fail "good run: --quads stages in the stats, each once, and progress on stderr" "$(cat "$W/py_err")" "stderr: $(cat "$W/stderr")"
fi
extra=$(ls -A "$OUT" | grep -v -e '^pre\.field$' -e '^pre_quads\.obj$' -e '^q\.json$')
if [ -z "$extra" ]; then pass "good run: --quads leaves no stray files"; else fail "good run: --quads leaves no stray files" "$extra"; fi

reset_outputs
"$EXE" --mesh "$ICO" --symmetry y --quads "$OUT/q.off" --edge-length 0.1 --stats "$OUT/q.json" --quiet > "$W/stdout" 2> "$W/stderr"
status=$?
check_quads "good run: --quads (off) with --edge-length" $status "$OUT/q.off" off "$OUT/q.json" quads
if python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["quads"]["edge_length"] == 0.1' "$OUT/q.json" 2> /dev/null; then
  pass "good run: --edge-length in the stats"
else
  fail "good run: --edge-length in the stats" "$(cat "$OUT/q.json" 2>&1)"
fi

reset_outputs
"$EXE" --mesh "$OCT" --mesh2 "$ICO" --alpha-c 0 --quads2 "$OUT/b_quads.obj" --stats "$OUT/q.json" --quiet > "$W/stdout" 2> "$W/stderr"
status=$?
check_quads "good run: --quads2 of the second mesh" $status "$OUT/b_quads.obj" obj "$OUT/q.json" mesh2.quads
if python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert "quads" not in d and "quads" not in d["mesh1"] and "quads2 extraction" in d["stages"]' "$OUT/q.json" 2> /dev/null; then
  pass "good run: --quads2 only: no quad stats for mesh 1"
else
  fail "good run: --quads2 only: no quad stats for mesh 1" "$(cat "$OUT/q.json" 2>&1)"
fi

# the layouts: mirrored (the default with --symmetry) and independent, both measured under the mirror
for layout in mirror independent; do
  reset_outputs
  "$EXE" --mesh "$ICO" --symmetry x --quad-layout $layout --quads "$OUT/q.obj" --stats "$OUT/q.json" --quiet > "$W/stdout" 2> "$W/stderr"
  status=$?
  check_quads "good run: --quad-layout $layout" $status "$OUT/q.obj" obj "$OUT/q.json" quads
  if python3 -c '
import json, sys
q = json.load(open(sys.argv[1]))["quads"]
assert q["layout"] == sys.argv[2], q["layout"]
c = q["consistency"]
assert 0 <= c["landed_share"] <= 1 and c["median_distance"] >= 0 and c["irregular_vertices"] >= 0
if sys.argv[2] == "mirror":
    # an exact symmetry: the mirror carries the quads onto themselves
    assert c["landed_share"] >= 0.95 and c["matched_irregular_share"] >= 0.95, c
    assert q["mirror"]["plane_vertices"] > 0 and q["mirror"]["largest_mirror_gap"] < 0.1, q["mirror"]
' "$OUT/q.json" $layout 2> "$W/py_err"; then
    pass "--quad-layout $layout: the layout and its consistency in the stats"
  else
    fail "--quad-layout $layout: the layout and its consistency in the stats" "$(cat "$W/py_err")"
  fi
done
# the icosphere stretched by 1.6 on the side x > 0: the second mesh of a pair below
python3 - "$ICO" "$IN/ico_lopsided.off" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
n = int(lines[1].split()[0])
for i in range(2, 2 + n):
    x, y, z = map(float, lines[i].split())
    lines[i] = "%.17g %.17g %.17g" % (1.6 * x if x > 0 else x, y, z)
open(sys.argv[2], "w").write("\n".join(lines))
PY
# a pair: B's quads are A's carried by the map (here the identity of the icosphere)
python3 -c 'import sys; print("\n".join(str(i) for i in range(int(sys.argv[1]))))' \
  "$(sed -n 2p "$ICO" | cut -d" " -f1)" > "$IN/ico_identity.map"
reset_outputs
"$EXE" --mesh "$ICO" --mesh2 "$ICO" --map12 "$IN/ico_identity.map" --quads "$OUT/a.obj" --quads2 "$OUT/b.obj" \
  --stats "$OUT/q.json" --quiet > "$W/stdout" 2> "$W/stderr"
status=$?
check_quads "good run: a pair with the transferred layout" $status "$OUT/b.obj" obj "$OUT/q.json" mesh2.quads
if python3 -c '
import json, sys
q = json.load(open(sys.argv[1]))["mesh2"]["quads"]
assert q["layout"] == "transfer", q["layout"]
assert q["transfer"]["torn_vertices"] == 0 and abs(q["transfer"]["median_stretch"] - 1) < 1e-9, q["transfer"]
c = q["consistency"]
assert c["landed_share"] == 1 and c["matched_irregular_share"] == 1, c
' "$OUT/q.json" 2> "$W/py_err"; then
  pass "transferred layout: every quad vertex of A lands on one of B"
else
  fail "transferred layout: every quad vertex of A lands on one of B" "$(cat "$W/py_err")"
fi
# a pair without consistency: B's quads do not depend on A's and are computed beside them, on a
# second core; with --threads 1 one after the other, the same files byte for byte
reset_outputs
"$EXE" --mesh "$ICO" --mesh2 "$IN/ico_lopsided.off" --map12 "$IN/ico_identity.map" --alpha-c 0 --quads "$OUT/a_beside.obj" \
  --quads2 "$OUT/b_beside.obj" --stats "$OUT/q.json" --quiet > "$W/stdout" 2> "$W/stderr"
status=$?
"$EXE" --mesh "$ICO" --mesh2 "$IN/ico_lopsided.off" --map12 "$IN/ico_identity.map" --alpha-c 0 --quads "$OUT/a_serial.obj" \
  --quads2 "$OUT/b_serial.obj" --threads 1 --quiet > "$W/stdout" 2>> "$W/stderr"
status_serial=$?
if [ $status -eq 0 ] && [ $status_serial -eq 0 ] && cmp -s "$OUT/a_beside.obj" "$OUT/a_serial.obj" &&
  cmp -s "$OUT/b_beside.obj" "$OUT/b_serial.obj" && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["mesh1"]["quads"]["quads"] > 0 and d["mesh2"]["quads"]["quads"] > 0
assert "quads relaxation" in d["stages"] and "quads2 relaxation" in d["stages"], list(d["stages"])
# the design does not use the map, but the quads are measured against it
c = d["mesh2"]["quads"]["consistency"]
assert 0 <= c["landed_share"] <= 1 and c["median_distance"] >= 0, c
assert "quads2 consistency" in d["stages"], list(d["stages"])
' "$OUT/q.json" 2> "$W/py_err"; then
  pass "a pair's quads computed side by side: the same as one after the other, measured against the map"
else
  fail "a pair's quads computed side by side: the same as one after the other" "exit $status and $status_serial" \
    "$(cat "$W/stderr" "$W/py_err" 2> /dev/null)"
fi
rm -f "$OUT/a_beside.obj" "$OUT/b_beside.obj" "$OUT/a_serial.obj" "$OUT/b_serial.obj"
# a symmetric design: the independent layout, the mirrored one's fallback, is computed in
# advance on a second core and stopped where the mirrored layout is valid (the icosphere
# across x), used where it is not (the lopsided icosphere is not symmetric across x); the
# same files as with --threads 1 either way
for case in "$ICO:mirror" "$IN/ico_lopsided.off:independent"; do
  in=${case%:*}
  expected=${case##*:}
  reset_outputs
  "$EXE" --mesh "$in" --symmetry x --quads "$OUT/s_advance.obj" --stats "$OUT/q.json" --quiet --keep-invalid \
    > "$W/stdout" 2> "$W/stderr"
  status=$?
  "$EXE" --mesh "$in" --symmetry x --quads "$OUT/s_serial.obj" --threads 1 --quiet --keep-invalid > "$W/stdout" 2>> "$W/stderr"
  status_serial=$?
  if [ $status -ne 1 ] && [ $status -eq $status_serial ] && cmp -s "$OUT/s_advance.obj" "$OUT/s_serial.obj" && python3 -c '
import json, sys
q = json.load(open(sys.argv[1]))["quads"]
assert q["layout"] == sys.argv[2], q["layout"]
' "$OUT/q.json" "$expected" 2> "$W/py_err"; then
    pass "symmetric design, $expected layout kept: the fallback computed in advance changes nothing"
  else
    fail "symmetric design, $expected layout kept: the fallback computed in advance changes nothing" \
      "exit $status and $status_serial" "$(cat "$W/stderr" "$W/py_err" 2> /dev/null)"
  fi
  rm -f "$OUT/s_advance.obj" "$OUT/s_serial.obj"
done
run_bad "--quad-layout transfer without a second mesh" "--quad-layout transfer|--mesh2" --mesh "$ICO" --symmetry x \
  --quads "$OUT/q.obj" --quad-layout transfer
run_bad "--quad-layout with a bad value" "--quad-layout|sideways" --mesh "$ICO" --symmetry x --quads "$OUT/q.obj" --quad-layout sideways
run_bad "--quad-layout mirror without --symmetry" "--quad-layout mirror|--symmetry" --mesh "$ICO" --alpha-c 0 \
  --quads "$OUT/q.obj" --quad-layout mirror
run_bad "--quad-layout without --quads" "--quad-layout|--quads" --mesh "$ICO" --symmetry x --quad-layout mirror

# a poor symmetry map: the octahedron with one tip pulled out along x is not symmetric across
# the x plane; the run goes on (exit 0) with a warning that says how far, and the stats say so
sed '3s/^1 0 0$/2.5 0 0/' "$OCT" > "$IN/lopsided.off"
reset_outputs
"$EXE" --mesh "$IN/lopsided.off" --symmetry x --stats "$OUT/p.json" --quiet > "$W/stdout" 2> "$W/stderr"
status=$?
if [ $status -eq 0 ] && grep -qF "warning: '$IN/lopsided.off' is far from symmetric across the plane of --symmetry x" "$W/stderr" &&
  python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["symmetry_plane"]; assert p["poor"] is True and p["relative_mirror_distance"] > 0.02' \
    "$OUT/p.json" 2> /dev/null; then
  pass "poor symmetry map: a warning, poor in the stats, exit 0"
else
  fail "poor symmetry map: a warning, poor in the stats, exit 0" "exit status $status" "stderr: $(cat "$W/stderr")"
fi
"$EXE" --mesh "$OCT" --symmetry x --stats "$OUT/s.json" --quiet > "$W/stdout" 2> "$W/stderr"
if ! grep -q "warning" "$W/stderr" &&
  python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["symmetry_plane"]; assert p["poor"] is False' "$OUT/s.json" 2> /dev/null; then
  pass "exact symmetry: no warning, not poor"
else
  fail "exact symmetry: no warning, not poor" "stderr: $(cat "$W/stderr")"
fi
rm -f "$OUT/p.json" "$OUT/s.json"

# a poor pointwise map: every vertex of the icosphere sent to a random vertex; the run goes on
# (exit 0) with a warning that names the file and the measure, and the stats say so; the
# identity gives no warning. The same for the second map of a pair.
python3 - "$ICO" "$IN/ico_identity.map" "$IN/ico_scrambled.map" <<'PY'
import random, sys
with open(sys.argv[1]) as f:
    words = f.read().split()
n = int(words[1])
random.seed(5)
open(sys.argv[2], "w").write("".join("%d\n" % v for v in range(n)))
open(sys.argv[3], "w").write("".join("%d\n" % random.randrange(n) for v in range(n)))
PY
reset_outputs
"$EXE" --mesh "$ICO" --self-map "$IN/ico_scrambled.map" --stats "$OUT/p.json" --quiet > "$W/stdout" 2> "$W/stderr"
status=$?
if [ $status -eq 0 ] && grep -qF "warning: '$IN/ico_scrambled.map' is far from a continuous, conformal correspondence" "$W/stderr" &&
  grep -qF "Dirichlet energy" "$W/stderr" &&
  python3 -c 'import json,sys; q=json.load(open(sys.argv[1]))["map_quality"]; assert q["poor"] is True and q["self_map"]["dirichlet_ratio"] > 2' \
    "$OUT/p.json" 2> /dev/null; then
  pass "poor self-map: a warning naming the file, poor in the stats, exit 0"
else
  fail "poor self-map: a warning naming the file, poor in the stats, exit 0" "exit status $status" "stderr: $(cat "$W/stderr")"
fi
"$EXE" --mesh "$ICO" --self-map "$IN/ico_identity.map" --stats "$OUT/s.json" --quiet > "$W/stdout" 2> "$W/stderr"
if ! grep -q "warning" "$W/stderr" &&
  python3 -c 'import json,sys; q=json.load(open(sys.argv[1]))["map_quality"]; assert q["poor"] is False and abs(q["self_map"]["dirichlet_ratio"] - 1) < 1e-9' \
    "$OUT/s.json" 2> /dev/null; then
  pass "identity self-map: no warning, not poor"
else
  fail "identity self-map: no warning, not poor" "stderr: $(cat "$W/stderr")"
fi
"$EXE" --mesh "$ICO" --mesh2 "$ICO" --map12 "$IN/ico_identity.map" --map21 "$IN/ico_scrambled.map" --stats "$OUT/p.json" \
  --quiet > "$W/stdout" 2> "$W/stderr"
status=$?
if [ $status -eq 0 ] && grep -qF "warning: '$IN/ico_scrambled.map' is far from" "$W/stderr" &&
  ! grep -qF "warning: '$IN/ico_identity.map' is far" "$W/stderr" &&
  grep -qF "warning: '$IN/ico_identity.map' and '$IN/ico_scrambled.map' are far from inverse to each other" "$W/stderr" &&
  python3 -c 'import json,sys; q=json.load(open(sys.argv[1]))["map_quality"]; assert q["poor"] is True and q["map21"]["dirichlet_ratio"] > 2 and q["map12"]["round_trip_distance"] > 0.02' \
    "$OUT/p.json" 2> /dev/null; then
  pass "pair with a poor map21: warnings naming it and the round trip, poor in the stats, exit 0"
else
  fail "pair with a poor map21: warnings naming it and the round trip, poor in the stats, exit 0" "exit status $status" "stderr: $(cat "$W/stderr")"
fi
rm -f "$OUT/p.json" "$OUT/s.json"

# a quad mesh that is not valid (here empty: quads larger than the mesh) is not a result:
# exit status 3 and nothing written, or everything written with --keep-invalid, still 3
run_bad "quad mesh not valid (edge length larger than the mesh)" "ico2.off|not valid|no quad|--keep-invalid" \
  --mesh "$ICO" --symmetry x --quads "$OUT/pre_quads.obj" --edge-length 100
if [ "$BAD_STATUS" -eq 3 ]; then pass "quad mesh not valid: exit status 3"
else fail "quad mesh not valid: exit status 3" "exit status $BAD_STATUS"; fi
reset_outputs
"$EXE" --mesh "$ICO" --symmetry x --quads "$OUT/pre_quads.obj" --edge-length 100 --keep-invalid \
  --stats "$OUT/q.json" --quiet > "$W/stdout" 2> "$W/stderr"
status=$?
if [ $status -eq 3 ] && ! cmp -s "$OUT/pre_quads.obj" "$W/pre_quads.obj.reference" &&
  grep -qF "warning: the quad mesh of mesh 1" "$W/stderr" &&
  python3 -c 'import json,sys; q=json.load(open(sys.argv[1]))["quads"]; assert q["valid"] is False and q["quads"] == 0' \
    "$OUT/q.json" 2> /dev/null; then
  pass "--keep-invalid: every output written, valid false, exit status 3"
else
  fail "--keep-invalid: every output written, valid false, exit status 3" "exit status $status" \
    "stderr: $(cat "$W/stderr")" "stats: $(cat "$OUT/q.json" 2>&1)"
fi
# a scan whose two handles are a few triangles each: without the quads made smaller around
# them (--handle-sizing 0) the quads lose its genus, and the message says where and why
if [ -n "$DATA" ]; then
  run_bad "quad mesh without the input's small handles (femur, --handle-sizing 0)" \
    "femur.off|not valid|Euler characteristic 2 (input -2)|2 handle(s) of the input|around vertex|cannot keep them" \
    --mesh "$DATA/femur.off" --alpha-c 0 --quads "$OUT/pre_quads.obj" --handle-sizing 0
  if [ "$BAD_STATUS" -eq 3 ]; then pass "small handles lost: exit status 3"
  else fail "small handles lost: exit status 3" "exit status $BAD_STATUS"; fi
fi
run_bad "--keep-invalid without --quads" "--keep-invalid|--quads" --mesh "$ICO" --symmetry x --keep-invalid

if "$EXE" --help > "$W/help" 2>&1 && grep -qF -- "--alpha-c" "$W/help" && grep -qF -- "--edge-length" "$W/help"; then
  pass "--help"
else
  fail "--help" "$(cat "$W/help")"
fi

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
