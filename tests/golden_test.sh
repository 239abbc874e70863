#!/bin/sh
# One golden case: render with `decimo snapshot` (headless, DISPLAY unset) and compare.
#   golden_test.sh DECIMO IMAGE_DIFF REPO OUTDIR NAME
set -eu
DECIMO=$1 DIFF=$2 REPO=$3 OUT=$4 NAME=$5
line=$(grep "^$NAME |" "$REPO/tests/golden_cases.txt")
input=$(echo "$line" | cut -d'|' -f2 | xargs)
opts=$(echo "$line" | cut -d'|' -f3)
mkdir -p "$OUT"
# Paths in the options (--compare, --error-map) are relative to the repository, as the
# input is.
cd "$REPO"
# shellcheck disable=SC2086
env -u DISPLAY "$DECIMO" snapshot "$REPO/$input" "$OUT/$NAME.png" --quiet $opts
exec "$DIFF" "$REPO/tests/golden/$NAME.png" "$OUT/$NAME.png" "$OUT/$NAME.diff.png"
