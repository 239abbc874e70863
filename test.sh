#!/bin/sh
# Installs what is missing (Debian 12), builds, and runs the whole test suite.
set -eu
cd "$(dirname "$0")"
./scripts/setup-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
cd build && ctest --output-on-failure -j "$(nproc)"
