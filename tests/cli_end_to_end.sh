#!/bin/sh
# The CLI contract of DESIGN.md section 4, end to end: generate, decimate with --stats,
# check against the reference, exit codes, the input never overwritten.
set -eu
DECIMO=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$DECIMO" generate disk 3000 "$W/disk.off" --seed 3
"$DECIMO" generate square 500 "$W/square.ply" --seed 4
"$DECIMO" info "$W/disk.off" | grep -q "kind: planar" || fail "info kind"

"$DECIMO" decimate "$W/disk.off" "$W/out.off" --stats "$W/stats.json" --quiet
for key in kind vertices_initial vertices_final boundary_vertices interior_vertices_initial removed \
           removed_pct_initial removed_pct_interior elements_initial elements_final rejected passes \
           max_incident_initial seconds removals_per_second; do
  grep -q "\"$key\"" "$W/stats.json" || fail "stats key $key missing"
done
grep -q '"removed_pct_interior": 100.0' "$W/stats.json" || fail "pathological did not remove all interior"
"$DECIMO" check "$W/out.off" --reference "$W/disk.off" --delaunay > /dev/null || fail "check of result"

# check fails (exit 1) on a mesh with a different boundary
"$DECIMO" decimate "$W/square.ply" "$W/sq.obj" --target-ratio 0.5 --order shuffle --seed 9 --quiet
set +e
"$DECIMO" check "$W/sq.obj" --reference "$W/disk.off" > /dev/null; rc=$?
set -e
[ "$rc" -eq 1 ] || fail "check against a wrong reference exited $rc"

# the input is never overwritten unless asked
cp "$W/disk.off" "$W/keep.off"
set +e
"$DECIMO" decimate "$W/keep.off" "$W/keep.off" --quiet 2> "$W/err"; rc=$?
set -e
[ "$rc" -eq 2 ] || fail "overwriting the input exited $rc"
cmp -s "$W/keep.off" "$W/disk.off" || fail "input modified"

# bad usage is exit 2
set +e
"$DECIMO" decimate "$W/disk.off" "$W/x.off" --order nonsense 2> /dev/null; rc=$?
set -e
[ "$rc" -eq 2 ] || fail "bad option exited $rc"
[ ! -e "$W/x.off" ] || fail "output written on bad usage"

# regions: a frozen sphere keeps its vertices
cat > "$W/regions.json" <<'JSON'
{"regions": [{"name": "core", "sphere": {"center": [0, 0, 0], "radius": 0.3}, "frozen": true}]}
JSON
"$DECIMO" decimate "$W/disk.off" "$W/reg.off" --regions "$W/regions.json" --stats "$W/rs.json" --quiet
"$DECIMO" check "$W/reg.off" --reference "$W/disk.off" --delaunay > /dev/null || fail "regions result invalid"
inside=$(awk 'NR>2 && NF==3 && ($1*$1+$2*$2) <= 0.09 {n++} END {print n+0}' "$W/disk.off")
kept=$(awk 'NR>2 && NF==3 && ($1*$1+$2*$2) <= 0.09 {n++} END {print n+0}' "$W/reg.off")
[ "$inside" -gt 0 ] && [ "$inside" -eq "$kept" ] || fail "frozen region lost vertices ($inside -> $kept)"
# snapshots: headless, a camera file, bad camera refused without writing a PNG
cat > "$W/cam.json" <<'JSON'
{"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "ortho": true, "half_height": 0.5}
JSON
env -u DISPLAY "$DECIMO" snapshot "$W/disk.off" "$W/a.png" --camera "$W/cam.json" --width 320 --height 240 --quiet
[ -s "$W/a.png" ] || fail "snapshot with camera wrote nothing"
echo '{"eye": [0, 0, 1], "target": [0, 0, 1]}' > "$W/badcam.json"
set +e
env -u DISPLAY "$DECIMO" snapshot "$W/disk.off" "$W/b.png" --camera "$W/badcam.json" --quiet 2> /dev/null; rc=$?
set -e
[ "$rc" -eq 2 ] && [ ! -e "$W/b.png" ] || fail "bad camera: exit $rc"
# before | after with the error map: one picture twice the width of each view
"$DECIMO" decimate "$W/disk.off" "$W/half.off" --target-ratio 0.5 --quiet || fail "decimate for compare"
env -u DISPLAY "$DECIMO" snapshot "$W/half.off" "$W/cmp.png" --compare "$W/disk.off" --error-map "$W/disk.off" --width 640 --height 240 --quiet ||
  fail "snapshot --compare --error-map"
[ -s "$W/cmp.png" ] || fail "snapshot --compare wrote nothing"
for sub in decimate check generate info snapshot distance; do "$DECIMO" $sub --help > /dev/null || fail "--help $sub"; done


# distance: zero from a mesh to itself; a surface decimated with `original` stays within its
# tolerance (and the summary and --stats report the error); bad input is exit 2
self=$("$DECIMO" distance "$W/disk.off" "$W/disk.off" --json --samples 20000 |
  sed -n 's/.*"hausdorff_pct": \([0-9.e+-]*\).*/\1/p')
awk -v h="$self" 'BEGIN { exit !(h < 1e-9) }' || fail "distance of a mesh to itself is $self%"
ASSETS=$(dirname "$0")/../assets
"$DECIMO" decimate "$ASSETS/torus-1600.off" "$W/torus.off" --criterion original --tolerance 0.01 \
  --stats "$W/ts.json" 2> "$W/summary.txt"
grep -q "error max" "$W/summary.txt" || fail "no error in the summary"
grep -q '"max_error"' "$W/ts.json" || fail "no max_error in --stats"
h=$("$DECIMO" distance "$ASSETS/torus-1600.off" "$W/torus.off" --json --samples 100000 |
  sed -n 's/.*"hausdorff_pct": \([0-9.e-]*\).*/\1/p')
awk -v h="$h" 'BEGIN { exit !(h > 0 && h <= 1.25) }' || fail "distance $h% beyond the 1% tolerance"
"$DECIMO" distance "$W/torus.off" "$W/torus.off" --colors "$W/c.ply" > /dev/null
grep -aq "property float distance" "$W/c.ply" || fail "--colors without a distance property"
set +e
"$DECIMO" distance "$W" "$W/torus.off" 2> "$W/err.txt"; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "is a directory" "$W/err.txt" || fail "distance on a directory exited $rc"
echo "cli end-to-end ok"
