#!/bin/sh
# Quality meshes from Debian's tetgen (-pq, run only when tetgen is installed): a box with
# holes (assets/bracket.off), a cube with an internal void and a finned block. Each is
# decimated pathologically, thesis rules and with element increase allowed; the result must
# be valid with the same boundary and volume. Prints the interior-removal table.
#   quality_meshes.sh DECIMO TETGEN REPO
set -eu
DECIMO=$1 TETGEN=$2 REPO=$3
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cp "$REPO/tests/quality/cube_with_void.poly" "$REPO/tests/quality/finned_block.poly" "$REPO/assets/bracket.off" "$W/"
cd "$W"
echo "| mesh | vertices | interior | tets | removed % (thesis) | removed % (allow increase) | tets after |"
echo "|---|---|---|---|---|---|---|"
for f in bracket.off cube_with_void.poly finned_block.poly; do
  s=${f%.*}
  "$TETGEN" -pqQ -a0.002 "$f" > /dev/null # quality bound and a volume bound, for interior points
  for mode in thesis allow; do
    extra=""; [ "$mode" = allow ] && extra="--allow-element-increase"
    # shellcheck disable=SC2086
    "$DECIMO" decimate "$s.1.node" "$s.$mode.node" --stats "$s.$mode.json" --quiet $extra
    "$DECIMO" check "$s.$mode.node" --reference "$s.1.node" > /dev/null || { echo "FAIL: $s $mode invalid"; exit 1; }
  done
  pct() { grep '"removed_pct_interior"' "$1" | tr -dc '0-9.\n'; }
  get() { grep "\"$2\"" "$1" | head -1 | tr -dc '0-9\n'; }
  t=$(pct "$s.thesis.json"); a=$(pct "$s.allow.json")
  printf '| %s | %s | %s | %s | %.2f | %.2f | %s |\n' "$s" "$(get "$s.thesis.json" vertices_initial)" \
    "$(get "$s.thesis.json" interior_vertices_initial)" "$(get "$s.thesis.json" tets_initial)" "$t" "$a" \
    "$(get "$s.allow.json" tets_final)"
  # Measured 97.2-100% (thesis) and 98.6-100% (increase allowed) on these three.
  awk -v a="$t" 'BEGIN { exit !(a >= 95) }' || { echo "FAIL: $s removed only $t% of the interior by the thesis rules"; exit 1; }
  awk -v a="$a" 'BEGIN { exit !(a >= 97) }' || { echo "FAIL: $s removed only $a% of the interior"; exit 1; }
done
