#!/bin/sh
# Installs what is missing (Debian 12), builds Release and runs Decimo on the bundled
# default mesh (the thesis's 2000-vertex disk with a dense circle, Figure 3.12).
# The GUI (decimo-view) is not built yet: until it is, this runs the CLI and says so.
set -eu
cd "$(dirname "$0")"
./scripts/setup-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
if [ -x build/app/decimo-view ]; then
  exec build/app/decimo-view "${1:-assets/robust-disk-2000.off}"
fi
echo "run.sh: the viewer is not built yet; running the CLI on the default mesh instead." >&2
mkdir -p build/out
build/app/decimo info "${1:-assets/robust-disk-2000.off}"
build/app/decimo decimate "${1:-assets/robust-disk-2000.off}" build/out/decimated.off --stats build/out/stats.json
build/app/decimo check build/out/decimated.off --reference "${1:-assets/robust-disk-2000.off}" --delaunay
echo "run.sh: result in build/out/decimated.off, statistics in build/out/stats.json" >&2
