#!/usr/bin/env bash
# Prints a SHA-256 digest of every mesh hymesh writes for the shipped domains (lessons/domains/*.json,
# found by glob), with both triangulators, in MSH and VTU, and of the ~1M-element NACA0012 + 8 layers
# case (the density scaled by one factor, as in pipeline_bench). A refactoring that must leave the
# meshes byte-identical is checked by diffing this script's output before and after:
#   bench/mesh_digests.sh build > before.txt; ...; bench/mesh_digests.sh build > after.txt; diff before.txt after.txt
# Usage: bench/mesh_digests.sh [BUILD_DIR] [--no-1m]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
hymesh="$build/hymesh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for domain in "$root"/lessons/domains/*.json; do
  name=$(basename "$domain" .json)
  for tri in bowyer-watson delaunay-front; do
    for ext in msh vtu; do
      out="$work/$name-$tri.$ext"
      if "$hymesh" mesh "$domain" --triangulator "$tri" -o "$out" 2> "$work/err" >/dev/null; then
        echo "$(sha256sum < "$out" | cut -c1-16) $name $tri $ext"
      else
        echo "error $name $tri $ext: $(head -c 200 "$work/err")"
      fi
    done
  done
done
if [[ "${2:-}" != --no-1m ]]; then
  f=0.0735  # about 1M elements
  s() { awk -v a="$1" -v f="$f" 'BEGIN { printf "%.17g", a * f }'; }
  "$hymesh" mesh "$root/lessons/domains/naca0012-8-layers.json" -o "$work/1m.msh" \
    --set "density.terms[0].h0=$(s 0.003)" --set "density.terms[0].growth=$(s 0.15)" --set "density.terms[0].hmax=$(s 1.5)" \
    --set "density.terms[1].h0=$(s 0.02)" --set "density.terms[1].growth=$(s 0.15)" --set "density.terms[1].hmax=$(s 1.5)" \
    --set "zones[0].first_height=$(s 0.004)" --stats "$work/1m.json" >/dev/null
  echo "$(sha256sum < "$work/1m.msh" | cut -c1-16) naca0012-8-layers-1M msh ($(grep -o '"triangles": *[0-9]*' "$work/1m.json"))"
fi
