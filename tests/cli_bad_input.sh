#!/bin/sh
# Every file in the bad-input corpus: exit 2, exactly one line on stderr naming the file,
# no output written, the input untouched.
set -u
DECIMO=$1
CORPUS=$2
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
status=0
for f in "$CORPUS"/*; do
  sum_before=$(md5sum "$f" | cut -d' ' -f1)
  # An output of the input's kind, so that the input's own problem is the one reported.
  case "$f" in *.node|*.ele|*.mesh|*.vtk|*.msh) out="$WORK/out.mesh" ;; *) out="$WORK/out.off" ;; esac
  for cmd in decimate info check snapshot; do
    case $cmd in
      decimate) "$DECIMO" decimate "$f" "$out" --quiet 2> "$WORK/err"; rc=$? ;;
      info) "$DECIMO" info "$f" > /dev/null 2> "$WORK/err"; rc=$? ;;
      check) "$DECIMO" check "$f" > /dev/null 2> "$WORK/err"; rc=$? ;;
      snapshot) env -u DISPLAY "$DECIMO" snapshot "$f" "$WORK/out.off" --quiet 2> "$WORK/err"; rc=$? ;;
    esac
    lines=$(wc -l < "$WORK/err")
    if [ "$rc" -ne 2 ]; then echo "FAIL $cmd $f: exit $rc, expected 2"; status=1; fi
    if [ "$lines" -ne 1 ]; then echo "FAIL $cmd $f: $lines stderr lines"; cat "$WORK/err"; status=1; fi
    if ! grep -q "$(basename "$f")" "$WORK/err"; then echo "FAIL $cmd $f: message does not name the file"; status=1; fi
    if [ -e "$out" ] || [ -e "$WORK/out.off" ]; then echo "FAIL $cmd $f: output written"; status=1; rm -f "$out" "$WORK/out.off"; fi
    if ls "$WORK" | grep -q tmp; then echo "FAIL $cmd $f: temporary file left"; status=1; fi
  done
  [ "$(md5sum "$f" | cut -d' ' -f1)" = "$sum_before" ] || { echo "FAIL $f modified"; status=1; }
  echo "ok $(basename "$f"): $(cat "$WORK/err")"
done
exit $status
