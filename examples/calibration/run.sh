#!/usr/bin/env bash
# bash examples/calibration/run.sh [quick|full] [nprocs] [integrator] [dt]
# Colloid calibration and single-colloid hydrodynamics at any integrator (shardlow | mvv) and
# step (default: fix shardlow/rot at the set's dt_production); writes calibration.png/.csv
# into build/examples/calibration-<mode> (or $DPDROT_OUT).
# The time-step study of the colloid hydrodynamics: /usr/bin/python3 step_study.py full.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
mode=${1:-quick}
np=${2:-2}
out=${DPDROT_OUT:-$top/build/examples/calibration-$mode}
source "$top/build/env.sh"
exec /usr/bin/python3 "$here/calibrate.py" "$mode" "$np" "$out" "${@:3}"
