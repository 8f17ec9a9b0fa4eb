#!/usr/bin/env bash
# The install-list check of .ci/check-cmake-packages against this very build:
# it passes with the real list, and fails naming the package when one the build needs is
# left out (libqt6opengl6-dev is the one that once broke a fresh machine: qt6-base-dev only
# recommends it).
# Usage: check_cmake_packages_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
source_dir="$1"
build_dir="$2"
check="$source_dir/.ci/check-cmake-packages"
list="$source_dir/.ci/debian-packages.txt"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
failures=0

if ! out=$(bash "$check" "$build_dir" "$list" 2>&1); then
  echo "FAIL: the check rejects the project's own list:"; echo "$out"; failures=$((failures + 1))
fi

for package in libqt6opengl6-dev qt6-charts-dev nlohmann-json3-dev; do
  grep -vx "$package" "$list" > "$scratch/list.txt"
  if out=$(bash "$check" "$build_dir" "$scratch/list.txt" 2>&1); then
    echo "FAIL: without $package the check still passes"; failures=$((failures + 1))
  elif ! grep -q "from Debian package $package" <<<"$out"; then
    echo "FAIL: without $package the check fails but does not name it:"; echo "$out"
    failures=$((failures + 1))
  fi
done

echo "$((4 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
