#!/usr/bin/env bash
# The installed package (issue 15): `cmake --install` of the build tree into a fresh prefix,
# then a user's project (installed_package/CMakeLists.txt) that finds the package by
# find_package(Consistent_cross_fields) and builds the example symmetric_cross_field.cpp
# against the installed headers only, and runs it on a mesh.
#   installed_package_test.sh BUILD_DIR SOURCE_DIR MESH
set -euo pipefail
build=$1
source=$2
mesh=$3
work=$build/installed_package
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in include/CGAL/Consistent_cross_fields/design_cross_fields.h \
         lib/cmake/Consistent_cross_fields/Consistent_cross_fieldsConfig.cmake \
         lib/cmake/Consistent_cross_fields/Consistent_cross_fieldsConfigVersion.cmake \
         lib/cmake/Consistent_cross_fields/Consistent_cross_fieldsTargets.cmake; do
  [ -f "$prefix/$f" ] || { echo "FAIL: $f was not installed"; exit 1; }
done

cmake -S "$source/test/Consistent_cross_fields/installed_package" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCCF_EXAMPLE="$source/examples/Consistent_cross_fields/symmetric_cross_field.cpp" \
  > "$work/configure.log"
# the user's program sees the installed headers, never the source tree's
commands=$work/build/compile_commands.json
grep -q -- "-I$prefix/include\|-isystem $prefix/include" "$commands" ||
  { echo "FAIL: the installed include directory is not on the compile line"; cat "$commands"; exit 1; }
if grep -q -- "$source/include" "$commands"; then
  echo "FAIL: the source tree's include directory is on the compile line"; cat "$commands"; exit 1
fi
# the defines of the package travel with the target
grep -q -- "-DCGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD" "$commands" ||
  { echo "FAIL: the CHOLMOD define did not travel with CGAL::Consistent_cross_fields"; exit 1; }
# and so does -ffp-contract=off, which makes every program built on it give the same quads
grep -q -- "-ffp-contract=off" "$commands" ||
  { echo "FAIL: -ffp-contract=off did not travel with CGAL::Consistent_cross_fields"; exit 1; }
cmake --build "$work/build" > "$work/build.log"
"$work/build/user_program" "$mesh" > "$work/run.log"
grep -q "singularities" "$work/run.log" || { echo "FAIL: unexpected output"; cat "$work/run.log"; exit 1; }
echo "installed package: headers, config and targets installed; the example built against them and ran"
