#!/bin/sh
# Installs the Debian 12 packages Decimo needs to build, test and run
# (with --sanitize, also what the sanitizer suite needs).
# The one package list of the project: run.sh and test.sh both call this.
# Only packages that are missing are installed, so a second run costs nothing.
set -eu

PACKAGES="
  g++ cmake ninja-build pkg-config make
  libopenmesh-dev libgmp-dev libcli11-dev nlohmann-json3-dev libtbb-dev
  libglfw3-dev libimgui-dev libglm-dev libosmesa6-dev libstb-dev python3-glad fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth xdotool
"

# The sanitizer suite and the fuzzers (./test.sh --sanitize) need clang and its runtimes.
if [ "${1:-}" = "--sanitize" ]; then PACKAGES="$PACKAGES clang libclang-rt-14-dev"; fi

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -n "$missing" ]; then
  echo "setup-deps: installing:$missing" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  # shellcheck disable=SC2086
  $SUDO apt-get install -y -q --no-install-recommends $missing
fi
