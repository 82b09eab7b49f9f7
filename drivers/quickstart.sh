#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default drum (the 2D santos
# cross-section at Omega = 1.45 rad/s, fill 0.314) into out/quickstart.
# Extra arguments go to drum_kokkos, e.g. drivers/quickstart.sh --cells 128.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/drivers/setup.sh"
BUILD="${DRUM_BUILD_DIR:-$ROOT/build}"
OUT="${DRUM_OUT:-$ROOT/out/quickstart}"
"$BUILD/drivers/drum_kokkos" --omega 1.45 --fill 0.314 --out "$OUT" "$@"
echo "quickstart: outputs in $OUT"
ls "$OUT"
