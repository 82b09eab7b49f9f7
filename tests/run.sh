#!/usr/bin/env bash
# Installs what is missing, builds, and runs the test suite with ctest.
#   tests/run.sh                 the default CI set (everything but long validation runs)
#   tests/run.sh -L validation   the long validation runs only
#   tests/run.sh ARGS...         any ctest arguments (e.g. -R geometry)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/drivers/setup.sh"
cd "${DRUM_BUILD_DIR:-$ROOT/build}"
export OMPI_MCA_rmaps_base_oversubscribe=1
if [ $# -eq 0 ]; then
  set -- -LE validation
fi
ctest --output-on-failure -j "$(nproc)" "$@"
