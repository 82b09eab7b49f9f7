#!/usr/bin/env bash
# Shared set-up for quickstart.sh and tests/run.sh: installs the Debian
# packages that are missing (as root, no terminal), then configures and
# builds drum_kokkos into build/ (Release). Idempotent: a second call only
# re-runs the (incremental) build.
#
#   DRUM_BUILD_DIR   build folder (default: <repo>/build)
#   DRUM_JOBS        parallel build jobs (default: nproc)
#   Kokkos_ROOT      an upstream Kokkos 4 install to build against instead of Debian's
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DRUM_BUILD_DIR:-$ROOT/build}"
JOBS="${DRUM_JOBS:-$(nproc)}"

PACKAGES=(cmake g++ make libtrilinos-kokkos-dev libhdf5-openmpi-dev openmpi-bin libopenmpi-dev
          catch2 libfmt-dev libcli11-dev libtomlplusplus-dev libpng-dev
          python3 python3-numpy python3-matplotlib python3-h5py)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing missing packages: ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    SUDO=sudo
  else
    SUDO=
  fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

mkdir -p "$BUILD"
cmake_args=(-S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release)
[ -n "${Kokkos_ROOT:-}" ] && cmake_args+=("-DKokkos_ROOT=$Kokkos_ROOT")
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake "${cmake_args[@]}" >"$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log" >&2; exit 1; }
fi
cmake --build "$BUILD" -j "$JOBS" 2>&1 | grep -vE '^\[ *[0-9]+%\] (Building|Linking|Built)' || true
test "${PIPESTATUS[0]}" -eq 0
