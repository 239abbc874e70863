#!/bin/sh
# `--criterion guided` against the targets of issue 12, side by side: for each mesh and
# vertex reduction, Decimo's guided run to the target (greedy rounds on every core, then
# measured distances) alternated with vtkDecimatePro (PreserveTopology on), best of N
# each, and vtkQuadricDecimation once; then every output's two-sided Hausdorff and mean
# distance (`decimo distance`, 200k samples a side) and whether it kept the input's
# genus, boundary loops and manifold edges. The target: Hausdorff no worse than the best
# peer that kept the topology and reached the count, mean no worse than vtkDecimatePro's,
# time no more than vtkDecimatePro's. Decimo's seconds are those it reports (setup and
# decimation), the peers' those of their Update() call.
#
# Usage: [REDUCTIONS="0.85 0.95"] [N=3] [ARGS="--criterion guided"] \
#        tests/bench/surface_vs_vtk.sh build/app/decimo MESH.off...
# Needs Debian's python3-vtk9 (/usr/bin/python3). CGAL's demo meshes:
# tar xzf /usr/share/doc/libcgal-dev/data.tar.gz (package libcgal-demo).
set -eu
DECIMO=$1
shift
HERE=$(cd "$(dirname "$0")" && pwd)
if ! /usr/bin/python3 -c "import vtk" 2>/dev/null; then
    echo "surface_vs_vtk: needs python3-vtk9 (import vtk under /usr/bin/python3)" >&2
    exit 1
fi
REDUCTIONS=${REDUCTIONS:-"0.85 0.95"}
N=${N:-3}
ARGS=${ARGS:-"--criterion guided"}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

seconds() { # mesh, kept ratio -> the seconds Decimo reports, output in $TMP/d.off
    # shellcheck disable=SC2086
    "$DECIMO" decimate "$1" "$TMP/d.off" --target-ratio "$2" --stats "$TMP/stats.json" \
        $ARGS >/dev/null 2>&1
    sed -n 's/.*"seconds": *\([0-9.e-]*\).*/\1/p' "$TMP/stats.json"
}
least() { tr ' ' '\n' | grep . | sort -g | head -n 1 | awk '{printf "%.4f", $1}'; }
topology() { # vertices genus/loops/non-manifold edges
    "$DECIMO" info "$1" | awk '/^genus:/{g=$2} /^boundary_loops:/{b=$2}
      /^non_manifold_edges:/{n=$2} /^vertices:/{v=$2} END{printf "%s %s/%s/%s", v, g, b, n}'
}
measure() { # input, output -> "hausdorff% mean%"
    "$DECIMO" distance "$1" "$2" --samples 200000 --json |
        /usr/bin/python3 -c 'import json,sys; j=json.load(sys.stdin); print("%.4f %.5f" % (j["hausdorff_pct"], j["mean_pct"]))'
}
column() { # label, output, seconds, input topology -> a table row's cells
    t=$(topology "$2")
    kept=no
    [ "${t#* }" = "$4" ] && kept=yes
    m=$(measure "$mesh" "$2")
    printf ' %s %s s, %s / %s, %s (%s) |' "$1" "$3" "${m%% *}" "${m#* }" "${t%% *} vertices" "$kept"
}

printf '| mesh | reduction | Decimo (%s): s, Hausdorff / mean %%, vertices (topology kept) | vtkDecimatePro | vtkQuadricDecimation | Decimo s / Pro s |\n' "$ARGS"
printf '|---|---|---|---|---|---|\n'
for mesh in "$@"; do
    in_topo=$(topology "$mesh" | cut -d' ' -f2)
    for r in $REDUCTIONS; do
        keep=$(/usr/bin/python3 -c "print(round(1 - $r, 6))")
        d="" p=""
        i=0
        while [ "$i" -lt "$N" ]; do
            d="$d $(seconds "$mesh" "$keep")"
            out=$(/usr/bin/python3 "$HERE/vtk_decimate.py" pro "$mesh" "$TMP/p.ply" "$r")
            p="$p ${out%% *}"
            i=$((i + 1))
        done
        d=$(echo $d | least) p=$(echo $p | least)
        out=$(/usr/bin/python3 "$HERE/vtk_decimate.py" quadric "$mesh" "$TMP/q.ply" "$r")
        q=$(echo "${out%% *}" | least)
        row="| $(basename "$mesh") | $r |"
        row="$row$(column "" "$TMP/d.off" "$d" "$in_topo")"
        row="$row$(column "" "$TMP/p.ply" "$p" "$in_topo")"
        row="$row$(column "" "$TMP/q.ply" "$q" "$in_topo")"
        echo "$row $(echo "$d $p" | awk '{printf "%.2fx", $1 / $2}') |"
    done
done
