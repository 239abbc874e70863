#!/bin/sh
# The default surface run to a target against meshoptimizer's meshopt_simplify (issue 15:
# within 3x of its time), side by side: for each mesh and kept ratio, runs alternated,
# best of N each (the machines here are shared and noisy). Decimo's seconds are those it
# reports (setup and decimation, not reading or writing), meshoptimizer's those of the
# meshopt_simplify call (meshopt_peer, built when libmeshoptimizer-dev is installed). With
# OLD set to another decimo binary, that one runs in the same alternation, to compare a
# change side by side.
#
# Usage: [OLD=old/decimo] [RATIOS="0.15 0.05"] [N=7] \
#        tests/bench/surface_vs_meshopt.sh build/app/decimo MESH.off...
# CGAL's demo meshes: tar xzf /usr/share/doc/libcgal-dev/data.tar.gz (package libcgal-demo).
set -eu
DECIMO=$1
shift
MESHOPT=$(dirname "$DECIMO")/../tests/bench/meshopt_peer
if [ ! -x "$MESHOPT" ]; then
    echo "surface_vs_meshopt: $MESHOPT is missing (install libmeshoptimizer-dev and rebuild)" >&2
    exit 1
fi
RATIOS=${RATIOS:-"0.15 0.05"}
N=${N:-7}
OLD=${OLD:-}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

seconds() { # decimo binary, mesh, ratio, extra options -> the seconds it reports
    bin=$1 mesh=$2 ratio=$3
    shift 3
    # From --stats, to the microsecond: the summary line's milliseconds made the small
    # mesh's ratio jump by a tenth.
    "$bin" decimate "$mesh" "$TMP/out.off" --target-ratio "$ratio" --stats "$TMP/stats.json" \
        "$@" >/dev/null 2>&1
    sed -n 's/.*"seconds": *\([0-9.e-]*\).*/\1/p' "$TMP/stats.json"
}
least() { tr ' ' '\n' | grep . | sort -g | head -n 1 | awk '{printf "%.4f", $1}'; }
ratio() { echo "$1 $2" | awk '{printf "%.2fx", $1 / $2}'; }

if [ -n "$OLD" ]; then
    printf '| mesh | kept | default s | one thread s | meshopt s | default / meshopt | old s | old / meshopt |\n'
    printf '|---|---|---|---|---|---|---|---|\n'
else
    printf '| mesh | kept | default s | one thread s | meshopt s | default / meshopt |\n'
    printf '|---|---|---|---|---|---|\n'
fi
for mesh in "$@"; do
    for r in $RATIOS; do
        d="" one="" m="" o=""
        i=0
        while [ "$i" -lt "$N" ]; do
            d="$d $(seconds "$DECIMO" "$mesh" "$r")"
            one="$one $(seconds "$DECIMO" "$mesh" "$r" --order priority --threads 1)"
            m="$m $("$MESHOPT" "$mesh" "$TMP/meshopt.off" "$r")"
            if [ -n "$OLD" ]; then o="$o $(seconds "$OLD" "$mesh" "$r")"; fi
            i=$((i + 1))
        done
        d=$(echo $d | least) one=$(echo $one | least) m=$(echo $m | least)
        row="| $(basename "$mesh") | $r | $d | $one | $m | $(ratio "$d" "$m")"
        if [ -n "$OLD" ]; then
            o=$(echo $o | least)
            row="$row | $o | $(ratio "$o" "$m")"
        fi
        echo "$row |"
    done
done
