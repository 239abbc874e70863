#!/bin/sh
# Bad paths, options that do not apply and bad regions: each gets exit 2, one line on
# stderr that names the path or option and the problem, and no output.
# Usage: cli_refusals.sh DECIMO ASSETS_DIR
set -u
DECIMO=$1
ASSETS=$2
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
status=0
SURF=$ASSETS/bracket.off
PLANAR=$ASSETS/robust-disk-2000.off
VOL=$ASSETS/ball-800.mesh

# expect NAME "TEXT THE MESSAGE MUST HOLD" COMMAND...
expect() {
  name=$1 want=$2
  shift 2
  "$@" > /dev/null 2> "$WORK/err" < /dev/null
  rc=$?
  lines=$(wc -l < "$WORK/err")
  if [ "$rc" -ne 2 ]; then echo "FAIL $name: exit $rc, expected 2"; cat "$WORK/err"; status=1; return; fi
  if [ "$lines" -ne 1 ]; then echo "FAIL $name: $lines stderr lines"; cat "$WORK/err"; status=1; return; fi
  if ! grep -qF -- "$want" "$WORK/err"; then echo "FAIL $name: message lacks '$want'"; cat "$WORK/err"; status=1; return; fi
  if ls "$WORK" | grep -q '^out'; then echo "FAIL $name: output written"; status=1; rm -f "$WORK"/out*; return; fi
  echo "ok $name: $(cat "$WORK/err")"
}

mkdir "$WORK/dir.off"
mkfifo "$WORK/fifo.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' > "$WORK/truncated.off"
expect input-directory "$WORK/dir.off: is a directory" "$DECIMO" decimate "$WORK/dir.off" "$WORK/out.off"
expect input-fifo "$WORK/fifo.off: is a FIFO" "$DECIMO" decimate "$WORK/fifo.off" "$WORK/out.off"
expect info-directory "$WORK/dir.off: is a directory" "$DECIMO" info "$WORK/dir.off"
expect check-directory "$WORK/dir.off: is a directory" "$DECIMO" check "$WORK/dir.off"
expect input-missing "$WORK/none.off: cannot open" "$DECIMO" decimate "$WORK/none.off" "$WORK/out.off"
# The output is checked before the input is read: a broken input is not even looked at.
expect output-dir-missing "$WORK/no/out.off: output directory $WORK/no does not exist" \
  "$DECIMO" decimate "$WORK/truncated.off" "$WORK/no/out.off"
expect output-is-directory "output is a directory" "$DECIMO" decimate "$SURF" "$WORK"
expect output-extension "surface output needs" "$DECIMO" decimate "$WORK/truncated.off" "$WORK/out.mesh"
expect stats-dir-missing "$WORK/no/s.json: output directory" "$DECIMO" decimate "$SURF" "$WORK/out.off" --stats "$WORK/no/s.json"
expect snapshot-dir-missing "output directory" "$DECIMO" snapshot "$SURF" "$WORK/no/out.png"
expect snapshot-compare-volume "not tet meshes" "$DECIMO" snapshot "$VOL" "$WORK/out.png" --compare "$SURF"
expect snapshot-criterion-no-steps "--fill need --steps" "$DECIMO" snapshot "$SURF" "$WORK/out.png" --criterion plane
expect snapshot-overlay-no-steps "--overlay draws a removal: it needs --steps" "$DECIMO" snapshot "$SURF" "$WORK/out.png" --overlay loop
expect snapshot-tet-criterion "--fill apply to surfaces" "$DECIMO" snapshot "$VOL" "$WORK/out.png" --steps 3 --criterion plane
expect snapshot-surface-clip "--clip applies to tetrahedral meshes" "$DECIMO" snapshot "$SURF" "$WORK/out.png" --clip x
expect info-boundary-surface "--boundary writes a tet mesh's boundary surface" "$DECIMO" info "$SURF" --boundary "$WORK/out.off"
expect info-weld-tets "--weld applies to surfaces" "$DECIMO" info "$VOL" --weld
expect check-weld-tets "--weld applies to surfaces" "$DECIMO" check "$VOL" --weld
expect check-reference-kind "the reference must be a surface like the mesh checked" "$DECIMO" check "$SURF" --reference "$VOL"
expect snapshot-error-map-missing "missing.off" "$DECIMO" snapshot "$SURF" "$WORK/out.png" --error-map "$WORK/missing.off"

# Options that do not apply to the input's kind.
expect tet-plane "--criterion plane does not apply to a tetrahedral mesh" "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --criterion plane
expect tet-original "--criterion original does not apply" "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --criterion original
expect tet-boundary "--boundary-tolerance does not apply" "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --boundary-tolerance 0.01
expect tet-tolerance "--tolerance applies to tets with --criterion scalar only" "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --tolerance 0.01
expect tet-min-dihedral-alone "--min-dihedral needs --criterion quality" "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --min-dihedral 10
expect tet-criterion-plane "--criterion plane does not apply" "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --criterion quality,plane
expect tet-scalar-no-field "ball-800.mesh: criterion 'scalar' needs a one-component point field" "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --criterion scalar
expect surface-increase "--allow-element-increase applies to tetrahedral meshes only" "$DECIMO" decimate "$SURF" "$WORK/out.off" --allow-element-increase
expect surface-min-dihedral "--min-dihedral applies to tetrahedral meshes only" "$DECIMO" decimate "$SURF" "$WORK/out.off" --min-dihedral 10
expect surface-criterion-list "surfaces take one of" "$DECIMO" decimate "$SURF" "$WORK/out.off" --criterion plane,original
expect check-delaunay-surface "--delaunay applies to planar and tetrahedral meshes" "$DECIMO" check "$SURF" --delaunay

# Regions: each error names the region and the field.
region() { printf '%s' "$2" > "$WORK/$1.json"; echo "$WORK/$1.json"; }
expect region-inverted "region 0 ('lid'): box is inverted (box.min.y > box.max.y)" "$DECIMO" decimate "$SURF" "$WORK/out.off" \
  --regions "$(region inverted '{"regions":[{"name":"lid","box":{"min":[0,1,0],"max":[1,0,1]}}]}')"
expect region-empty "region 0 ('dot'): box is empty" "$DECIMO" decimate "$SURF" "$WORK/out.off" \
  --regions "$(region empty '{"regions":[{"name":"dot","box":{"min":[1,1,1],"max":[1,1,1]}}]}')"
expect region-radius "region 1: sphere.radius must be positive" "$DECIMO" decimate "$SURF" "$WORK/out.off" \
  --regions "$(region radius '{"regions":[{"vertices":[1]},{"sphere":{"center":[0,0,0],"radius":-1}}]}')"
expect region-id "region 0 ('far'): vertex id 99999999 is out of range" "$DECIMO" decimate "$SURF" "$WORK/out.off" \
  --regions "$(region id '{"regions":[{"name":"far","vertices":[3,99999999]}]}')"
expect region-key "region 0: unknown key \"tolerence\"" "$DECIMO" decimate "$SURF" "$WORK/out.off" \
  --regions "$(region key '{"regions":[{"vertices":[3],"tolerence":0.1}]}')"
expect region-box-key "region 0: box: unknown key \"maximum\"" "$DECIMO" decimate "$SURF" "$WORK/out.off" \
  --regions "$(region boxkey '{"regions":[{"box":{"min":[0,0,0],"maximum":[1,1,1]}}]}')"
expect region-criterion "region 0: unknown criterion 'flat'" "$DECIMO" decimate "$SURF" "$WORK/out.off" \
  --regions "$(region crit '{"regions":[{"vertices":[3],"criterion":"flat"}]}')"
expect region-tet-criterion "region 0: criterion 'plane' does not apply to tetrahedral meshes" "$DECIMO" decimate "$VOL" "$WORK/out.mesh" \
  --regions "$(region tet '{"regions":[{"vertices":[3],"criterion":"plane"}]}')"
expect region-file-directory "$WORK/dir.off: is a directory" "$DECIMO" decimate "$SURF" "$WORK/out.off" --regions "$WORK/dir.off"

# Parallel rounds: --threads belongs to them, and they cannot carry the original points.
expect threads-without-rounds "--threads needs --order rounds" "$DECIMO" decimate "$PLANAR" "$WORK/out.off" --threads 2
expect threads-zero "--threads: Value 0 not in range 1 to 1024" "$DECIMO" decimate "$PLANAR" "$WORK/out.off" --order rounds --threads 0
expect rounds-original "--order rounds does not work with --criterion original" \
  "$DECIMO" decimate "$SURF" "$WORK/out.off" --order rounds --criterion original
expect tet-quadric "--criterion quadric does not apply" "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --criterion quadric
expect greedy-rounds-original "--order priority --threads does not work with --criterion original" \
  "$DECIMO" decimate "$SURF" "$WORK/out.off" --order priority --threads 2 --criterion original
expect greedy-rounds-tets "--threads with --order priority applies to surface and planar meshes" \
  "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --order priority --threads 2
# Options that would change nothing are refused rather than ignored.
expect planar-min-angle "--min-angle applies to 3D surfaces: planar input keeps its Delaunay fill" \
  "$DECIMO" decimate "$PLANAR" "$WORK/out.off" --min-angle 20
expect planar-fill "--fill applies to 3D surfaces" "$DECIMO" decimate "$PLANAR" "$WORK/out.off" --fill best
expect planar-feature-angle "--feature-angle applies to 3D surfaces" \
  "$DECIMO" decimate "$PLANAR" "$WORK/out.off" --feature-angle 40
expect planar-normal-change "--max-normal-change applies to 3D surfaces" \
  "$DECIMO" decimate "$PLANAR" "$WORK/out.off" --max-normal-change 45
expect surface-scalar-property "--scalar-property needs --criterion scalar" \
  "$DECIMO" decimate "$SURF" "$WORK/out.off" --scalar-property height
expect surface-scalar-threshold "--scalar-threshold needs --criterion scalar" \
  "$DECIMO" decimate "$SURF" "$WORK/out.off" --scalar-threshold 0.5
# The mean is over the area samples: none would print a mean of 0.
expect distance-no-samples "--samples" "$DECIMO" distance "$SURF" "$SURF" --samples 0
expect seed-without-shuffle "--seed needs --order shuffle" "$DECIMO" decimate "$SURF" "$WORK/out.off" --seed 4
expect generate-dense-cube "--dense-circle applies to the disk" "$DECIMO" generate cube 100 "$WORK/out.node" --dense-circle 10
expect generate-dense-too-many "--dense-circle 200 is more than the 100 points" "$DECIMO" generate disk 100 "$WORK/out.off" --dense-circle 200
expect priority-tets "--order priority applies to surface and planar meshes (tets: queue, shuffle or rounds)" \
  "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --order priority
expect rounds-scalar-tets "--order rounds does not work with --criterion scalar" \
  "$DECIMO" decimate "$VOL" "$WORK/out.mesh" --order rounds --criterion scalar

# The summary line: removals by path, vertices per region.
"$DECIMO" decimate "$PLANAR" "$WORK/ok.off" \
  --regions "$(region ok '{"regions":[{"name":"core","sphere":{"center":[0,0,0],"radius":0.3},"frozen":true}]}')" 2> "$WORK/err"
if ! grep -Eq 'paths: delaunay [0-9]+, fallback [0-9]+, collapse 0; regions: core [1-9][0-9]* vertices' "$WORK/err"; then
  echo "FAIL summary line: $(cat "$WORK/err")"; status=1
else
  echo "ok summary: $(tail -1 "$WORK/err")"
fi
# default_is WHAT SAME OTHER: the default run to a target (tgt-default.off) is the run with
# the options SAME, not the one with OTHER.
default_is() {
  # shellcheck disable=SC2086
  "$DECIMO" decimate "$SURF" "$WORK/tgt-same.off" --target-ratio 0.3 $2 --quiet
  # shellcheck disable=SC2086
  "$DECIMO" decimate "$SURF" "$WORK/tgt-other.off" --target-ratio 0.3 $3 --quiet
  if ! cmp -s "$WORK/tgt-default.off" "$WORK/tgt-same.off" || cmp -s "$WORK/tgt-default.off" "$WORK/tgt-other.off"; then
    echo "FAIL target $1: a run to a target without a tolerance did not take $2"; status=1
  else
    echo "ok target $1: $2 by default"
  fi
}
"$DECIMO" decimate "$SURF" "$WORK/tgt-default.off" --target-ratio 0.3 --quiet
# A surface run to a target with no tolerance goes cheapest first (DESIGN.md section 4): the
# default order is then priority, not the input-order queue ...
default_is order "--order priority --threads 2" "--order queue"
# ... priced by the error quadrics (README: a third to a half of plane's Hausdorff distance).
default_is criterion "--criterion quadric" "--criterion plane"
# ... in greedy rounds on every core, which a mesh large enough for parts shows: a wavy
# 120 x 120 height field (14400 vertices). The same mesh as on 2 threads, another than the
# one-at-a-time greedy order's.
awk 'BEGIN { n = 120; print "OFF"; print n * n, 2 * (n - 1) * (n - 1), 0
  for (j = 0; j < n; ++j) for (i = 0; i < n; ++i) print i / n, j / n, 0.05 * sin(9 * i / n) * cos(7 * j / n)
  for (j = 0; j + 1 < n; ++j) for (i = 0; i + 1 < n; ++i) { a = j * n + i
    print 3, a, a + 1, a + n + 1; print 3, a, a + n + 1, a + n } }' > "$WORK/wavy.off"
SURF=$WORK/wavy.off
"$DECIMO" decimate "$SURF" "$WORK/tgt-default.off" --target-ratio 0.3 --quiet --stats "$WORK/tgt.json"
default_is threads "--order priority --threads 2 --criterion quadric" "--order priority --criterion quadric"
grep -q '"parallel_removed": *[1-9]' "$WORK/tgt.json" || { echo "FAIL target threads: no removal in parallel parts"; status=1; }
exit $status
