#!/usr/bin/env bash
# Quick start: install the Debian packages, build, and run the main job on the built-in default.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
shared=${MANIKIN_SHARED_DIR:-$src/../shared}
"$src/scripts/install-deps.sh"
"$src/scripts/build.sh"
# The main job for now: describe the template body read from the shared MakeHuman data.
"$src/build/bin/manikin" info "$shared/data/makehuman-hm08/base.obj" --group body
