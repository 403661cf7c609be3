#!/usr/bin/env bash
# Builds the WebAssembly site (Release) into build/web/site/.
# Usage: scripts/build-web.sh [extra cmake -D options]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck disable=SC1091
. "$here/emsdk.env"
bdir="$here/build/web"
if [ ! -f "$bdir/build.ninja" ]; then
  cmake -S "$here" -B "$bdir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_TOOLCHAIN_FILE="$FIVEBAR_EM_TOOLCHAIN" -DFIVEBAR_TESTS=OFF "$@" >/dev/null
elif [ $# -gt 0 ]; then
  cmake "$bdir" "$@" >/dev/null
fi
cmake --build "$bdir" --target fivebar_web -j"$(nproc)"
echo "build-web: site in $bdir/site"
