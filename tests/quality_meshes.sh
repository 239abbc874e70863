#!/bin/sh
# Quality meshes from Debian's tetgen (-pq, run only when tetgen is installed): a box with
# holes (assets/bracket.off), a cube with an internal void and a finned block. Each is
# decimated by the thesis's path alone (--no-fallback), by default (thesis passes, then
# fallback passes), and with --criterion quality (with and without --min-dihedral 10).
# Every result must be valid with the same boundary and volume; the default must remove
# at least 99.9% of the interior, and quality must keep the input's smallest dihedral angle.
# Prints the table.
#   quality_meshes.sh DECIMO TETGEN REPO
set -eu
DECIMO=$1 TETGEN=$2 REPO=$3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cp "$REPO/tests/quality/cube_with_void.poly" "$REPO/tests/quality/finned_block.poly" "$REPO/assets/bracket.off" "$W/"
cd "$W"
echo "| mesh | vertices | interior | tets | thesis only % | default % (delaunay/collapse/flips) | quality % | quality, min-dihedral 10 % | min dihedral in -> quality |"
echo "|---|---|---|---|---|---|---|---|---|"
min_dihedral() { "$DECIMO" check "$1" | sed -n 's/.*dihedral angles: min \([0-9.e+-]*\),.*/\1/p'; }
for f in bracket.off cube_with_void.poly finned_block.poly; do
  s=${f%.*}
  "$TETGEN" -pqQ -a0.005 "$f" > /dev/null # quality bound and a volume bound, for interior points
  for mode in thesis default quality quality10; do
    case $mode in
      thesis) extra="--no-fallback" ;;
      default) extra="" ;;
      quality) extra="--criterion quality" ;;
      quality10) extra="--criterion quality --min-dihedral 10" ;;
    esac
    # shellcheck disable=SC2086
    "$DECIMO" decimate "$s.1.node" "$s.$mode.node" --stats "$s.$mode.json" --quiet $extra
    "$DECIMO" check "$s.$mode.node" --reference "$s.1.node" > /dev/null || { echo "FAIL: $s $mode invalid"; exit 1; }
  done
  pct() { grep '"removed_pct_interior"' "$1" | tr -dc '0-9.\n'; }
  get() { grep "\"$2\"" "$1" | head -1 | tr -dc '0-9\n'; }
  path() { sed -n '/"paths"/,/}/p' "$1" | grep "\"$2\"" | tr -dc '0-9\n'; }
  d_in=$(min_dihedral "$s.1.node") d_q=$(min_dihedral "$s.quality.node")
  printf '| %s | %s | %s | %s | %.2f | %.2f (%s/%s/%s) | %.1f | %.1f | %s -> %s |\n' "$s" \
    "$(get "$s.default.json" vertices_initial)" "$(get "$s.default.json" interior_vertices_initial)" \
    "$(get "$s.default.json" tets_initial)" "$(pct "$s.thesis.json")" "$(pct "$s.default.json")" \
    "$(path "$s.default.json" delaunay)" "$(path "$s.default.json" collapse)" "$(path "$s.default.json" flips)" \
    "$(pct "$s.quality.json")" "$(pct "$s.quality10.json")" "$d_in" "$d_q"
  awk -v a="$(pct "$s.default.json")" 'BEGIN { exit !(a >= 99.9) }' ||
    { echo "FAIL: $s: the default removed only $(pct "$s.default.json")% of the interior"; exit 1; }
  awk -v i="$d_in" -v q="$d_q" 'BEGIN { exit !(q >= i - 1e-6) }' ||
    { echo "FAIL: $s: quality lowered the smallest dihedral angle from $d_in to $d_q"; exit 1; }
done

# TetGen's meshes of CGAL's models (Debian's libcgal-demo, where installed): CAD parts with
# creases and thin walls, whose last interior vertices need flips of their link edges
# (link_flips.hpp). The default must remove at least 99.9% of the interior of each.
CGAL_DATA=/usr/share/doc/libcgal-dev/data.tar.gz
if [ -f "$CGAL_DATA" ]; then
  echo
  echo "| CGAL model | vertices | interior | tets | default % (delaunay/collapse/flips/link_flips) |"
  echo "|---|---|---|---|---|"
  for s in fandisk anchor couplingdown; do
    tar xzf "$CGAL_DATA" -O "data/meshes/$s.off" > "$s.off"
    "$TETGEN" -pqQ "$s.off" > /dev/null
    "$DECIMO" decimate "$s.1.node" "$s.default.node" --stats "$s.default.json" --quiet
    "$DECIMO" check "$s.default.node" --reference "$s.1.node" > /dev/null || { echo "FAIL: $s invalid"; exit 1; }
    printf '| %s | %s | %s | %s | %.2f (%s/%s/%s/%s) |\n' "$s" \
      "$(get "$s.default.json" vertices_initial)" "$(get "$s.default.json" interior_vertices_initial)" \
      "$(get "$s.default.json" tets_initial)" "$(pct "$s.default.json")" \
      "$(path "$s.default.json" delaunay)" "$(path "$s.default.json" collapse)" \
      "$(path "$s.default.json" flips)" "$(path "$s.default.json" link_flips)"
    awk -v a="$(pct "$s.default.json")" 'BEGIN { exit !(a >= 99.9) }' ||
      { echo "FAIL: $s: the default removed only $(pct "$s.default.json")% of the interior"; exit 1; }
  done
fi
