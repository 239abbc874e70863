#!/bin/sh
# Installs what is missing (Debian 12), builds, and runs the whole test suite.
# ./test.sh --sanitize runs it again under ASan + UBSan and fuzzes (scripts/sanitize.sh).
set -eu
cd "$(dirname "$0")"
if [ "${1:-}" = "--sanitize" ]; then exec ./scripts/sanitize.sh; fi
./scripts/setup-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
cd build && ctest --output-on-failure -j "$(nproc)"
