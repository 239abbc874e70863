#!/bin/sh
# Regenerates tests/golden/*.png on purpose (after a deliberate rendering change). Look at
# every image before committing it.
set -eu
cd "$(dirname "$0")/.."
cmake --build build --target decimo
mkdir -p tests/golden
grep -v '^#' tests/golden_cases.txt | while IFS='|' read -r name input opts; do
  name=$(echo "$name" | xargs); input=$(echo "$input" | xargs)
  # shellcheck disable=SC2086
  env -u DISPLAY build/app/decimo snapshot "$input" "tests/golden/$name.png" --quiet $opts
  echo "updated tests/golden/$name.png"
done
