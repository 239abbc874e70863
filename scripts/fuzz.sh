#!/bin/sh
# Runs the reader fuzzer for a bounded time (default 60 s) with clang's libFuzzer and
# AddressSanitizer. Not part of ./test.sh. Crashes land in fuzz-out/; copy the input into
# tests/data/bad/ (without its first format byte) so the corpus test keeps it fixed.
set -eu
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${1:-60}
./scripts/setup-deps.sh
if ! dpkg-query -W -f='${Status}' clang libclang-rt-14-dev 2>/dev/null | grep -q "install ok installed"; then
  apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DDECIMO_BUILD_TESTS=OFF -DDECIMO_FUZZ=ON
cmake --build build-fuzz --target fuzz_readers
mkdir -p fuzz-out fuzz-corpus
# Seed the corpus with the bad-input files and a few good meshes, prefixed by a format byte.
for f in tests/data/bad/* assets/*.off assets/*.mesh; do
  case "$f" in *.off) b=0;; *.obj) b=1;; *.ply) b=2;; *.stl) b=3;; *.mesh) b=4;; *.vtk) b=5;; *.msh) b=6;; *.node) b=7;; *) b=0;; esac
  { printf "\\$(printf '%03o' "$b")"; head -c 4096 "$f"; } > "fuzz-corpus/$(basename "$f")"
done
build-fuzz/tests/fuzz/fuzz_readers -max_total_time="$SECONDS_TO_RUN" -artifact_prefix=fuzz-out/ fuzz-corpus
