#!/bin/sh
# Surface decimation against the peers users would pick instead (issue 12), side by side
# in one run: for each mesh and vertex reduction, Decimo with `original` (thesis fill
# without features, best fill without features, best fill with features: the default)
# and with `quadric` (with and without features) and `plane` (the thesis's), each of those
# two also on 2 threads (greedy rounds: quadric's is the default run to a target, on all
# cores, the same mesh for any count), `guided` on 2 threads (its quadric part in greedy
# rounds; tests/bench/surface_vs_vtk.sh times it against vtkDecimatePro side by side),
# and, when Debian's
# python3-vtk9 is installed, vtkDecimatePro (PreserveTopology on) and vtkQuadricDecimation;
# when the build has meshopt_peer (libmeshoptimizer-dev installed), meshopt_simplify with
# the border locked.
# Each output is measured by `decimo distance` (two-sided, 200k samples per side) and
# `decimo info` (genus, boundary loops, non-manifold edges against the input's).
#
# Usage: tests/bench/surface_peers.sh build/app/decimo MESH.off... (REDUCTIONS="0.85 0.95")
# CGAL's demo meshes: tar xzf /usr/share/doc/libcgal-dev/data.tar.gz (package libcgal-demo).
set -eu
DECIMO=$1
shift
HERE=$(cd "$(dirname "$0")" && pwd)
REDUCTIONS=${REDUCTIONS:-"0.85 0.95"}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
have_vtk=0
if /usr/bin/python3 -c "import vtk" 2>/dev/null; then have_vtk=1; fi
MESHOPT=$(dirname "$DECIMO")/../tests/bench/meshopt_peer

topology() { # genus/boundary loops/non-manifold edges of a surface file
  "$DECIMO" info "$1" | awk '/^genus:/{g=$2} /^boundary_loops:/{b=$2} /^non_manifold_edges:/{n=$2} /^vertices:/{v=$2}
    END{printf "%s %s/%s/%s", v, g, b, n}'
}
measure() { # IN OUT -> hausdorff% mean%
  "$DECIMO" distance "$1" "$2" --samples 200000 --json |
    /usr/bin/python3 -c 'import json,sys; j=json.load(sys.stdin); print("%.4f %.5f" % (j["hausdorff_pct"], j["mean_pct"]))'
}

printf '| mesh | reduction | method | vertices | seconds | Hausdorff %% diag | mean %% diag | topology (genus/loops/non-manifold) kept |\n'
printf '|---|---|---|---|---|---|---|---|\n'
for mesh in "$@"; do
  name=$(basename "$mesh" .off)
  in_topo=$(topology "$mesh" | cut -d' ' -f2)
  for r in $REDUCTIONS; do
    keep=$(/usr/bin/python3 -c "print(round(1 - $r, 6))")
    row() { # method out seconds
      set -- "$1" "$2" "$3" "$(topology "$2")"
      v=${4%% *}
      t=${4#* }
      kept=no
      [ "$t" = "$in_topo" ] && kept=yes
      m=$(measure "$mesh" "$2")
      printf '| %s | %s | %s | %s | %s | %s | %s | %s (%s) |\n' "$name" "$r" "$1" "$v" "$3" \
        "${m%% *}" "${m#* }" "$kept" "$t"
    }
    O="--criterion original"
    variants="thesis:$O --fill delaunay --feature-angle 180|best:$O --fill best --feature-angle 180|best+features:$O --fill best|quadric one at a time:--criterion quadric|quadric-no-features:--criterion quadric --feature-angle 180|plane:--criterion plane|quadric 2 threads (the default to a target):--criterion quadric --threads 2|plane 2 threads:--criterion plane --threads 2|guided 2 threads:--criterion guided --threads 2"
    # The peers move an open surface's boundary too; at 95% the boundary alone can hold
    # more than the vertex count (mech-holes-shark: 304 of 5246), so Decimo also runs with
    # boundary decimation (within 0.2% of the diagonal of the boundary's chords).
    case "$in_topo" in */0/*) ;; *) variants="$variants|best+features+boundary:$O --fill best --boundary-tolerance 0.002|quadric+boundary:--criterion quadric --boundary-tolerance 0.002" ;; esac
    IFS='|'
    # shellcheck disable=SC2086
    set -- $variants
    unset IFS
    for variant in "$@"; do
      label=${variant%%:*}
      # shellcheck disable=SC2086
      secs=$("$DECIMO" decimate "$mesh" "$TMP/d.off" --order priority \
              --target-ratio "$keep" ${variant#*:} 2>&1 | sed -n 's/.* in \([0-9.]*\) s.*/\1/p' | tail -1)
      row "decimo $label" "$TMP/d.off" "$secs"
    done
    if [ $have_vtk = 1 ]; then
      for kind in pro quadric; do
        out=$(/usr/bin/python3 "$HERE/vtk_decimate.py" $kind "$mesh" "$TMP/p.ply" "$r")
        row "vtk $kind" "$TMP/p.ply" "${out%% *}"
      done
    fi
    if [ -x "$MESHOPT" ]; then
      secs=$("$MESHOPT" "$mesh" "$TMP/m.off" "$keep")
      row "meshoptimizer" "$TMP/m.off" "$secs"
    fi
  done
done
[ $have_vtk = 1 ] || echo "(python3-vtk9 not installed: peers skipped)"
