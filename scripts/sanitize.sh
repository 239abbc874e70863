#!/bin/sh
# The whole test suite again in an AddressSanitizer + UndefinedBehaviorSanitizer build
# (build-sanitize/, clang, every report fatal), then each libFuzzer target for a bounded
# time (FUZZ_SECONDS, default 60). Any report fails. Run as `./test.sh --sanitize`.
set -eu
cd "$(dirname "$0")/.."
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
./scripts/setup-deps.sh --sanitize
# Absolute compiler paths: given as bare names, CMake sees them differ from the cached
# absolute ones on a second run, deletes the cache and configures again without the -D
# options below, which silently built an uninstrumented suite.
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER="$(command -v clang)" -DCMAKE_CXX_COMPILER="$(command -v clang++)" \
  -DDECIMO_SANITIZE=ON -DDECIMO_FUZZ=ON
# Refuse to go on with an uninstrumented build whatever the cause.
grep -q '^DECIMO_SANITIZE:BOOL=ON' build-sanitize/CMakeCache.txt ||
  { echo "sanitize.sh: build-sanitize is not configured with DECIMO_SANITIZE=ON" >&2; exit 1; }
cmake --build build-sanitize -j "$(nproc)"

SUPP="$(pwd)/tests/sanitizer/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# intercept_tls_get_addr=0: clang 14's leak checker on glibc 2.36 tracks dynamic TLS
# blocks wrongly and, depending on the process's memory layout, its tracer reads a bogus
# range and dies ("Tracer caught signal 11", after "DTLS ... at 0x...19be"): seen with
# golden.surface_compare only when the binary was called by its absolute path. Leaks are
# still found without it (a test program's 77-byte leak was reported).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:intercept_tls_get_addr=0
export LSAN_OPTIONS="suppressions=$SUPP"
export DECIMO_PREDICATE_CASES=20000 # GMP under ASan: 100k cases per scale would take minutes
cd build-sanitize
ctest --output-on-failure -j "$(nproc)" -LE gui
# The windowed tests load Mesa's GLX driver, which leaks two 56-byte blocks at exit from a
# module it has already unloaded (so no suppression can name it). Memory errors and
# undefined behaviour stay fatal there; leaks are checked by every other test.
ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j "$(nproc)" -L gui
cd ..

# Fuzzing: seed corpora from the bad-input files and the bundled meshes (first byte picks
# the reader), and from the regions files the tests use.
rm -rf build-sanitize/fuzz && mkdir -p build-sanitize/fuzz/readers build-sanitize/fuzz/regions build-sanitize/fuzz/out
for f in tests/data/bad/* tests/data/seeds/* assets/*.off assets/*.mesh; do
  case "$f" in *.off) b=0;; *.obj) b=1;; *.ply) b=2;; *.stl) b=3;; *.mesh) b=4;; *.vtk) b=5;; *.msh) b=6;; *.node) b=7;; *) b=0;; esac
  { printf "\\$(printf '%03o' "$b")"; head -c 4096 "$f"; } > "build-sanitize/fuzz/readers/$(basename "$f")"
done
printf '%s' '{"regions":[{"name":"a","box":{"min":[0,0,0],"max":[1,1,1]},"criterion":"plane","tolerance":0.1},{"sphere":{"center":[0,0,0],"radius":1},"frozen":true},{"vertices":[1,2,3],"criterion":"original"}]}' \
  > build-sanitize/fuzz/regions/seed.json
for t in readers regions; do
  echo "sanitize.sh: fuzz_$t for $FUZZ_SECONDS s" >&2
  build-sanitize/tests/fuzz/fuzz_$t -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=4096 \
    -artifact_prefix=build-sanitize/fuzz/out/ build-sanitize/fuzz/$t 2>build-sanitize/fuzz/out/fuzz_$t.log ||
    { tail -40 build-sanitize/fuzz/out/fuzz_$t.log >&2; exit 1; }
  tail -1 build-sanitize/fuzz/out/fuzz_$t.log >&2
done
echo "sanitize.sh: clean" >&2
