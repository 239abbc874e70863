#!/bin/sh
# decimo-view under Xvfb, driven by scripts (and one real click with xdotool).
#   gui_test.sh DECIMO_VIEW DECIMO IMAGE_DIFF REPO CASE
set -eu
VIEW=$1 DECIMO=$2 DIFF=$3 REPO=$4 CASE=$5
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
export XDG_CONFIG_HOME="$W/config" # never touch the user's settings
DISK="$REPO/assets/robust-disk-2000.off"
EXTENT="$(dirname "$DIFF")/image_extent"
fail() { echo "FAIL: $*"; exit 1; }
xrun() { xvfb-run -a -s '-screen 0 1280x800x24' "$@"; }
count_vertices() { sed -n 2p "$1" | cut -d' ' -f1; }
region_ids() { tr -d ' \n' < "$1" | sed 's/.*"vertices":\[\([0-9,]*\)\].*/\1/' | tr ',' ' '; }
# Every vertex of the frozen region in REGIONS is still in OUT, found by its coordinate line
# in IN (vertex id + FIRST is its line number); prints how many there were.
check_survivors() {
  regions=$1 in=$2 out=$3 first=$4 k=0
  for id in $(region_ids "$regions"); do
    line=$(sed -n "$((id + first))p" "$in")
    grep -qxF -e "$line" "$out" || fail "frozen vertex $id ($line) was removed"
    k=$((k + 1))
  done
  echo "$k"
}

# Opens the disk with a script that writes the panel items' centres, waits FRAMES frames
# and saves $W/out.off; meanwhile ACTIONS (shell run in the display, with $win the window
# and `at LABEL` the centre of an item) drive the real window with xdotool.
drive_view() {
  frames=$1 actions=$2
  printf 'dump-buttons %s\nwait %s\nsave %s\nquit\n' "$W/buttons.txt" "$frames" "$W/out.off" > "$W/s"
  xvfb-run -a -s '-screen 0 1280x800x24' env BUTTONS="$W/buttons.txt" sh -c "
    at() { grep \"^\$1\$(printf '\\t')\" \"\$BUTTONS\" | cut -f2,3 | tr '\\t' ' '; }
    '$VIEW' '$DISK' --script '$W/s' &
    pid=\$!
    for i in \$(seq 100); do [ -s \"\$BUTTONS\" ] && break; sleep 0.1; done
    win=\$(xdotool search --sync --name 'decimo-view' | head -1)
    xdotool windowfocus --sync \$win
    $actions
    wait \$pid"
}

case $CASE in
open_step_undo_save)
  cat > "$W/s" <<EOS
open $DISK
step 30
undo 10
redo 2
save $W/out.off
quit
EOS
  xrun "$VIEW" --script "$W/s"
  [ "$(count_vertices "$W/out.off")" -eq $((2000 - 22)) ] || fail "expected 1978 vertices, got $(count_vertices "$W/out.off")"
  "$DECIMO" check "$W/out.off" --reference "$DISK" --delaunay > /dev/null || fail "saved mesh invalid"
  ;;
run_then_undo)
  # A run goes on the worker thread; afterwards its removals must undo one by one, and
  # the saved mesh must be valid and still Delaunay.
  cat > "$W/s" <<EOS
run --target-vertices 1000
undo 25
save $W/out.off
quit
EOS
  xrun "$VIEW" "$DISK" --script "$W/s"
  [ "$(count_vertices "$W/out.off")" -eq 1025 ] || fail "expected 1025 vertices, got $(count_vertices "$W/out.off")"
  "$DECIMO" check "$W/out.off" --reference "$DISK" --delaunay > /dev/null || fail "saved mesh invalid"
  ;;
region_freeze)
  # Freeze a screen rectangle, run to the end, and check every frozen vertex survived.
  cat > "$W/s" <<EOS
select-rect 600 250 800 450
region freeze
save-regions $W/regions.json
run
save $W/out.off
quit
EOS
  xrun "$VIEW" "$DISK" --script "$W/s"
  n=$(check_survivors "$W/regions.json" "$DISK" "$W/out.off" 3)
  [ "$n" -gt 20 ] || fail "only $n vertices were selected"
  left=$(count_vertices "$W/out.off")
  [ "$left" -lt $((n + 200)) ] || fail "the run did not decimate the rest ($left vertices left)"
  echo "$n frozen vertices survived; $left vertices left"
  ;;
phase_step_screenshot)
  cat > "$W/s" <<EOS
dump-buttons $W/b.txt
step 24
screenshot $W/before.png
phase-step
screenshot $W/phase1.png
phase-step
screenshot $W/phase2.png
quit
EOS
  xrun "$VIEW" "$DISK" --script "$W/s"
  # Phase 1 must show something the plain view does not (stacks, zoomed loop), and Phase 2
  # must differ from Phase 1 (Interior members turned Valid).
  if "$DIFF" "$W/before.png" "$W/phase1.png" "$W/d1.png" --max-pixels 500 > /dev/null; then fail "phase 1 looks like the plain view"; fi
  if "$DIFF" "$W/phase1.png" "$W/phase2.png" "$W/d2.png" --max-pixels 50 > /dev/null; then fail "phase 2 looks like phase 1"; fi
  # The Valid stack is tinted (scene.cpp's stack_color, 0.80 0.93 0.80): its pixels show in
  # the Phase 1 picture, between the panels (the View panel's legend swatch is not counted).
  set -- $(grep '^free area' "$W/b.txt" | cut -f2-)
  valid=$("$EXTENT" "$W/phase1.png" $(($1 - $3 / 2 + 1)) 1 $(($1 + $3 / 2 - 2)) $(($4 - 2)) --near 204,237,204)
  [ "$valid" != empty ] || fail "no Valid-stack pixels in the Phase 1 picture"
  # A filled triangle, not the anti-aliased edge of its green outline.
  set -- $valid
  [ $(($3 - $1)) -ge 40 ] && [ $(($4 - $2)) -ge 40 ] || fail "the Valid tint covers only $valid"
  echo "Valid stack drawn in $valid"
  ;;
xdotool_step_button)
  # A real click on the Step button: the mesh must lose exactly one vertex.
  drive_view 150 'xdotool mousemove --window $win $(at Step) sleep 0.2 click 1'
  [ "$(count_vertices "$W/out.off")" -eq 1999 ] || fail "after one click: $(count_vertices "$W/out.off") vertices"
  ;;
idle_sleeps)
  # With nothing to do the window waits for input instead of redrawing: over 3 idle
  # seconds it may use a fraction of a second of CPU, where a spinning loop uses 3 or more.
  xvfb-run -a -s '-screen 0 1280x800x24' sh -c "
    '$VIEW' '$DISK' > /dev/null 2>&1 &
    pid=\$!
    sleep 4
    t0=\$(awk '{print \$14 + \$15}' /proc/\$pid/stat)
    sleep 3
    t1=\$(awk '{print \$14 + \$15}' /proc/\$pid/stat)
    kill \$pid
    echo \$((t1 - t0)) > '$W/ticks'"
  ticks=$(cat "$W/ticks") hz=$(getconf CLK_TCK)
  echo "idle for 3 s: $ticks ticks of CPU at $hz per second"
  [ "$ticks" -lt "$hz" ] || fail "the idle viewer used $ticks ticks ($hz per second) in 3 s"
  ;;
xdotool_target_count)
  # Type a vertex count into the target field and press Run to target: that many remain.
  drive_view 300 'xdotool mousemove --window $win $(at "target count") sleep 0.2 click --repeat 2 1 sleep 0.2
    xdotool key --window $win ctrl+a sleep 0.1 type --window $win 777
    xdotool key --window $win Return sleep 0.2
    xdotool mousemove --window $win $(at "Run to target") sleep 0.2 click 1'
  [ "$(count_vertices "$W/out.off")" -eq 777 ] || fail "after typing 777 and Run to target: $(count_vertices "$W/out.off") vertices"
  ;;
stats_plots)
  # After a run the Statistics panel shows the removal-rate plot (one point per 500
  # removals) and the incident-element histogram, each as wide as the panel's content.
  printf 'run\nwait 3\ndump-buttons %s\nwait 3\nquit\n' "$W/items.txt" > "$W/s"
  xrun "$VIEW" "$DISK" --script "$W/s"
  for item in "removal rate plot" "incident histogram"; do
    line=$(grep "^$item$(printf '\t')" "$W/items.txt") || fail "no $item in the panel"
    w=$(echo "$line" | cut -f4) h=$(echo "$line" | cut -f5)
    echo "$item: $w x $h pixels"
    [ "$w" -ge 250 ] && [ "$h" -ge 50 ] || fail "$item is $w x $h pixels"
  done
  ;;
script_error)
  printf 'step 2\nfrobnicate\n' > "$W/s"
  set +e
  xrun "$VIEW" "$DISK" --script "$W/s" 2> "$W/err"; rc=$?
  set -e
  [ "$rc" -ne 0 ] || fail "bad script exited 0"
  grep -q ":2: unknown command 'frobnicate'" "$W/err" || fail "no line number in: $(cat "$W/err")"
  ;;
bad_file_keeps_mesh)
  printf 'OFF\n3 1 0\n0 0 0\n' > "$W/bad.off"
  printf 'open %s\n' "$W/bad.off" > "$W/s"
  set +e
  xrun "$VIEW" "$DISK" --script "$W/s" 2> "$W/err"; rc=$?
  set -e
  [ "$rc" -ne 0 ] && grep -q "bad.off" "$W/err" || fail "bad file not reported"
  printf 'step 1\nsave %s\nquit\n' "$W/out.off" > "$W/s2"
  xrun "$VIEW" "$W/bad.off" --script "$W/s2" 2> /dev/null || true
  [ ! -e "$W/out.off" ] || fail "a mesh was saved although none could be opened"
  ;;
volume_preview)
  # Pick a vertex in the cut view, preview its removal, commit it: one vertex fewer, valid.
  cat > "$W/s" <<EOS
wait 3
pick 640 400
commit
save $W/out.mesh
quit
EOS
  xrun "$VIEW" "$REPO/assets/ball-800.mesh" --script "$W/s"
  [ "$(sed -n 4p "$W/out.mesh")" -eq 799 ] || fail "commit did not remove the previewed vertex"
  "$DECIMO" check "$W/out.mesh" --reference "$REPO/assets/ball-800.mesh" > /dev/null || fail "saved volume invalid"
  ;;
volume_run)
  # A tetrahedral mesh: phase steps in the cut view, exact undo, a run, a valid saved volume.
  cat > "$W/s" <<EOS
phase-step
phase-step
screenshot $W/v.png
step 20
undo 21
save $W/undone.mesh
run
save $W/out.mesh
quit
EOS
  xrun "$VIEW" "$REPO/assets/ball-800.mesh" --script "$W/s"
  [ -s "$W/v.png" ] || fail "no screenshot"
  [ "$(sed -n 4p "$W/undone.mesh")" -eq 800 ] || fail "undo did not restore all 800 vertices"
  "$DECIMO" check "$W/undone.mesh" --reference "$REPO/assets/ball-800.mesh" > /dev/null || fail "undone volume invalid"
  "$DECIMO" check "$W/out.mesh" --reference "$REPO/assets/ball-800.mesh" > /dev/null || fail "saved volume invalid"
  ;;
box_region)
  # A selection turned into a frozen box: every input vertex inside the box survives.
  cat > "$W/s" <<EOS
select-rect 600 250 800 450
region-shape box
region freeze
save-regions $W/regions.json
run
save $W/out.off
quit
EOS
  xrun "$VIEW" "$DISK" --script "$W/s"
  grep -q '"box"' "$W/regions.json" || fail "no box region saved"
  "$DECIMO" decimate "$DISK" "$W/cli.off" --regions "$W/regions.json" --quiet
  [ "$(count_vertices "$W/out.off")" -eq "$(count_vertices "$W/cli.off")" ] ||
    fail "viewer and CLI disagree on the same regions ($(count_vertices "$W/out.off") vs $(count_vertices "$W/cli.off"))"
  ;;
volume_freeze)
  # Freeze what a rectangle selects on the cut view of a volume; all of it survives a run.
  cat > "$W/s" <<EOS
select-rect 500 250 800 550
region freeze
save-regions $W/regions.json
run
save $W/out.mesh
quit
EOS
  VOL="$REPO/assets/ball-800.mesh"
  xrun "$VIEW" "$VOL" --script "$W/s"
  n=$(check_survivors "$W/regions.json" "$VOL" "$W/out.mesh" 5)
  [ "$n" -gt 10 ] || fail "only $n vertices were selected"
  "$DECIMO" check "$W/out.mesh" --reference "$VOL" > /dev/null || fail "result invalid"
  echo "$n frozen volume vertices survived"
  ;;
front_only)
  # Selecting the whole window on a closed surface takes only what faces the camera.
  cat > "$W/s" <<EOS
select-rect 0 0 1280 800
region freeze
save-regions $W/regions.json
quit
EOS
  xrun "$VIEW" "$REPO/assets/torus-1600.off" --script "$W/s"
  n=$(region_ids "$W/regions.json" | wc -w)
  [ "$n" -gt 100 ] && [ "$n" -lt 700 ] || fail "selected $n of 800 torus vertices (expected only the visible side)"
  echo "selected $n of 800 torus vertices"
  ;;
framing)
  # After an orbit and Fit view, and after a run that follows a phase step's zoom, the
  # mesh's pixels touch no edge of the part the panels leave free and fill at least half of
  # it in one direction; for a surface and for a cut-open volume.
  for mesh in torus-1600.off ball-800.mesh; do
    cat > "$W/s" <<EOS
camera orbit 260 90
camera fit
dump-buttons $W/b.txt
wait 3
screenshot $W/fit.png
phase-step
wait 3
run --target-ratio 0.6
wait 3
screenshot $W/run.png
quit
EOS
    xrun "$VIEW" "$REPO/assets/$mesh" --script "$W/s"
    set -- $(grep '^free area' "$W/b.txt" | cut -f2-)
    fx0=$(($1 - $3 / 2)) fx1=$(($1 + $3 / 2 - 1)) fh=$4
    for shot in fit run; do
      box=$("$EXTENT" "$W/$shot.png" $((fx0 + 1)) 1 $((fx1 - 1)) $((fh - 2)))
      [ "$box" != empty ] || fail "$mesh $shot: nothing drawn"
      set -- $box
      [ "$1" -gt $((fx0 + 1)) ] && [ "$3" -lt $((fx1 - 1)) ] && [ "$2" -gt 1 ] && [ "$4" -lt $((fh - 2)) ] ||
        fail "$mesh $shot: the mesh ($box) touches the free area's edge ($fx0..$fx1 x 0..$fh)"
      [ $(($3 - $1)) -ge $(((fx1 - fx0) / 2)) ] || [ $(($4 - $2)) -ge $((fh / 2)) ] ||
        fail "$mesh $shot: the mesh ($box) fills less than half of the free area ($fx0..$fx1 x 0..$fh)"
      echo "$mesh $shot: mesh $box in free area $fx0..$fx1 x 0..$fh"
    done
  done
  ;;
dark_theme)
  # The dark theme repaints the background and the panels (and is remembered: the second
  # run, in the same config directory, must ask for the light one).
  printf 'theme dark\nwait 3\nscreenshot %s\nquit\n' "$W/dark.png" > "$W/s"
  xrun "$VIEW" "$REPO/assets/torus-1600.off" --script "$W/s"
  grep -qx 'dark=1' "$XDG_CONFIG_HOME/decimo/decimo-view.ini" || fail "the dark theme was not remembered"
  printf 'theme light\nwait 3\nscreenshot %s\nquit\n' "$W/light.png" > "$W/s"
  xrun "$VIEW" "$REPO/assets/torus-1600.off" --script "$W/s"
  # Most of a 1280x800 window is background or panel.
  if "$DIFF" "$W/light.png" "$W/dark.png" "$W/d.png" --max-pixels 500000 > /dev/null; then fail "the dark theme looks like the light one"; fi
  ;;
before_after)
  # Before | after: two meshes side by side in the free area, one in each half, and with the
  # error map the right one has warm colours that the left one lacks (the plane criterion
  # at 2% of the diagonal, so the torus really moves; round-off alone stays pale).
  cat > "$W/s" <<EOS
criterion plane 0.02
run --target-ratio 0.3
compare on
error-map on
dump-buttons $W/b.txt
wait 3
screenshot $W/cmp.png
quit
EOS
  xrun "$VIEW" "$REPO/assets/torus-1600.off" --script "$W/s"
  set -- $(grep '^free area' "$W/b.txt" | cut -f2-)
  fx0=$(($1 - $3 / 2)) mid=$1 fx1=$(($1 + $3 / 2 - 1))
  left=$("$EXTENT" "$W/cmp.png" $((fx0 + 1)) 1 $((mid - 2)) 798)
  right=$("$EXTENT" "$W/cmp.png" $((mid + 1)) 1 $((fx1 - 1)) 798)
  [ "$left" != empty ] && [ "$right" != empty ] || fail "left: $left, right: $right"
  set -- $left
  [ "$3" -lt $((mid - 2)) ] || fail "the left mesh ($left) runs into the right half"
  warm_left=$("$EXTENT" "$W/cmp.png" $((fx0 + 1)) 1 $((mid - 2)) 798 --warm)
  warm_right=$("$EXTENT" "$W/cmp.png" $((mid + 1)) 1 $((fx1 - 1)) 798 --warm)
  [ "$warm_left" = empty ] || fail "warm pixels in the original ($warm_left)"
  [ "$warm_right" != empty ] || fail "no warm pixels in the error map"
  echo "before $left, after $right, error colours $warm_right"
  ;;
large_file)
  # A 400k-point disk (35 MB) opens on a worker: while it loads the window draws a progress
  # bar, Cancel keeps the current mesh, and a second open completes.
  "$DECIMO" generate disk 400000 "$W/big.off" --seed 2
  cat > "$W/s" <<EOS
open-async $W/big.off
dump-buttons $W/b.txt
screenshot $W/loading.png
cancel-load
wait-load
wait 60
save $W/kept.off
open-async $W/big.off
wait-load
save $W/big-out.off
quit
EOS
  xrun "$VIEW" "$REPO/assets/torus-1600.off" --script "$W/s"
  grep -q '^load progress' "$W/b.txt" || fail "no progress bar while loading"
  [ "$(count_vertices "$W/kept.off")" -eq 800 ] || fail "cancel did not keep the torus ($(count_vertices "$W/kept.off") vertices)"
  [ "$(count_vertices "$W/big-out.off")" -eq 400000 ] || fail "the second open gave $(count_vertices "$W/big-out.off") vertices"
  echo "progress shown, cancel kept the torus, the second open has 400000 vertices"
  ;;
parallel_run)
  # The panel's parallel orders run the CLI's engine: the same mesh as `decimo decimate`
  # with --order rounds or priority --threads N (whatever the thread count), with no undo
  # history; a volume's rounds too.
  "$DECIMO" generate disk 30000 "$W/disk.off" --seed 3
  "$DECIMO" generate ball 12000 "$W/ball.mesh" --seed 3
  cat > "$W/s" <<EOS
criterion pathological
order rounds
run --target-ratio 0.2
undo 5
save $W/rounds.off
reset
order priority 1
run --target-ratio 0.2
save $W/greedy.off
open $W/ball.mesh
order rounds
run
save $W/ball-out.mesh
quit
EOS
  xrun "$VIEW" "$W/disk.off" --script "$W/s" 2> "$W/err.txt" || { cat "$W/err.txt"; fail "script failed"; }
  "$DECIMO" decimate "$W/disk.off" "$W/rounds-cli.off" --criterion pathological --order rounds --threads 3 --target-ratio 0.2 --stats "$W/st.json" > /dev/null
  grep -q '"parallel_removed": *[1-9]' "$W/st.json" || fail "the CLI run made no parallel removal"
  cmp -s "$W/rounds.off" "$W/rounds-cli.off" || fail "the viewer's rounds differ from the CLI's (or undo took some back)"
  "$DECIMO" decimate "$W/disk.off" "$W/greedy-cli.off" --criterion pathological --order priority --threads 2 --target-ratio 0.2 > /dev/null
  cmp -s "$W/greedy.off" "$W/greedy-cli.off" || fail "the viewer's greedy rounds differ from the CLI's"
  "$DECIMO" decimate "$W/ball.mesh" "$W/ball-cli.mesh" --order rounds --threads 2 > /dev/null
  cmp -s "$W/ball-out.mesh" "$W/ball-cli.mesh" || fail "the viewer's volume rounds differ from the CLI's"
  "$DECIMO" check "$W/ball-out.mesh" --reference "$W/ball.mesh" > /dev/null || fail "the volume is invalid"
  echo "rounds, greedy rounds and volume rounds: the CLI's meshes"
  ;;
*) fail "unknown case $CASE" ;;
esac
echo "gui $CASE ok"
