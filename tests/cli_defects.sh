#!/bin/sh
# Non-manifold and inconsistent input through the CLI, as a user brings it: every case
# decimates with exit 0, no third-party message reaches the terminal, every input face
# whose vertices survive is in the output and no boundary edge is new (check --reference).
# Usage: cli_defects.sh DECIMO ASSETS_DIR
set -u
DECIMO=$1
ASSETS=$2
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
status=0
TORUS=$ASSETS/torus-1600.off
BRACKET=$ASSETS/bracket.off

# OFF (triangles only) -> OBJ, with vertex ids shifted by $2 (to concatenate components).
off_to_obj() {
  awk -v shift="$2" 'NR == 2 { nv = $1; next } NR > 2 && NR <= nv + 2 { print "v", $1, $2, $3; next }
    NR > nv + 2 && NF == 4 { print "f", $2 + 1 + shift, $3 + 1 + shift, $4 + 1 + shift }' "$1"
}

# A torus with every 7th face wound the other way.
awk 'NR == 2 { nv = $1 } NR > nv + 2 && NF == 4 { if ((NR - nv - 3) % 7 == 0) { print 3, $2, $4, $3; next } } { print }' \
  "$TORUS" > "$WORK/flipped.off"
# A torus with three faces repeated.
{ awk 'NR == 2 { print $1, $2 + 3, $3; next } { print }' "$TORUS"; awk 'NR == 2 { nv = $1 } NR > nv + 2 && NR <= nv + 5' "$TORUS"; } > "$WORK/duplicates.off"
# Five faces, three of them on edge 0-1.
printf 'OFF\n6 5 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n1.5 1 0\n3 0 1 2\n3 1 0 3\n3 0 1 4\n3 1 5 2\n3 2 5 4\n' > "$WORK/fan.off"
# A "city": two components in one OBJ and a stray face on an edge of the first (a fin).
{
  off_to_obj "$TORUS" 0
  off_to_obj "$BRACKET" 800
  echo "v 1.35 0 1"
  echo "f $(awk 'NR == 2 { nv = $1 } NR == nv + 3 { print $2 + 1, $3 + 1 }' "$TORUS") 1537"
} > "$WORK/city.obj"

for case in flipped.off duplicates.off fan.off city.obj; do
  f=$WORK/$case
  out=$WORK/out.${case##*.}
  "$DECIMO" decimate "$f" "$out" --criterion pathological 2> "$WORK/err"
  rc=$?
  if [ $rc -ne 0 ]; then echo "FAIL $case: decimate exit $rc"; cat "$WORK/err"; status=1; continue; fi
  if grep -q -v '^decimo: ' "$WORK/err"; then echo "FAIL $case: foreign lines on stderr"; cat "$WORK/err"; status=1; fi
  if ! "$DECIMO" check "$out" --reference "$f" > "$WORK/check" 2>&1; then
    echo "FAIL $case: check --reference"; cat "$WORK/check"; status=1; continue
  fi
  in_faces=$("$DECIMO" info "$f" | sed -n 's/^faces: //p')
  in_side=$("$DECIMO" info "$f" | sed -n 's/^side_faces: //p')
  out_side=$("$DECIMO" info "$out" | sed -n 's/^side_faces: //p')
  if [ "$in_side" != "$out_side" ]; then echo "FAIL $case: side faces $in_side -> $out_side"; status=1; fi
  echo "ok $case: $in_faces faces (+$in_side kept beside) -> $("$DECIMO" info "$out" | sed -n 's/^faces: //p') (+$out_side); $(grep note "$WORK/err" | tr '\n' ' ')"
done
# The loader says what it found.
"$DECIMO" info "$WORK/flipped.off" | grep -q '^reoriented_faces: 229$' || { echo "FAIL info flipped: $("$DECIMO" info "$WORK/flipped.off" | grep reoriented)"; status=1; }
"$DECIMO" info "$WORK/city.obj" | grep -q '^non_manifold_edges: 1$' || { echo "FAIL info city"; status=1; }
"$DECIMO" info "$WORK/duplicates.off" | grep -q '^duplicate_faces: 3$' || { echo "FAIL info duplicates"; status=1; }
exit $status
