#!/usr/bin/env bash
# The installed package, as a user gets it: `cmake --install` into a prefix, the prefix moved
# elsewhere (it must be relocatable), an example built on its own against it with
# find_package(caper) and run, and the bad-input cases of a broken install or a missing
# dependency.
#   install_test.sh SOURCE_DIR BUILD_DIR GENERATOR
set -euo pipefail
source_dir="$1"
build_dir="$2"
generator="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build_dir" --prefix "$work/first" >/dev/null
mv "$work/first" "$work/prefix"
prefix="$work/prefix"

# No installed file names the source or build tree (the copy must work anywhere).
for tree in "$source_dir" "$build_dir"; do
  if hits="$(grep -rlF "$tree" "$prefix")"; then
    fail "installed files name $tree: $hits"
  fi
done

# The CLI finds its data relative to itself.
"$prefix/bin/caper" tasks | grep -q '^barrel_roll ' || fail "caper tasks from the moved prefix"

# An example on its own, against the moved prefix.
for example in mass_spring_damper custom_jump_diagram; do
  cmake -S "$source_dir/examples/$example" -B "$work/$example" -G "$generator" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >"$work/$example.log" 2>&1 ||
    { cat "$work/$example.log"; fail "configuring examples/$example against the prefix"; }
  cmake --build "$work/$example" >>"$work/$example.log" 2>&1 ||
    { cat "$work/$example.log"; fail "building examples/$example against the prefix"; }
done
"$work/mass_spring_damper/mass_spring_damper" >"$work/msd.out" || fail "mass_spring_damper exited $?"
out="$("$work/custom_jump_diagram/custom_jump_diagram" "$source_dir/test/data/forward_hop.yaml")" ||
  fail "custom_jump_diagram exited $?"
grep -q '^at t = 2 s: base' <<<"$out" || fail "custom_jump_diagram printed: $out"

# A missing data folder: exit 2 and the path looked in.
mv "$prefix/share/caper" "$prefix/share/elsewhere"
set +e
message="$("$prefix/bin/caper" tasks 2>&1)"
status=$?
set -e
[ "$status" -eq 2 ] || fail "caper tasks without its data exited $status"
grep -qF "looked in $prefix/share/caper" <<<"$message" || fail "message: $message"
# CAPER_DATA_DIR points caper at a data folder anywhere, and must be a folder.
CAPER_DATA_DIR="$prefix/share/elsewhere" "$prefix/bin/caper" tasks | grep -q '^barrel_roll ' ||
  fail "caper tasks with CAPER_DATA_DIR"
set +e
message="$(CAPER_DATA_DIR="$work/none" "$prefix/bin/caper" tasks 2>&1)"
status=$?
set -e
[ "$status" -eq 2 ] && grep -qF "CAPER_DATA_DIR=$work/none is not a folder" <<<"$message" ||
  fail "a bad CAPER_DATA_DIR: exit $status, $message"

# find_package(caper) with a dependency missing names the dependency.
mkdir "$work/consumer"
cat >"$work/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(consumer LANGUAGES CXX)
find_package(caper REQUIRED)
CMAKE
# (CMAKE_IGNORE_PATH hides NLopt's config folders from find_package, as if it were not installed:
# Debian has two, nlopt and nlopt_cxx, each also seen through the /lib -> /usr/lib link.)
ignore=""
for dir in $(find /usr/lib /usr/share /usr/local -name NLoptConfig.cmake -printf '%h\n' 2>/dev/null); do
  ignore+="$dir;${dir#/usr};"
done
[ -n "$ignore" ] || fail "NLoptConfig.cmake not found on this machine"
set +e
message="$(cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_IGNORE_PATH="$ignore" 2>&1)"
status=$?
set -e
[ "$status" -ne 0 ] || fail "find_package(caper) without NLopt configured"
grep -q 'provided by "NLopt"' <<<"$message" && grep -q "caperConfig.cmake" <<<"$message" ||
  fail "find_package without NLopt: $message"
echo "installed, moved, built two examples and ran them against $prefix"
