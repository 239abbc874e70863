#!/bin/sh
# decimo figures --quick writes all eleven of chapter 7's figures, and each shows plotted
# data (coloured pixels in the left part of its plot area, away from the legend).
#   cli_figures.sh DECIMO IMAGE_EXTENT
set -eu
DECIMO=$1 EXTENT=$2
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
env -u DISPLAY "$DECIMO" figures "$W/figs" --quick --quiet || fail "decimo figures --quick"
for k in 1 2 3 4 5 6 7 8 9 10 11; do
  f="$W/figs/figure-7-$k.png"
  [ -s "$f" ] || fail "no figure-7-$k.png"
  # The plot area of a 1000x640 figure is x 90..970, y 50..554 (plot.cpp's margins).
  box=$("$EXTENT" "$f" 92 52 600 550 --colourful)
  [ "$box" != empty ] || fail "figure-7-$k.png shows no data"
  echo "figure-7-$k.png: data in $box"
done
# A file in the way is refused, and nothing is written.
touch "$W/file"
if "$DECIMO" figures "$W/file" --quick --quiet 2> "$W/err"; then fail "figures into a file"; fi
grep -q "not a directory" "$W/err" || fail "refusal message: $(cat "$W/err")"
echo "figures ok"
