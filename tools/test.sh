#!/usr/bin/env bash
# installs dependencies, builds, and runs every test through ctest; non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/build.sh
cd build
ctest --output-on-failure -j "$(nproc)"
