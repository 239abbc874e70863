#!/bin/sh
# Decimates every surface mesh found under the given directories (e.g. CGAL's demo data:
# `tar xzf /usr/share/doc/libcgal-dev/data.tar.gz` from Debian's libcgal-demo) and prints
# a table: faces in and out, non-manifold edges, pinch vertices, reoriented faces and side
# faces before and after, the exit codes of decimate and of check --reference.
# Usage: real_meshes.sh DECIMO DIR... (extra decimate options in DECIMATE_OPTS)
set -u
DECIMO=$1
shift
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
field() { sed -n "s/^$1: //p" "$2"; }
printf '%-32s %9s %9s %7s %7s %7s %7s %7s %5s %5s %7s\n' mesh faces_in faces_out nm_edges nm_out pinch flipped side dec check seconds
find "$@" -type f \( -name '*.off' -o -name '*.obj' -o -name '*.ply' -o -name '*.stl' \) | sort | while read -r f; do
  "$DECIMO" info "$f" > "$WORK/in.txt" 2> /dev/null || continue
  [ "$(field kind "$WORK/in.txt")" = surface ] || continue
  ext=${f##*.}
  [ "$ext" = stl ] && ext=off
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086
  "$DECIMO" decimate "$f" "$WORK/out.$ext" --quiet ${DECIMATE_OPTS:-} 2> "$WORK/err"
  dec=$?
  t1=$(date +%s.%N)
  if [ $dec -eq 0 ]; then
    "$DECIMO" info "$WORK/out.$ext" > "$WORK/out.txt" 2>&1
    "$DECIMO" check "$WORK/out.$ext" --reference "$f" --quiet > /dev/null 2>&1
    chk=$?
    out_faces=$(field faces "$WORK/out.txt")
    nm_out=$(field non_manifold_edges "$WORK/out.txt")
  else
    chk=-; out_faces=-; nm_out=-
  fi
  printf '%-32s %9s %9s %7s %7s %7s %7s %7s %5s %5s %7.2f\n' "$(basename "$f")" \
    "$(field faces "$WORK/in.txt")" "$out_faces" "$(field non_manifold_edges "$WORK/in.txt")" "$nm_out" \
    "$(field pinch_vertices "$WORK/in.txt")" "$(field reoriented_faces "$WORK/in.txt")" \
    "$(field side_faces "$WORK/in.txt")" "$dec" "$chk" "$(echo "$t1 - $t0" | bc)"
  [ $dec -ne 0 ] && sed 's/^/    /' "$WORK/err"
done
