#!/bin/sh
# Rebuilds models/default.mnk from ../shared with the built CLI: the population (every ANSUR II
# subject fitted, about 30 min on 2 cores), then the model with the default build options
# (about 20 min). The population and its fit report stay in $WORK (default build/default-model).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
shared=${MANIKIN_SHARED_DIR:-$root/../shared}
cli=${MANIKIN_CLI:-$root/build/bin/manikin}
work=${WORK:-$root/build/default-model}
mkdir -p "$work" "$root/models"
"$cli" population --shared "$shared" -o "$work/population.mnkp" --threads 2 --report "$work/fit-report"
"$cli" build --population "$work/population.mnkp" --shared "$shared" -o "$root/models/default.mnk"
"$cli" model-info "$root/models/default.mnk"
