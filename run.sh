#!/bin/sh
# Installs what is missing (Debian 12), builds Release and opens decimo-view on the bundled
# default mesh (the thesis's 2000-vertex disk with a dense circle, Figure 3.12), or on the
# mesh given as the first argument.
set -eu
cd "$(dirname "$0")"
./scripts/setup-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
MESH=${1:-assets/robust-disk-2000.off}
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "run.sh: no display; opening the viewer in a virtual one (Xvfb) and saving a screenshot instead." >&2
  xvfb-run -a -s '-screen 0 1280x800x24' build/app/decimo-view "$MESH" --screenshot build/decimo-view.png --frames 5
  echo "run.sh: screenshot in build/decimo-view.png" >&2
  exit 0
fi
exec build/app/decimo-view "$MESH"
