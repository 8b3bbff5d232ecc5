#!/usr/bin/env bash
# Quick start: install the Debian packages, build, and run the main job on the built-in default.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
"$src/scripts/install-deps.sh"
"$src/scripts/build.sh"
# The main job: a body from measurements on the built-in default model (models/default.mnk),
# with the requested-vs-achieved table of all items.
"$src/build/bin/manikin" generate --gender female --age 34 --stature 1640 --hip-circumference 1010 \
  -o "$src/build/body.stl"
"$src/build/bin/manikin" info "$src/build/body.stl"
