#!/bin/sh
# Quality meshes from Debian's gmsh (-3, run only when gmsh is installed): a block with a
# through-hole and a spherical pocket (18k vertices), and two blocks as two physical volumes
# (their interface is kept). Every result must be valid with the same boundary; the default
# must remove at least 99.9% of the interior; --order rounds must give the same file on 1
# and 2 threads; --criterion quality --min-dihedral 10 must keep the smallest dihedral angle
# at or above min(10, the input's). Prints the table.
#   gmsh_meshes.sh DECIMO GMSH REPO
set -eu
DECIMO=$1 GMSH=$2 REPO=$3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W"
min_dihedral() { "$DECIMO" check "$1" | sed -n 's/.*dihedral angles: min \([0-9.e+-]*\),.*/\1/p'; }
pct() { grep '"removed_pct_interior"' "$1" | tr -dc '0-9.\n'; }
get() { grep "\"$2\"" "$1" | head -1 | tr -dc '0-9\n'; }
valid() { "$DECIMO" check "$1" --reference "$2" > /dev/null || { echo "FAIL: $1 invalid"; exit 1; }; }
echo "| mesh | vertices | interior | default % | rounds % (in parts) | quality, min-dihedral 10 % | min dihedral in -> quality |"
echo "|---|---|---|---|---|---|---|"
for s in box_with_hole two_blocks; do
  "$GMSH" -3 "$REPO/tests/quality/$s.geo" -format msh41 -o "$s.msh" > /dev/null
  "$DECIMO" decimate "$s.msh" "$s.default.msh" --stats "$s.default.json" --quiet
  valid "$s.default.msh" "$s.msh"
  awk -v a="$(pct "$s.default.json")" 'BEGIN { exit !(a >= 99.9) }' ||
    { echo "FAIL: $s: the default removed only $(pct "$s.default.json")% of the interior"; exit 1; }
  rounds="-"
  if [ "$s" = box_with_hole ]; then
    for t in 1 2; do
      "$DECIMO" decimate "$s.msh" "$s.rounds$t.msh" --order rounds --threads $t --stats "$s.rounds$t.json" --quiet
    done
    cmp -s "$s.rounds1.msh" "$s.rounds2.msh" || { echo "FAIL: $s: rounds differ between 1 and 2 threads"; exit 1; }
    valid "$s.rounds2.msh" "$s.msh"
    awk -v a="$(pct "$s.rounds2.json")" 'BEGIN { exit !(a >= 99.9) }' ||
      { echo "FAIL: $s: rounds removed only $(pct "$s.rounds2.json")% of the interior"; exit 1; }
    [ "$(get "$s.rounds2.json" parallel_removed)" -gt 0 ] || { echo "FAIL: $s: no removal in the parts"; exit 1; }
    rounds="$(pct "$s.rounds2.json") ($(get "$s.rounds2.json" parallel_removed))"
    quality="-" d_q="-"
  else
    "$DECIMO" decimate "$s.msh" "$s.q10.msh" --criterion quality --min-dihedral 10 --stats "$s.q10.json" --quiet
    valid "$s.q10.msh" "$s.msh"
    quality=$(pct "$s.q10.json") d_q=$(min_dihedral "$s.q10.msh")
  fi
  d_in=$(min_dihedral "$s.msh")
  if [ "$d_q" != "-" ]; then
    awk -v i="$d_in" -v q="$d_q" 'BEGIN { f = i < 10 ? i : 10; exit !(q >= f - 1e-6) }' ||
      { echo "FAIL: $s: quality took the smallest dihedral angle from $d_in to $d_q"; exit 1; }
  fi
  printf '| %s | %s | %s | %.2f | %s | %s | %s -> %s |\n' "$s" "$(get "$s.default.json" vertices_initial)" \
    "$(get "$s.default.json" interior_vertices_initial)" "$(pct "$s.default.json")" "$rounds" "$quality" "$d_in" "$d_q"
done
