#!/bin/sh
# The viewer's run against the CLI's on the same mesh: wall time the user waits in
# decimo-view (under Xvfb, software OpenGL) over the CLI's --stats seconds, and the frame
# rate during the run. Runs alternate viewer and CLI, PAIRS times per mesh, so a loaded
# machine slows both; printed are the median of the per-pair ratios and the ratio of the
# best runs (on a shared machine the best of several runs is the least disturbed one).
#   bench_viewer.sh DECIMO DECIMO_VIEW BENCH_DECIMATION [PAIRS] [--quick]
set -eu
DECIMO=$1 VIEW=$2 BENCH=$3 PAIRS=${4:-9} QUICK=${5:-}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
export XDG_CONFIG_HOME="$W/config"

if [ "$QUICK" = --quick ]; then
  "$DECIMO" generate disk 5000 "$W/disk.off" --seed 2 > /dev/null
  set -- "disk 5000|$W/disk.off||run"
else
  "$DECIMO" generate disk 200000 "$W/disk.off" --seed 2 > /dev/null
  "$BENCH" --write-torus "$W/torus.ply"
  set -- "disk 200000 (pathological, to the end)|$W/disk.off||run" \
         "torus 100k triangles (plane 0.001, to 15%)|$W/torus.ply|--tolerance 0.001 --target-ratio 0.15|run --target-ratio 0.15"
fi

echo "| mesh | CLI s (best / median) | viewer s (best / median) | viewer / CLI (median of pairs) | best / best | fps while running (median) |"
echo "|---|---|---|---|---|---|"
for case in "$@"; do
  name=${case%%|*} rest=${case#*|}
  mesh=${rest%%|*} rest=${rest#*|}
  opts=${rest%%|*} run=${rest#*|}
  printf 'wait 400\n%s\nquit\n' "$run" > "$W/script"
  : > "$W/pairs"
  i=0
  while [ $i -lt "$PAIRS" ]; do
    # shellcheck disable=SC2086 # opts are words
    "$DECIMO" decimate "$mesh" "$W/out.off" $opts --stats "$W/stats.json" --quiet
    cli=$(tr ',' '\n' < "$W/stats.json" | sed -n 's/.*"seconds": *\([0-9.e-]*\).*/\1/p')
    line=$(xvfb-run -a -s '-screen 0 1280x800x24' "$VIEW" "$mesh" --script "$W/script" | grep 'run removed')
    view=$(echo "$line" | sed 's/.* in \([0-9.]*\) s.*/\1/')
    fps=$(echo "$line" | sed 's/.* \([0-9.]*\) fps.*/\1/')
    echo "$cli $view $fps" >> "$W/pairs"
    i=$((i + 1))
  done
  sort -n -k1 "$W/pairs" | awk '{print $1}' > "$W/c"
  sort -n -k2 "$W/pairs" | awk '{print $2}' > "$W/v"
  awk '{print $2 / $1}' "$W/pairs" | sort -n > "$W/r"
  sort -n -k3 "$W/pairs" | awk '{print $3}' > "$W/f"
  median() { awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}' "$1"; }
  best_c=$(head -1 "$W/c") best_v=$(head -1 "$W/v")
  printf '| %s | %.3f / %.3f | %.3f / %.3f | %.3fx | %.3fx | %.1f |\n' "$name" "$best_c" \
    "$(median "$W/c")" "$best_v" "$(median "$W/v")" "$(median "$W/r")" \
    "$(echo "$best_v $best_c" | awk '{print $1 / $2}')" "$(median "$W/f")"
done
